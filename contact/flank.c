/* Flank grids: generation by marching, validity, spline, evaluation. */
#include "contact/flank.h"
#include "util/mem.h"

#include <stdlib.h>
#include <string.h>

int br_flank_alloc(br_flank *f, int member, int side, const br_chart *chart, int n1, int n2,
                   int with_par)
{
    memset(f, 0, sizeof *f);
    if (n1 < 4 || n2 < 4 || (long)n1 * n2 > BR_FLANK_MAX_NODES) return -1;
    size_t nn = (size_t)n1 * n2;
    f->member = member; f->side = side; f->chart = *chart; f->n1 = n1; f->n2 = n2;
    f->theta = br_calloc(nn, sizeof(double), "a flank grid");
    f->status = br_calloc(nn, 1, "a flank grid");
    f->par = with_par ? br_calloc(3 * nn, sizeof(double), "a flank grid") : NULL;
    f->nsign = 1.0;
    return 0;
}

void br_flank_free(br_flank *f)
{
    free(f->theta); free(f->status); free(f->par);
    br_bicubic_free(&f->sp);
    memset(f, 0, sizeof *f);
}

/* march one column from node (i, j0) outward in both profile directions */
static void march_column(br_flank *f, br_node_solver solve, void *ctx, int i, int j0,
                         const double *x0, int nx)
{
    for (int dir = 1; dir >= -1; dir -= 2) {
        double x[BR_MARCH_NX], keep[BR_MARCH_NX];
        memcpy(x, x0, sizeof(double) * nx);
        for (int j = j0 + dir; j >= 0 && j < f->n2; j += dir) {
            memcpy(keep, x, sizeof(double) * nx);
            if (solve(ctx, i, j, x) == BR_NODE_NOCONV) memcpy(x, keep, sizeof(double) * nx);
        }
    }
}

int br_flank_march(br_flank *f, br_node_solver solve, void *ctx, int i0, int j0, double *x0, int nx)
{
    if (nx > BR_MARCH_NX || solve(ctx, i0, j0, x0) == BR_NODE_NOCONV) return -1;
    march_column(f, solve, ctx, i0, j0, x0, nx);
    for (int dir = 1; dir >= -1; dir -= 2) {
        double xc[BR_MARCH_NX], keep[BR_MARCH_NX];
        memcpy(xc, x0, sizeof(double) * nx);
        for (int i = i0 + dir; i >= 0 && i < f->n1; i += dir) {
            memcpy(keep, xc, sizeof(double) * nx);
            if (solve(ctx, i, j0, xc) == BR_NODE_NOCONV) memcpy(xc, keep, sizeof(double) * nx);
            march_column(f, solve, ctx, i, j0, xc, nx);
        }
    }
    return 0;
}

typedef struct gen_ctx { br_flank *f; const br_generator *g; double phase; } gen_ctx;

/* solve generated node (i, j) from start x; store theta, par, status; x receives the solution */
static int gen_node(void *user, int i, int j, double *x)
{
    gen_ctx *c = user;
    br_flank *f = c->f;
    double R, Z, y[3] = {x[0], x[1], x[2]};
    br_chart_s_to_rz(&f->chart, br_flank_s1(f, i), br_flank_s2(f, j), &R, &Z);
    int st = br_gen_solve_rz(c->g, R, Z, y);
    int k = i * f->n2 + j;
    f->status[k] = (unsigned char)st;
    if (st == BR_NODE_NOCONV) return st;
    br_v3 rw, nw;
    br_gen_work(c->g, y[0], y[1], y[2], &rw, &nw);
    f->theta[k] = atan2(rw.y, rw.x) + c->phase;
    if (f->par) memcpy(f->par + 3 * k, y, sizeof y);
    memcpy(x, y, sizeof y);
    return st;
}

int br_flank_generate(br_flank *f, const br_generator *g, double phase)
{
    int i0 = f->n1 / 2, j0 = f->n2 / 2;
    double R, Z, x[3];
    br_chart_s_to_rz(&f->chart, br_flank_s1(f, i0), br_flank_s2(f, j0), &R, &Z);
    br_gen_start_rz(g, R, Z, x);
    for (int k = 0; k < f->n1 * f->n2; k++) f->status[k] = BR_NODE_NOCONV;
    gen_ctx c = {f, g, phase};
    return br_flank_march(f, gen_node, &c, i0, j0, x, 3);
}

/* invalid nodes of one column: quadratic extrapolation from the nearest three valid nodes (linear
   when only two), so the spline sees no kink at the edge of the valid flank */
