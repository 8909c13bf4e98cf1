/* Alignment shift from a contact pattern: descriptor matching by Gauss-Newton. */
#include "rigs/align.h"
#include "util/mem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

br_align_opts br_align_default_opts(void)
{
    br_align_opts o = {BR_DRIVE, 0.5, 0};
    return o;
}

int br_pattern_descriptors(const double *w, int n1, int n2, double d[5])
{
    double W = 0, c1 = 0, c2 = 0;
    for (int i = 0; i < n1; i++)
        for (int j = 0; j < n2; j++) {
            double v = w[i * n2 + j];
            if (!(v > 0)) continue;
            W += v; c1 += v * (i + 0.5) / n1; c2 += v * (j + 0.5) / n2;
        }
    if (!(W > 0)) return -1;
    c1 /= W; c2 /= W;
    double m11 = 0, m22 = 0, m12 = 0;
    for (int i = 0; i < n1; i++)
        for (int j = 0; j < n2; j++) {
            double v = w[i * n2 + j], a = (i + 0.5) / n1 - c1, b = (j + 0.5) / n2 - c2;
            if (!(v > 0)) continue;
            m11 += v * a * a; m22 += v * b * b; m12 += v * a * b;
        }
    d[0] = c1; d[1] = c2; d[2] = sqrt(m11 / W); d[3] = sqrt(m22 / W);
    d[4] = m12 / W / fmax(d[2] * d[3], 1e-12) * 0.1; /* correlation, weighted down */
    return 0;
}

int br_align_simulate(const br_gearset *gs, const br_align_opts *o, double dV, double dH, int n1, int n2, double *w)
{
    br_misalign m = {dV, dH, 0, 0};
    int rc = 0;
    if (o->torque_gear > 0) {
        br_ltca_opts lo = br_ltca_default_opts();
        lo.side = o->side; lo.mis = m; lo.torque_gear = o->torque_gear;
        lo.n_pos = 11; lo.n_strips = 21; lo.n_cells = 9; lo.pattern_n1 = n1; lo.pattern_n2 = n2;
        br_ltca_result *r = br_malloc(1, sizeof *r, "an LTCA result");
        if (br_ltca_run(gs, &lo, r)) rc = -1;
        for (long c = 0; !rc && c < (long)n1 * n2; c++) w[c] = r->pressure.gap_um[c];
        br_ltca_free(r);
        free(r);
        return rc;
    }
    br_tca_opts t = br_tca_default_opts();
    t.side = o->side; t.mis = m; t.ellipses = 0; t.n_pos = 41;
    br_tca_result *r = br_malloc(1, sizeof *r, "a TCA result");
    br_pattern p;
    if (br_pattern_alloc(&p, n1, n2)) { free(r); return -1; }
    if (br_tca_run(gs, &t, r)) rc = -1;
    else br_pattern_marking(gs, &t, r, BR_DELTA_MARK, &p);
    for (long c = 0; !rc && c < (long)n1 * n2; c++) w[c] = fmax(0.0, BR_DELTA_MARK * 1e3 - p.gap_um[c]);
    br_pattern_free(&p);
    free(r);
    return rc;
}

typedef struct fit_ctx { const br_gearset *gs; const br_align_opts *o; int n1, n2; double *w; const double *want; int evals; } fit_ctx;

/* descriptor residual (5) at x = (dV, dH); INFINITY when there is no pattern */
static double resid(fit_ctx *c, const double x[2], double r[5])
{
    double d[5];
    c->evals++;
    if (br_align_simulate(c->gs, c->o, x[0], x[1], c->n1, c->n2, c->w) || br_pattern_descriptors(c->w, c->n1, c->n2, d)) {
        for (int k = 0; k < 5; k++) r[k] = INFINITY;
        return INFINITY;
    }
    double n = 0;
    for (int k = 0; k < 5; k++) { r[k] = d[k] - c->want[k]; n += r[k] * r[k]; }
    return sqrt(n);
}

/* Levenberg-Marquardt steps from x */
static void lm(fit_ctx *c, double x[2], double *fn, double limit)
{
    double r[5], rp[5], J[5][2], h = 0.004, mu = 1e-4;
    *fn = resid(c, x, r);
    for (int it = 0; it < 25 && isfinite(*fn) && *fn > 1e-9; it++) {
        for (int j = 0; j < 2; j++) {
            double xp[2] = {x[0], x[1]};
            xp[j] += h;
            resid(c, xp, rp);
            for (int k = 0; k < 5; k++) J[k][j] = (rp[k] - r[k]) / h;
        }
        double A[3] = {0}, g[2] = {0};
        for (int k = 0; k < 5; k++) {
            A[0] += J[k][0] * J[k][0]; A[1] += J[k][0] * J[k][1]; A[2] += J[k][1] * J[k][1];
            g[0] += J[k][0] * r[k]; g[1] += J[k][1] * r[k];
        }
        int improved = 0;
        for (int t = 0; t < 8 && !improved; t++, mu *= 10) {
            double a = A[0] * (1 + mu), b = A[1], d = A[2] * (1 + mu), det = a * d - b * b;
            if (!(det > 0)) continue;
            double xn[2] = {x[0] - (d * g[0] - b * g[1]) / det, x[1] - (a * g[1] - b * g[0]) / det}, rn[5];
            xn[0] = fmin(fmax(xn[0], -limit), limit); xn[1] = fmin(fmax(xn[1], -limit), limit);
            double f = resid(c, xn, rn);
            if (f < *fn) { x[0] = xn[0]; x[1] = xn[1]; *fn = f; memcpy(r, rn, sizeof r); improved = 1; mu *= 0.01; }
        }
        if (!improved || fabs(h) < 0) break;
        if (*fn < 2e-6) h = 0.001;
    }
}

int br_align_pattern(const br_gearset *gs, const br_align_opts *o, const double *w, int n1, int n2, br_align_result *res)
{
    memset(res, 0, sizeof *res);
    if (br_pattern_descriptors(w, n1, n2, res->desc)) return 2;
    fit_ctx c = {gs, o, n1, n2, br_malloc((size_t)n1 * n2, sizeof(double), "a pattern"), res->desc, 0};
    double best = INFINITY, x[2] = {0, 0}, r[5];
    int n = o->torque_gear > 0 ? 5 : 9;
    for (int a = 0; a < n; a++)
        for (int b = 0; b < n; b++) {
            double y[2] = {o->limit * (2.0 * a / (n - 1) - 1), o->limit * (2.0 * b / (n - 1) - 1)}, f = resid(&c, y, r);
            if (f < best) { best = f; x[0] = y[0]; x[1] = y[1]; }
        }
    if (!isfinite(best)) { free(c.w); return 3; }
    double fn;
    lm(&c, x, &fn, o->limit);
    res->dV = x[0]; res->dH = x[1]; res->resid = fn; res->evals = c.evals;
    free(c.w);
    return 0;
}
