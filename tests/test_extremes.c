/* Extreme but legal inputs (issue 6), each through the whole pipeline of tests/pipeline.h (TCA,
   inverse TCA, loaded TCA): a valid result or a named error, and where physics says what the
   result must be, that. Cases: zero and large ease-off, misalignment at the edge of contact, the
   smallest and largest gear sets, the offset at its limit. */
#include <stdio.h>

#include "tests/pipeline.h"

static char g_scene[8192]; /* the default scene's text */

static void read_scene(void)
{
    FILE *fp = fopen(BR_SCENE_DIR "/hypoid-8x39.ini", "r");
    size_t n = fp ? fread(g_scene, 1, sizeof g_scene - 1, fp) : 0;
    if (fp) fclose(fp);
    g_scene[n] = 0;
    ENSURE(n > 100);
}

static void show(const char *what, const br_pipe *p)
{
    if (p->failed == BR_PIPE_OK)
        printf("  %-44s TE p-p %.4f\", loaded %.4f\"%s%s\n", what, p->te_pp / BR_ARCSEC, p->ltca_te_pp / BR_ARCSEC,
               p->line_contact ? " (line contact)" : "", p->n_extrap ? " (warning: extrapolated flank)" : "");
    else
        printf("  %-44s step %d: %.150s\n", what, p->failed, p->err);
}

static void run(const char *what, const char *const *sets, int n, const br_pipe_opts *o, br_pipe *p)
{
    br_pipe_run(g_scene, sets, n, o, p);
    show(what, p);
}

/* zero ease-off: the conjugate pinion, TE ~ 0 (line contact); 1000 um: valid, and a larger TE */
static void test_easeoff(void)
{
    br_pipe_opts o = br_pipe_default_opts(), fine = o;
    fine.n1 = 121; fine.n2 = 61; /* the TCA grid of the CLI: the conjugate's TE is the interpolant's error */
    br_pipe p0, pd, pl;
    const char *zero[] = {"easeoff.profile_crowning_um=0", "easeoff.lengthwise_crowning_um=0", "easeoff.bias_um=0"};
    run("ease-off 0 / 0 / 0 um (121 x 61)", zero, 3, &fine, &p0);
    ENSURE(p0.failed == BR_PIPE_OK);
    ENSURE_LE(p0.te_pp / BR_ARCSEC, 0.05); /* conjugate: TE ~ 0 (0.009" at 121 x 61) */
    o.inverse = 1;
    run("ease-off of the scene (3 / 12 / 0 um)", NULL, 0, &o, &pd);
    ENSURE(pd.failed == BR_PIPE_OK && pd.n_extrap == 0);
    const char *large[] = {"easeoff.profile_crowning_um=1000", "easeoff.lengthwise_crowning_um=1000", "easeoff.bias_um=1000"};
    run("ease-off 1000 / 1000 / 1000 um", large, 3, &o, &pl);
    ENSURE(pl.failed == BR_PIPE_OK || pl.failed == BR_PIPE_LTCA);
    if (pl.failed == BR_PIPE_OK) ENSURE_LE(pd.te_pp, pl.te_pp); /* more crowning, more TE */
    const char *neg[] = {"easeoff.profile_crowning_um=1000", "easeoff.lengthwise_crowning_um=1000", "easeoff.bias_um=-1000"};
    run("ease-off 1000 / 1000 / -1000 um", neg, 3, &o, &pl);
}

/* dV, dH at the CLI's bounds, and at the edge of contact: the dV where the path of contact first
   reaches an edge of a flank (bisected), with a valid result on both sides of it */
static void test_misalignment_edge(void)
{
    br_pipe_opts o = br_pipe_default_opts();
    br_pipe p;
    run("dV 0", NULL, 0, &o, &p);
    ENSURE(p.failed == BR_PIPE_OK && p.n_edge == 0);
    o.mis.dV = 5;
    run("dV +5 mm (the CLI bound)", NULL, 0, &o, &p);
    ENSURE(p.failed == BR_PIPE_OK && p.n_edge > 0); /* 5 mm more offset drives the contact to an edge */
    double lo = 0, hi = 5;
    for (int it = 0; it < 12; it++) {
        o.mis.dV = 0.5 * (lo + hi);
        br_pipe_run(g_scene, NULL, 0, &o, &p);
        ENSURE(p.failed == BR_PIPE_OK || p.failed == BR_PIPE_TCA);
        if (p.failed == BR_PIPE_OK && p.n_edge == 0) lo = o.mis.dV; else hi = o.mis.dV;
    }
    printf("  edge contact starts between dV = %.4f and %.4f mm\n", lo, hi);
    ENSURE(hi - lo < 5e-3);
    o.mis.dV = lo;
    run("dV just before edge contact", NULL, 0, &o, &p);
    ENSURE(p.failed == BR_PIPE_OK && p.n_edge == 0);
    o.mis.dV = hi;
    run("dV just into edge contact", NULL, 0, &o, &p);
    ENSURE(p.failed == BR_PIPE_OK && p.n_edge > 0);
    const double edges[][2] = {{-5, 0}, {0, 5}, {0, -5}, {5, 5}, {-5, -5}, {0.3, -0.3}};
    for (size_t k = 0; k < sizeof edges / sizeof *edges; k++) {
        char what[64];
        o.mis.dV = edges[k][0];
        o.mis.dH = edges[k][1];
        snprintf(what, sizeof what, "dV %+.1f, dH %+.1f mm", edges[k][0], edges[k][1]);
        run(what, NULL, 0, &o, &p); /* the checks are inside: finite or named */
    }
}