static void fill_column(br_flank *f, int i)
{
    double *t = f->theta + i * f->n2;
    const unsigned char *s = f->status + i * f->n2;
    int lo = -1, hi = -1;
    for (int j = 0; j < f->n2; j++)
        if (s[j] == BR_NODE_OK) { if (lo < 0) lo = j; hi = j; }
    if (lo < 0 || hi == lo) return;
    for (int j = lo + 1; j < hi; j++) /* interior holes: linear between neighbours */
        if (s[j] != BR_NODE_OK) {
            int a = j - 1, b = j + 1;
            while (b < hi && s[b] != BR_NODE_OK) b++;
            t[j] = t[a] + (t[b] - t[a]) * (double)(j - a) / (b - a);
        }
    int quad = hi - lo >= 2;
    for (int j = 0; j < lo; j++) {
        double d = lo - j, a = t[lo], b = t[lo + 1], c = quad ? t[lo + 2] : 0;
        t[j] = quad ? a + d * (1.5 * a - 2 * b + 0.5 * c) + 0.5 * d * d * (a - 2 * b + c) : a + (a - b) * d;
    }
    for (int j = hi + 1; j < f->n2; j++) {
        double d = j - hi, a = t[hi], b = t[hi - 1], c = quad ? t[hi - 2] : 0;
        t[j] = quad ? a + d * (1.5 * a - 2 * b + 0.5 * c) + 0.5 * d * d * (a - 2 * b + c) : a + (a - b) * d;
    }
}

int br_flank_finish(br_flank *f, int i_ref, int j_ref, br_v3 n_ref)
{
    f->n_bad = 0;
    for (int k = 0; k < f->n1 * f->n2; k++) f->n_bad += f->status[k] != BR_NODE_OK;
    /* a flank spans far less than pi in polar angle: unwrap every node next to the reference */
    double ref = f->theta[i_ref * f->n2 + j_ref];
    for (int k = 0; k < f->n1 * f->n2; k++) f->theta[k] = ref + br_wrap_pi(f->theta[k] - ref);
    for (int i = 0; i < f->n1; i++) fill_column(f, i);
    br_bicubic_free(&f->sp);
    if (br_bicubic_build(&f->sp, f->n1, f->n2, 0, 1, 0, 1, f->theta)) return -1;
    f->nsign = 1.0;
    br_v3 r, n;
    br_flank_eval(f, br_flank_s1(f, i_ref), br_flank_s2(f, j_ref), &r, &n);
    if (v3_dot(n, n_ref) < 0) f->nsign = -1.0;
    return 0;
}

double br_flank_theta_rz(const br_flank *f, double R, double Z, double *tR, double *tZ)
{
    double s1, s2, ts1, ts2, J[4];
    br_chart_rz_to_s(&f->chart, R, Z, &s1, &s2);
    double th = br_bicubic_eval(&f->sp, s1, s2, &ts1, &ts2);
    br_chart_ds_drz(&f->chart, R, Z, J);
    *tR = ts1 * J[0] + ts2 * J[2];
    *tZ = ts1 * J[1] + ts2 * J[3];
    return th;
}

void br_flank_eval_rz(const br_flank *f, double R, double Z, br_v3 *r, br_v3 *n)
{
    double tR, tZ;
    double th = br_flank_theta_rz(f, R, Z, &tR, &tZ);
    double c = cos(th), s = sin(th);
    *r = v3(R * c, R * s, Z);
    /* gradient of F = atan2(y, x) - Theta(R, Z): e_theta/R - Theta_R e_R - Theta_Z e_z */
    br_v3 gF = v3(-s / R - tR * c, c / R - tR * s, -tZ);
    *n = v3_scale(gF, f->nsign / v3_norm(gF));
}

void br_flank_point(const br_flank *f, double s1, double s2, br_v3 *r)
{
    double R, Z;
    br_chart_s_to_rz(&f->chart, s1, s2, &R, &Z);
    double th = br_bicubic_eval(&f->sp, s1, s2, NULL, NULL);
    *r = v3(R * cos(th), R * sin(th), Z);
}

double br_flank_theta_at(const br_flank *f, double R, double Z)
{
    double s1, s2;
    br_chart_rz_to_s(&f->chart, R, Z, &s1, &s2);
    return br_bicubic_eval(&f->sp, s1, s2, NULL, NULL);
}

int br_flank_node_valid(const br_flank *f, double s1, double s2)
{
    int i = (int)lround(s1 * (f->n1 - 1)), j = (int)lround(s2 * (f->n2 - 1));
    if (i < 0 || j < 0 || i >= f->n1 || j >= f->n2) return 0;
    return f->status[i * f->n2 + j] == BR_NODE_OK;
}

int br_flank_cell_valid(const br_flank *f, double s1, double s2)
{
    if (!(s1 >= 0 && s1 <= 1 && s2 >= 0 && s2 <= 1)) return 0; /* also NaN, and before any (int) */
    int i = (int)floor(s1 * (f->n1 - 1)), j = (int)floor(s2 * (f->n2 - 1));
    if (i > f->n1 - 2) i = f->n1 - 2; /* s = 1: the last cell */
    if (j > f->n2 - 2) j = f->n2 - 2;
    const unsigned char *st = f->status + i * f->n2 + j;
    return st[0] == BR_NODE_OK && st[1] == BR_NODE_OK && st[f->n2] == BR_NODE_OK && st[f->n2 + 1] == BR_NODE_OK;
}

int br_flank_eval(const br_flank *f, double s1, double s2, br_v3 *r, br_v3 *n)
{
    double R, Z;
    br_chart_s_to_rz(&f->chart, s1, s2, &R, &Z);
    br_flank_eval_rz(f, R, Z, r, n);
    return br_flank_node_valid(f, s1, s2);
}
