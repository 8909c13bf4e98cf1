/* Property test (issue 6): seeded random gear sets within the documented scene ranges. Each step
   (blank design, flanks, TCA, inverse TCA, loaded TCA at light load) returns a valid result or a
   named error; never NaN, a crash or a hang. Even ids are realistic gear sets, odd ids draw every
   key over its whole documented range. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "tests/pipeline.h"
#include "util/rng.h"

static int g_long = 0, g_verbose = 0, g_wide = 0; /* --long; -v prints every message; --wide: wide-range sets only */

/* log-uniform in [a, b] */
static double log_u(double u, double a, double b) { return a * pow(b / a, u); }

/* A scene drawn over the whole documented range of every key of docs/scene-keys.md ([pair],
   [pinion], [gear], [tooth], [easeoff], [cutter]; sizes log-uniform): mostly not a gear anyone
   would make, so mostly refused with a message, but never NaN, a crash or a hang. */
static void wide_scene(uint64_t id, char *buf, size_t n)
{
    double u[24];
    for (int k = 0; k < 24; k++) u[k] = br_rng_uniform(2027, id, (uint64_t)k);
    int z1 = 3 + (int)(u[0] * 198), z2 = z1 + (int)(u[1] * (401 - z1)), method = u[2] < 0.3 ? 0 : 1;
    double module = log_u(u[3], 0.05, 100), de2 = module * z2;
    if (de2 > 4999) module = 4999.0 / z2; /* the cross-check's bound, itself tested in test_spec */
    snprintf(buf, n,
             "[pair]\nmethod = %d\noffset_mm = %.6g\nshaft_angle_deg = %.6g\nbacklash_mm = %.6g\n"
             "[pinion]\nteeth = %d\nhand = %s\nspiral_angle_deg = %.6g\n%s%.6g\n"
             "[gear]\nteeth = %d\nmodule_mm = %.6g\nface_width_mm = %.6g\ntaper = %s\n"
             "[cutter]\nradius_mm = %.6g\n"
             "[tooth]\npressure_angle_drive_deg = %.6g\npressure_angle_coast_deg = %.6g\n"
             "limit_pressure_angle_factor = %.6g\naddendum_factor = %.6g\ndedendum_factor = %.6g\n"
             "profile_shift = %.6g\nthickness_factor = %.6g\n"
             "[easeoff]\nprofile_crowning_um = %.6g\nlengthwise_crowning_um = %.6g\nbias_um = %.6g\n",
             method, method ? (u[4] < 0.2 ? 0.0 : log_u(u[4], 1e-3, 1000)) : 0.0, 1 + 178 * u[5], 10 * u[6] * u[6],
             z1, u[7] < 0.5 ? "left" : "right", 69.9 * u[8], u[9] < 0.5 ? "# computed face width " : "face_width_mm = ",
             log_u(u[10], 0.01, 1000), z2, module, log_u(u[11], 0.01, 1000),
             (const char *[]){"standard", "uniform", "duplex", "trl"}[(int)(u[12] * 4)], log_u(u[13], 0.1, 1000),
             0.1 + 44.8 * u[14], 0.1 + 44.8 * u[15], u[16], 0.01 + 1.99 * u[17], 0.01 + 2.49 * u[18], 2 * u[19] - 1,
             u[20] - 0.5, u[21] < 0.3 ? 0.0 : log_u(u[21], 0.01, 1000), u[22] < 0.3 ? 0.0 : log_u(u[22], 0.01, 1000),
             2000 * u[23] - 1000);
}

/* a random scene text of a realistic gear set (within the documented ranges) */
static void random_scene(uint64_t id, char *buf, size_t n)
{
    double u[12];
    for (int k = 0; k < 12; k++) u[k] = br_rng_uniform(2026, id, (uint64_t)k);
    int z1 = 5 + (int)(u[0] * 26), z2 = z1 + (int)(u[1] * 60), method = u[2] < 0.3 ? 0 : 1;
    double module = 2 + 8 * u[3], face = (0.1 + 0.25 * u[4]) * module * z2 / 2;
    double offset = method ? u[5] * 0.15 * module * z2 : 0, beta = 20 + 30 * u[6];
    snprintf(buf, n,
             "[pair]\nmethod = %d\noffset_mm = %.4f\nshaft_angle_deg = %.3f\n"
             "[pinion]\nteeth = %d\nhand = %s\nspiral_angle_deg = %.3f\n"
             "[gear]\nteeth = %d\nmodule_mm = %.4f\nface_width_mm = %.4f\n"
             "[tooth]\nprofile_shift = %.3f\npressure_angle_drive_deg = %.2f\n"
             "[easeoff]\nprofile_crowning_um = %.2f\nlengthwise_crowning_um = %.2f\nbias_um = %.2f\n",
             method, offset, 80 + 20 * u[7], z1, u[8] < 0.5 ? "left" : "right", beta, z2, module, face,
             0.5 * u[9] - 0.1, 16 + 8 * u[10], 2 + 10 * u[11], 10 + 40 * u[11], 0.0);
}

/* one gear set through every step; counts what failed with a named error */
static void one_set(uint64_t id, int counts[BR_PIPE_STEPS])
{
    char text[2048];
    if (id % 2) wide_scene(id, text, sizeof text);
    else random_scene(id, text, sizeof text);
    br_pipe_opts o = br_pipe_default_opts();
    o.mis.dV = 0.05 * (2 * br_rng_uniform(7, id, 0) - 1);
    o.mis.dH = 0.05 * (2 * br_rng_uniform(7, id, 1) - 1);
    o.inverse = id % 4 == 0; /* the inverse solve is the expensive step: every fourth set */
    br_pipe p;
    br_pipe_run(text, NULL, 0, &o, &p);
    if (p.failed == BR_PIPE_OK) return;
    counts[p.failed]++;
    if (g_verbose) printf("  set %llu, step %d: %s\n", (unsigned long long)id, p.failed, p.err);
}

static void test_random_gearsets(void)
{
    int n = g_long ? 10000 : 100, counts[2][BR_PIPE_STEPS] = {{0}};
    for (int i = g_wide; i < n; i += 1 + g_wide) one_set((uint64_t)i, counts[i % 2]);
    for (int w = g_wide; w < 2; w++) {
        int *c = counts[w];
        printf("  %d %s gear sets: %d rejected by the loader, %d without a blank, %d without flanks, %d without contact,"
               " %d without a loaded solution (all with a message)\n", n / 2, w ? "wide-range" : "realistic", c[0], c[1],
               c[2], c[3], c[4]);
    }
    int *c = counts[0];
    if (!g_wide) ENSURE(c[0] + c[1] + c[2] + c[3] < n / 8); /* most realistic random sets are real gears */
}

int main(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        g_long |= !strcmp(argv[i], "--long");
        g_verbose |= !strcmp(argv[i], "-v");
        g_wide |= !strcmp(argv[i], "--wide");
    }
    RUN(test_random_gearsets);
    return TEST_EXIT();
}
