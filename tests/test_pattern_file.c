/* The contact-pattern reader of `align` (rigs/pattern_file.h) and the checked allocator
   (util/mem.h): what loads, what is refused with which message, and that an allocation failure
   reaches the handler with its size and purpose. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "rigs/pattern_file.h"
#include "scenes/spec.h"
#include "tests/test.h"
#include "util/mem.h"

#include <setjmp.h>
#include <stdint.h>
#include <string.h>
#include <unistd.h>

static char g_err[BR_ERR_MAX];

static int parse(const char *text, br_pattern_map *m)
{
    g_err[0] = 0;
    return br_pattern_map_parse("p.csv", text, strlen(text), m, g_err, sizeof g_err);
}

/* an error with this text in its message, and an empty map */
static void ensure_refused(const char *text, const char *says)
{
    br_pattern_map m;
    int rc = parse(text, &m);
    ENSURE(rc == 2);
    ENSURE(m.v == NULL && m.n1 == 0 && m.n2 == 0);
    if (!strstr(g_err, says)) fprintf(stderr, "message '%s' lacks '%s'\n", g_err, says);
    ENSURE(strstr(g_err, says) != NULL);
}

static void test_csv_grid(void)
{
    char text[4096];
    int n = snprintf(text, sizeof text, "s1,s2,value\r\n");
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 2; j++) n += snprintf(text + n, sizeof text - n, "%.6f,%.6f,%d\r\n", (i + 0.5) / 3, (j + 0.5) / 2, i * 2 + j);
    br_pattern_map m;
    ENSURE(parse(text, &m) == 0);
    ENSURE(m.n1 == 3 && m.n2 == 2 && m.torque == -1);
    for (int k = 0; k < 6 && m.v; k++) ENSURE_NEAR(m.v[k], k, 0);
    br_pattern_map_free(&m);
}

static void test_csv_refused(void)
{
    /* node coordinates instead of cell centres: the old reader took them as centres */
    ensure_refused("s1,s2,value\n0,0,1\n0,1,1\n1,0,1\n1,1,1\n", "data row 1: s1 0, s2 0: expected the cell centre 0.25, 0.25 of a 2 x 2 grid");
    ensure_refused("s1,s2,value\n0.25,0.25,1\n0.25,0.75,1\n0.75,0.25,1\n0.75,0.75,-1\n", "p.csv:5: expected s1,s2,value");
    ensure_refused("s1,s2,value\n0.25,0.25,1\n0.25,0.75,1 x\n", "p.csv:3:");
    ensure_refused("s1,s2,value\n0.25,0.25,1e999\n", "p.csv:2:");
    ensure_refused("s1,s2,value\n0.25,0.25,1\n0.25,0.75,1\n0.75,0.25,1\n", "3 rows: expected an s1-major grid");
    ensure_refused("s,t,value\n", "p.csv:1: expected the header s1,s2,value");
    ensure_refused("", "p.csv:1: expected the header");
}

static void test_json(void)
{
    br_pattern_map m;
    ENSURE(parse("{\"pattern\":{\"n_s1\":2,\"n_s2\":2,\"values\":[9,9,9,9]},\"torque_gear_Nm\":20,"
                 "\"marking_pattern\":{\"n_s1\":2,\"n_s2\":3,\"values\":[0,1,2,3,4,5]}}", &m) == 0);
    ENSURE(m.n1 == 2 && m.n2 == 3 && m.torque == -1); /* the marking pattern wins */
    br_pattern_map_free(&m);
    ENSURE(parse("{\"pattern\":{\"n_s1\":2,\"n_s2\":2,\"values\":[0,1,2,3]},\"torque_gear_Nm\":20}", &m) == 0);
    ENSURE_NEAR(m.torque, 20e3, 0);
    br_pattern_map_free(&m);
    ensure_refused("{\"pattern\":{\"n_s1\":2,\"n_s2\":2,\"values\":[0,1,2,3]}}", "needs torque_gear_Nm");
    ensure_refused("{\"n_s1\":2.5,\"n_s2\":2,\"values\":[0,1,2,3]}", "expected integers n_s1, n_s2 in [2, 1000]");
    ensure_refused("{\"n_s1\":2,\"n_s2\":2,\"values\":[0,1,2]}", "an array of n_s1 x n_s2 = 4 numbers");
    ensure_refused("{\"n_s1\":2,\"n_s2\":2,\"values\":[0,1,2,\"x\"]}", "value 4: expected a finite number >= 0");
    ensure_refused("{\"n_s1\":2,", "not valid JSON at byte");
    br_pattern_map z;
    ENSURE(br_pattern_map_parse("p.json", "{\"n_s1\":2}\0zz", 13, &z, g_err, sizeof g_err) == 2);
    ENSURE(strstr(g_err, "a NUL byte") != NULL);
}

