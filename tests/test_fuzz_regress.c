/* Regression inputs of the readers (issue 6): inputs that once crashed or misbehaved, found by the
   libFuzzer harnesses of tests/fuzz or by reading the code, and edge inputs next to the readers'
   limits. Each goes to the same function as in its harness; the reader must return its error code
   with a message (or load, where the input is valid), without a crash or sanitizer report. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "contact/bump.h"
#include "contact/deviation.h"
#include "contact/gearset.h"
#include "scenes/design.h"
#include "scenes/spec.h"
#include "tests/test.h"

#include <string.h>
#include <unistd.h>

static char g_dir[64];  /* the temporary folder */
static char g_path[256];
static char g_err[BR_ERR_MAX];
static br_spec g_spec;  /* the default scene */
static br_chart g_chart; /* its gear */

/* ---- helpers ------------------------------------------------------------------------------- */

static const char *write_file(const char *name, const char *text, size_t n)
{
    snprintf(g_path, sizeof g_path, "%s/%s", g_dir, name);
    FILE *fp = fopen(g_path, "wb");
    if (!fp || fwrite(text, 1, n, fp) != n || fclose(fp) != 0) {
        fprintf(stderr, "cannot write %s\n", g_path);
        exit(1);
    }
    return g_path;
}

static void setup(void)
{
    br_design *d = malloc(sizeof *d);
    if (!d || br_spec_load(BR_SCENE_DIR "/hypoid-8x39.ini", NULL, 0, &g_spec, g_err,
                           sizeof g_err) ||
        br_design_compile(&g_spec, d, g_err, sizeof g_err)) {
        fprintf(stderr, "default scene: %s\n", g_err);
        exit(1);
    }
    g_chart = br_gearset_chart(&d->blank, BR_GEAR);
    free(d);
    snprintf(g_dir, sizeof g_dir, "/tmp/bevelrig-fuzzreg-XXXXXX");
    if (!mkdtemp(g_dir)) {
        fprintf(stderr, "cannot make a temporary folder\n");
        exit(1);
    }
}

/* rc == want, and an error has a message that contains `part` (NULL: any message) */
static void expect(int line, const char *what, int rc, int want, const char *part)
{
    int msg_ok = rc == 0 || (g_err[0] != '\0' && (!part || strstr(g_err, part)));
    if (rc != want || !msg_ok) {
        fprintf(stderr, "%s:%d: %s: rc %d (want %d), message \"%s\" (want \"%s\")\n", __FILE__,
                line, what, rc, want, g_err, part ? part : "(any)");
        br_test_failures++;
    }
}

static int load_scene(const char *text)
{
    br_spec *s = malloc(sizeof *s);
    br_design *d = malloc(sizeof *d);
    int rc = br_spec_load_string(text, "fuzz.ini", NULL, 0, s, g_err, sizeof g_err);
    if (rc == 0)
        rc = br_design_compile(s, d, g_err, sizeof g_err);
    free(d);
    free(s);
    return rc;
}

static int load_sets(const char *const *sets, int n)
{
    br_spec *s = malloc(sizeof *s);
    int rc = br_spec_load(BR_SCENE_DIR "/hypoid-8x39.ini", sets, n, s, g_err, sizeof g_err);
    free(s);
    return rc;
}

static int add_bump(const char *text)
{
    br_spec *s = malloc(sizeof *s);
    *s = g_spec;
    br_bump b;
    int rc = br_bump_parse(text, &b, g_err, sizeof g_err);
    if (rc == 0)
        rc = br_spec_add_bump(s, text, g_err, sizeof g_err);
    free(s);
    return rc;
}

static int load_csv(const char *text, size_t n, br_devfield *f)
{
    const char *p = write_file("dev.csv", text, n);
    return br_dev_load_csv(p, &g_chart, 39, f, g_err, sizeof g_err);
}

/* a string of n copies of c */
static char *repeat(char c, size_t n)
{
    char *t = malloc(n + 1);
    memset(t, c, n);
    t[n] = '\0';
    return t;
}

/* ---- deviations ---------------------------------------------------------------------------- */