/* a gear set with only the required keys (the cutter radius, angles and widths computed) */
static void sized(const char *what, int z1, int z2, double module, double offset_ratio, int fine, br_pipe *p)
{
    char text[512];
    double de2 = module * z2;
    snprintf(text, sizeof text,
             "[pair]\nmethod = 1\noffset_mm = %.6g\n[pinion]\nteeth = %d\nhand = left\nspiral_angle_deg = 45\n"
             "[gear]\nteeth = %d\nmodule_mm = %.6g\nface_width_mm = %.6g\n",
             offset_ratio * de2, z1, z2, module, 0.15 * de2);
    br_pipe_opts o = br_pipe_default_opts();
    if (fine) { o.n1 = 121; o.n2 = 61; } /* the CLI's grid: on 41 x 21 a cell with one fillet node covers more */
    br_pipe_run(text, NULL, 0, &o, p);
    show(what, p);
}

/* the smallest tooth counts and the largest gear the ranges allow */
static void test_sizes(void)
{
    br_pipe p;
    sized("3 / 3 teeth, module 5", 3, 3, 5, 0.05, 0, &p);
    /* contact ratio below one and undercut flanks: a result, but flagged as not the real flank's */
    ENSURE(p.failed != BR_PIPE_OK || p.n_extrap > 0);
    sized("3 / 40 teeth, module 5", 3, 40, 5, 0.1, 0, &p);
    sized("5 / 11 teeth, module 5", 5, 11, 5, 0.05, 0, &p);
    sized("200 / 400 teeth, 5000 mm", 200, 400, 12.5, 0.05, 0, &p);
    sized("12 / 400 teeth, 5000 mm", 12, 400, 12.5, 0.1, 0, &p);
    sized("9 / 37 teeth, module 0.05 mm", 9, 37, 0.05, 0.1, 0, &p);
    sized("9 / 37 teeth, module 100 mm", 9, 37, 100, 0.1, 0, &p);
    sized("10 / 41 teeth, module 5 (a middle one)", 10, 41, 5, 0.1, 1, &p);
    ENSURE(p.failed == BR_PIPE_OK && p.n_extrap == 0);
}

/* the largest offset the blank design takes for this gear set, and the pipeline at it */
static void test_offset_limit(void)
{
    static br_spec s;
    static br_design d;
    char err[BR_ERR_MAX], set[64];
    const char *sets[1] = {set};
    double lo = 25.4, hi = 1000;
    for (int it = 0; it < 30; it++) {
        double mid = 0.5 * (lo + hi);
        snprintf(set, sizeof set, "pair.offset_mm=%.9g", mid);
        int bad = br_spec_load_string(g_scene, "pipe.ini", sets, 1, &s, err, sizeof err) ||
                  br_design_compile(&s, &d, err, sizeof err);
        if (bad) { br_pipe_named(err); hi = mid; } else lo = mid;
    }
    printf("  the blank design takes offsets up to %.4f mm (E/d_e2 = %.3f)\n", lo, lo / 294.996);
    ENSURE(lo > 25.4 && hi < 1000);
    br_pipe_opts o = br_pipe_default_opts();
    o.inverse = 1;
    br_pipe p;
    snprintf(set, sizeof set, "pair.offset_mm=%.9g", lo);
    run("offset at the limit", sets, 1, &o, &p);
    snprintf(set, sizeof set, "pair.offset_mm=%.9g", hi * 1.001);
    run("offset just past the limit", sets, 1, &o, &p);
    ENSURE(p.failed == BR_PIPE_BLANK);
}

int main(void)
{
    read_scene();
    RUN(test_easeoff);
    RUN(test_misalignment_edge);
    RUN(test_sizes);
    RUN(test_offset_limit);
    return TEST_EXIT();
}