static void test_files(void)
{
    char dir[] = "/tmp/bevelrig-patfile-XXXXXX", path[128];
    if (!mkdtemp(dir)) { ENSURE(0); return; }
    br_pattern_map m;
    ENSURE(br_pattern_map_read(dir, &m, g_err, sizeof g_err) == 2); /* a folder */
    ENSURE(strstr(g_err, "cannot read") != NULL);
    snprintf(path, sizeof path, "%s/missing.csv", dir);
    ENSURE(br_pattern_map_read(path, &m, g_err, sizeof g_err) == 2);
    ENSURE(strstr(g_err, "missing.csv: cannot open") != NULL);
    /* one byte over the size limit (sparse): refused, not silently cut as before */
    snprintf(path, sizeof path, "%s/big.csv", dir);
    FILE *fp = fopen(path, "wb");
    ENSURE(fp && fputs("s1,s2,value\n", fp) >= 0 && fseek(fp, BR_PATFILE_MAX_BYTES, SEEK_SET) == 0 && fputc('\n', fp) != EOF);
    if (fp) fclose(fp);
    ENSURE(br_pattern_map_read(path, &m, g_err, sizeof g_err) == 2);
    ENSURE(strstr(g_err, "larger than 67108864 bytes") != NULL);
    unlink(path);
    rmdir(dir);
}

/* ---- the checked allocator ---- */
static jmp_buf g_jmp;
static size_t g_bytes;
static const char *g_what;

/* under AddressSanitizer a too-large malloc must return NULL (as libc's does), not abort */
const char *__asan_default_options(void);
const char *__asan_default_options(void) { return "allocator_may_return_null=1"; }

static void catch_oom(size_t bytes, const char *what)
{
    g_bytes = bytes;
    g_what = what;
    longjmp(g_jmp, 1);
}

static void test_alloc_failure(void)
{
    br_oom_handler old = br_set_oom_handler(catch_oom);
    volatile int reached = 0;
    if (!setjmp(g_jmp)) { (void)br_malloc(SIZE_MAX / 8, 16, "an overflowing product"); reached = 1; }
    ENSURE(!reached && g_bytes == SIZE_MAX && !strcmp(g_what, "an overflowing product"));
    g_what = NULL;
    if (!setjmp(g_jmp)) { (void)br_calloc(SIZE_MAX / 4, 2, "a huge block"); reached = 1; }
    ENSURE(!reached && g_what && !strcmp(g_what, "a huge block"));
    void *p = br_malloc(0, 8, "empty");
    ENSURE(p != NULL); /* an empty array is a valid block */
    free(p);
    br_set_oom_handler(old);
    char b[32];
    ENSURE(!strcmp(br_mem_str(3.2e9, b, sizeof b), "3.2 GB"));
    ENSURE(!strcmp(br_mem_str(512, b, sizeof b), "512 B"));
}

int main(void)
{
    RUN(test_csv_grid);
    RUN(test_csv_refused);
    RUN(test_json);
    RUN(test_files);
    RUN(test_alloc_failure);
    return TEST_EXIT();
}