/* Found by reading deviation.c: a profile line's node was the s1 of its lowest-s2 point, which may
   lie up to 1e-6 beyond the line's start, so the nodes of two lines could come 1e-16 apart: this
   file loaded and its spline reached 9.4e14 um at (0.25, 0.5). The node is now the line's
   smallest s1 (more than 1e-6 from the next line's). Two lines 1e-6 apart and 1 um apart in value
   still make the spline reach about 9e4 um, so such a file is refused (docs/deviations.md: the
   interpolated field stays within +-1000 um); 1e-3 um apart it loads. */
static const char *close_lines_csv(const char *step)
{
    static char csv[1024];
    snprintf(csv, sizeof csv, "tooth,s1,s2,dev_um\n"
                              "1,0.000001,0,0\n1,0,0.3,0\n1,0,0.6,0\n1,0,1,0\n"
                              "1,0.0000010000000001,0,%s\n1,0.0000010000000001,0.3,%s\n"
                              "1,0.0000010000000001,0.6,%s\n1,0.0000010000000001,1,%s\n"
                              "1,0.5,0,0\n1,0.5,0.3,0\n1,0.5,0.6,0\n1,0.5,1,0\n"
                              "1,1,0,0\n1,1,0.3,0\n1,1,0.6,0\n1,1,1,0\n", step, step, step, step);
    return csv;
}

static void test_dev_close_profile_lines(void)
{
    br_devfield f;
    const char *wild = close_lines_csv("1");
    int rc = load_csv(wild, strlen(wild), &f);
    expect(__LINE__, "close profile lines, 1 um step", rc, 2, "dev.csv:2: tooth 1: the interpolated deviation reaches ");
    ENSURE(strstr(g_err, "expected within +-1000 um") != NULL);
    ENSURE(f.n_measured == 0 && f.tooth == NULL);
    br_dev_free(&f);
    const char *tame = close_lines_csv("0.001");
    rc = load_csv(tame, strlen(tame), &f);
    expect(__LINE__, "close profile lines, 1e-3 um step", rc, 0, NULL);
    if (rc == 0) {
        const br_bicubic_nu *sp = &f.tooth[0];
        ENSURE(sp->n1 == 4 && sp->n2 == 4);
        ENSURE(sp->x1[0] == 0.0);                 /* not 1e-6 */
        ENSURE(sp->x1[1] == 0.0000010000000001);
        ENSURE_LE(1e-6, sp->x1[1] - sp->x1[0]);
        ENSURE_NEAR(br_dev_eval_um(&f, 1, 0.0000010000000001, 0.3), 0.001, 1e-12);
        ENSURE_NEAR(br_dev_eval_um(&f, 1, 0.5, 0.6), 0.0, 1e-12);
        /* the overshoot scales with the step: about 90 um here, within the bound */
        double v = fabs(br_dev_eval_um(&f, 1, 0.25, 0.5));
        ENSURE_LE(1.0, v);
        ENSURE_LE(v, 1000.0);
    }
    br_dev_free(&f);
}

