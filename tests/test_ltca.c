/* Loaded TCA: Hertz on a strip, the unloaded limit, the torque balance, grid convergence, mesh
   stiffness, and load sharing that lowers the TE. */
#include <math.h>
#include <string.h>

#include "contact/compliance.h"
#include "contact/ltca.h"
#include "tests/geom_fixture.h"
#include "tests/test.h"

static br_ltca_result R, R2;

/* Hertz line contact: b = sqrt(4 q R / (pi E*)), p0 = 2 q / (pi b), within 10 %, also when the
   first window's cells are wider than the whole contact (the strip refines around it) */
static void test_hertz_strip(void)
{
    double Es = br_composite_modulus(206e3, 0.3, 206e3, 0.3);
    double cases[3][3] = {{20, 100, 1.0}, {5, 20, 1.0}, {50, 5, 2.0}}; /* R mm, q N/mm, first window mm */
    for (int k = 0; k < 3; k++) {
        double Rr = cases[k][0], q = cases[k][1], W = cases[k][2], b, p;
        double bH = sqrt(4 * q * Rr / (BR_PI * Es)), p0 = 2 * q / (BR_PI * bH);
        ENSURE(br_ltca_strip_hertz(Rr, q, 10, Es, 31, W, &b, &p) == 0);
        printf("  R %.0f q %.0f: b %.4f mm (Hertz %.4f, first cell %.3f mm), p %.0f MPa (Hertz %.0f)\n", Rr, q, b, bH,
               2 * W / 31, p, p0);
        ENSURE_LE(fabs(b - bH), 0.1 * bH);
        ENSURE_LE(fabs(p - p0), 0.1 * p0);
    }
}

static br_gearset *GS;

static void run(br_ltca_result *r, double torque_Nm, int strips, int cells, int pos)
{
    br_ltca_opts o = br_ltca_default_opts();
    o.torque_gear = torque_Nm * 1e3;
    o.n_strips = strips; o.n_cells = cells; o.n_pos = pos;
    ENSURE(br_ltca_run(GS, &o, r) == 0);
}

/* a grid whose cell matrices would not fit is refused with the reason, before any allocation
   (201 x 61 cells would need about 5 GB of cell matrices) */
static void test_grid_limit(void)
{
    br_ltca_opts o = br_ltca_default_opts();
    o.torque_gear = 20e3;
    o.n_strips = BR_LTCA_MAX_STRIPS; o.n_cells = BR_LTCA_MAX_CELLS;
    ENSURE(br_ltca_run(GS, &o, &R) == 2);
    ENSURE(strstr(R.warning, "strips x cells <= 2500") && strstr(R.warning, "got 41, 201, 61"));
    ENSURE(R.n == 0 && R.pressure.gap_um == NULL);
    br_ltca_free(&R);
}

/* torque -> 0 gives the unloaded TE; the loads carry the applied torque */
static void test_limits_and_balance(void)
{
    run(&R, 1e-4, 21, 11, 21);
    printf("  0.1 N mm: loaded TE p-p %.5f\", unloaded %.5f\"\n", R.te_pp / BR_ARCSEC, R.te_pp_unloaded / BR_ARCSEC);
    ENSURE_LE(fabs(R.te_pp - R.te_pp_unloaded) / BR_ARCSEC, 0.01);
    br_ltca_free(&R);
    run(&R, 20, 21, 11, 21);
    double emax = 0, pmax = 0;
    for (int i = 0; i < R.n; i++) {
        emax = fmax(emax, fabs(R.pos[i].torque_gear - 20e3) / 20e3);
        pmax = fmax(pmax, fabs(R.pos[i].torque_pinion / 20e3 - GS->a.m21) / GS->a.m21);
    }
    printf("  20 N m: largest torque error %.2e (gear), pinion/gear torque vs z1/z2 %.2e\n", emax, pmax);
    ENSURE_LE(emax, 1e-3);
    ENSURE_LE(pmax, 0.02); /* the instantaneous ratio differs from z1/z2 by the TE slope and the ease-off */
    br_ltca_free(&R);
}

/* doubling strips, cells and positions changes the loaded TE p-p by < 1 % (from the default
   41 x 15 cells and 21 positions; the doubled grid takes minutes, so quick doubles the positions
   and steps the cells by 1.5) */
static int g_long = 0;
static void test_grid_convergence(void)
{
    int a[3] = {41, 15, 21}, b[3] = {81, 29, 41};
    if (!g_long) { a[2] = 11; b[0] = 61; b[1] = 21; b[2] = 21; }
    run(&R, 20, a[0], a[1], a[2]);
    run(&R2, 20, b[0], b[1], b[2]);
    printf("  loaded TE p-p %.4f\" (%dx%d, %d pos) -> %.4f\" (%dx%d, %d pos)\n", R.te_pp / BR_ARCSEC, a[0], a[1], a[2],
           R2.te_pp / BR_ARCSEC, b[0], b[1], b[2]);
    ENSURE_LE(fabs(R.te_pp - R2.te_pp), 0.01 * R2.te_pp);
    br_ltca_free(&R);
    br_ltca_free(&R2);
}

/* mesh stiffness near ISO 10300's c_gamma ~ 20 N/(mm um) for steel (+-50 %) */
static void test_mesh_stiffness(void)
{
    run(&R, 200, 21, 11, 11);
    printf("  mesh stiffness %.2f N/(mm um) at 200 N m\n", R.stiffness);
    ENSURE(R.stiffness > 10 && R.stiffness < 30);
    br_ltca_free(&R);
}

/* the loaded TE p-p falls as the torque rises from light load, while a second pair shares */
static void test_te_falls_with_load(void)
{
    double prev = INFINITY, t[3] = {2, 20, 200};
    for (int k = 0; k < 3; k++) {
        run(&R, t[k], 21, 11, 21);
        printf("  %5.0f N m: loaded TE p-p %.3f\", mean %.3f\", second pair share %.2f\n", t[k], R.te_pp / BR_ARCSEC,
               R.pos[R.n / 2].te / BR_ARCSEC, R.share_max);
        ENSURE(R.te_pp < prev);
        if (k > 0) ENSURE(R.share_max > 0.2);
        prev = R.te_pp;
        br_ltca_free(&R);
    }
}

int main(int argc, char **argv)
{
    g_long = argc > 1 && !strcmp(argv[1], "--long");
    RUN(test_hertz_strip);
    GS = fixture_build("hypoid-8x39.ini", NULL, 0, 121, 61, 1);
    RUN(test_grid_limit);
    RUN(test_limits_and_balance);
    RUN(test_grid_convergence);
    RUN(test_mesh_stiffness);
    RUN(test_te_falls_with_load);
    fixture_free(GS);
    return TEST_EXIT();
}