/* edge inputs next to the CSV reader's limits: an error with a message, nothing loaded */
static void test_dev_edges(void)
{
    br_devfield f;
    char *longline = repeat('1', 1500);
    static const char nul[] = "tooth,s1,s2,dev_um\n1,0,0\0,0\n";
    static const char *const bad[][2] = {
        {"", "no header"},
        {"\xEF\xBB\xBF", "no header"},
        {"# only a comment\n\n", "no header"},
        {"tooth,s1,s2,dev_um", "no data rows"},
        {"tooth,s1,s2,dev_um,\n", "expected the header"},
        {"tooth,s1,s2,dev_um\n0,0,0,0\n", "tooth = 0"},
        {"tooth,s1,s2,dev_um\n2147483648,0,0,0\n", "tooth = 2147483648"},
        {"tooth,s1,s2,dev_um\n99999999999999999999,0,0,0\n", "expected an integer"},
        {"tooth,s1,s2,dev_um\n1,0,0,1e999\n", "expected a finite number"},
        {"tooth,s1,s2,dev_um\n1,0x1,0,0\n", "expected a number"},
        {"tooth,s1,s2,dev_um\n1,,0,0\n", "expected a number"},
        {"tooth,s1,s2,dev_um\n1,0,0,0,,,,,,,,\n", "12 columns"},
        {"tooth,R_mm,Z_mm,dev_um\n1,1e308,-1e308,0\n", "near the active flank"},
        {"tooth,R_mm,Z_mm,dev_um\n1,nan,0,0\n", "expected a finite number"},
        {"tooth,R_mm,Z_mm,dev_um\n1,0,0,0\n", "near the active flank"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        int rc = load_csv(bad[i][0], strlen(bad[i][0]), &f);
        expect(__LINE__, bad[i][0], rc, 2, bad[i][1]);
        ENSURE(f.tooth == NULL && f.n_teeth == 0);
        br_dev_free(&f);
    }
    expect(__LINE__, "NUL byte", load_csv(nul, sizeof nul - 1, &f), 2, "NUL byte");
    br_dev_free(&f);
    expect(__LINE__, "1500-character line", load_csv(longline, strlen(longline), &f), 2,
           "line too long");
    br_dev_free(&f);
    free(longline);
}

/* Found while writing the edge cases below: a long field, --set or SPEC was quoted whole (a
   SPEC's text, then its key and value again), so the message filled the caller's buffer before
   its reason. Long user text is now quoted as its first 64 characters and "...". The fuzz
   harnesses check this too (a message that fills BR_ERR_MAX is a failure). */
static void test_long_text_keeps_reason(void)
{
    char *digits = repeat('1', 1000), *zeros = repeat('0', 1000);
    char *text = malloc(1200);
    br_devfield f;
    snprintf(text, 1200, "tooth,s1,s2,dev_um\n1,0,0,1001.%.900s\n", zeros);
    expect(__LINE__, "long dev_um", load_csv(text, strlen(text), &f), 2,
           "...: expected a number in [-1000, 1000]");
    br_dev_free(&f);
    snprintf(text, 1200, "tooth,s1,s2,dev_um\n1,0,%sx,0\n", digits + 10);
    expect(__LINE__, "long s2", load_csv(text, strlen(text), &f), 2, "...: expected a number");
    br_dev_free(&f);
    snprintf(text, 1200, "%s\n", digits);
    expect(__LINE__, "long header", load_csv(text, strlen(text), &f), 2,
           "...: expected the header");
    br_dev_free(&f);
    snprintf(text, 1200, "pair.offset_mm=%.1000s", digits);
    const char *set[1] = {text};
    expect(__LINE__, "long --set", load_sets(set, 1), 2,
           "...: expected a finite number in [0, 1000]");
    snprintf(text, 1200, "s1=%.500s", digits);
    expect(__LINE__, "long SPEC value", add_bump(text), 2,
           "...: expected a finite number in [0, 1]");
    snprintf(text, 1200, "%.500s=1", digits);
    expect(__LINE__, "long SPEC key", add_bump(text), 2, "... = 1: unknown key");
    snprintf(text, 1200, "[%.1000s\n", digits);
    expect(__LINE__, "long header line", load_scene(text), 2, "...: expected a section header");
    snprintf(text, 1200, "[pair]\n%.1000s\n", digits);
    expect(__LINE__, "long bad line", load_scene(text), 2, "...: expected key = value");
    ENSURE(strlen(g_err) < 300);
    free(text);
    free(zeros);
    free(digits);
}

/* ---- scenes, --set, --bump ----------------------------------------------------------------- */

static void test_scene_edges(void)
{
    char *longline = repeat('x', 1100);
    static const char *const bad[][2] = {
        {"", "missing"},
        {"\xEF\xBB\xBF", "missing"},
        {"key = 1\n", "before the first key"},
        {"[pair\n", "expected a section header"},
        {"[pair]]\n", "expected a section header"},
        {"[]\n", "unknown section"},
        {"[bump.0]\n", "unknown section"},
        {"[bump.65]\n", "unknown section"},
        {"[bump.064]\n", "unknown section"},
        {"[bump.1000]\n", "unknown section"},
        {"[pair]\n=1\n", "expected key = value"},
        {"[pair]\nmethod\n", "expected key = value"},
        {"[pair]\nmethod = 1\nmethod = 1\n", "duplicate"},
        {"[pinion]\nteeth = 99999999999999999999\n", "expected an integer"},
        {"[pinion]\nteeth = 3.5\n", "expected an integer"},
        {"[pair]\noffset_mm = 1e999\n", "expected a finite number"},
        {"[pair]\noffset_mm = 0x10\n", "expected a number"},
        {"[deviations]\ngear_drive =\n", "non-empty path"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        expect(__LINE__, bad[i][0], load_scene(bad[i][0]), 2, bad[i][1]);
    expect(__LINE__, "1100-character line", load_scene(longline), 2, "line too long");
    free(longline);
}

static void test_set_edges(void)
{
    char *longset = repeat('1', 1100);
    memcpy(longset, "pair.offset_mm=", 15);
    const char *one[][2] = {
        {"", "expected section.key=value"},
        {"=", "expected section.key=value"},
        {".=", "expected section.key=value"},
        {"pair.=1", "expected section.key=value"},
        {".method=1", "expected section.key=value"},
        {"a=b.c", "expected section.key=value"},
        {"pair.method", "expected section.key=value"},
        {"bump.1.tooth=40", "the gear has 39 teeth"},
        {"bump.64.member=wheel", "expected one of gear, pinion"},
        {"pinion.teeth=200", "no fewer than the pinion"},
        {"deviations.gear_drive=", "non-empty path"},
        {longset, "too long"},
    };
    for (size_t i = 0; i < sizeof one / sizeof one[0]; i++)
        expect(__LINE__, one[i][0], load_sets(&one[i][0], 1), 2, one[i][1]);
    const char *null_set[1] = {NULL};
    expect(__LINE__, "a NULL --set", load_sets(null_set, 1), 2, "(null)");
    /* the same key by two overrides: the last one counts, no error */
    const char *twice[2] = {"pinion.teeth=9", "pinion.teeth=10"};
    expect(__LINE__, "twice", load_sets(twice, 2), 0, NULL);
    free(longset);
}

static void test_bump_edges(void)
{
    char *longspec = repeat('a', 600);
    static const char *const bad[][2] = {
        {"", "empty item 1"},
        {",", "empty item 1"},
        {"tooth=6,", "empty item 2"},
        {"=", "expected key=value"},
        {"tooth", "expected key=value"},
        {"tooth=6,tooth=6", "duplicate"},
        {"tooth=0", "tooth = 0"},
        {"tooth=40", "the gear has 39 teeth"},
        {"member=pinion,tooth=9", "the pinion has 8 teeth"},
        {"tooth=99999999999999999999", "expected an integer"},
        {"radius_mm=0", "radius_mm = 0"},
        {"radius_mm=1e999", "expected a finite number"},
        {"radius_mm=2,radius_p_mm=2", "only one of radius_mm and radius_p_mm"},
        {"s1=nan", "expected a finite number"},
        {"height_um=-1000.0001", "height_um"},
    };
    for (size_t i = 0; i < sizeof bad / sizeof bad[0]; i++)
        expect(__LINE__, bad[i][0], add_bump(bad[i][0]), 2, bad[i][1]);
    expect(__LINE__, "600-character SPEC", add_bump(longspec), 2, "too long");
    br_bump b;
    expect(__LINE__, "NULL SPEC", br_bump_parse(NULL, &b, g_err, sizeof g_err), 2, "(null)");
    /* a tiny positive radius is valid: the bump is its centre point only, finite elsewhere */
    ENSURE(add_bump("radius_mm=1e-300,height_um=7") == 0);
    ENSURE(br_bump_parse("radius_mm=1e-300,height_um=7", &b, g_err, sizeof g_err) == 0);
    ENSURE(br_bump_eval_um(&b, &g_chart, 0.5, 0.5) == 7.0);
    ENSURE(br_bump_eval_um(&b, &g_chart, 0.5, 0.5000001) == 0.0);
    /* the 65th bump is refused */
    br_spec *s = malloc(sizeof *s);
    *s = g_spec;
    int rc = 0;
    for (int i = 0; i < BR_MAX_BUMPS && rc == 0; i++)
        rc = br_spec_add_bump(s, "tooth=2", g_err, sizeof g_err);
    ENSURE(rc == 0 && s->n_bumps == BR_MAX_BUMPS);
    expect(__LINE__, "65th bump", br_spec_add_bump(s, "tooth=2", g_err, sizeof g_err), 2,
           "at most 64 bumps");
    ENSURE(s->n_bumps == BR_MAX_BUMPS);
    free(s);
    free(longspec);
}

int main(void)
{
    setup();
    RUN(test_dev_close_profile_lines);
    RUN(test_dev_edges);
    RUN(test_long_text_keeps_reason);
    RUN(test_scene_edges);
    RUN(test_set_edges);
    RUN(test_bump_edges);
    snprintf(g_path, sizeof g_path, "%s/dev.csv", g_dir);
    unlink(g_path);
    rmdir(g_dir);
    return TEST_EXIT();
}
