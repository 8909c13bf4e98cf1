/* Inverse TCA: Gauss-Newton with trust region and a Nelder-Mead fallback. */
#include "contact/inverse.h"
#include "util/mem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

br_inverse_opts br_inverse_default_opts(void)
{
    br_inverse_opts o = {BR_DRIVE, 0.01, 0.3, 1.5, 1e-5, 30, 21};
    return o;
}

int br_inverse_centre(const br_gearset *gs, const br_backlash_lin *bl, const br_inverse_opts *o,
                      double dV, double dH, br_tca_result *r, double s[2], double *te_pp, int *edge)
{
    br_tca_opts t = br_tca_default_opts();
    t.side = o->side;
    t.n_pos = o->n_pos;
    t.ellipses = 0;
    t.mis = (br_misalign){dV, dH, br_backlash_dJ(bl, dV, dH), 0};
    if (br_tca_run(gs, &t, r) || !r->centre_ok) return -1;
    s[0] = r->centre.s1;
    s[1] = r->centre.s2;
    if (te_pp) *te_pp = r->te_pp;
    if (edge) { /* the centre's edge, else the first edge contact of the cycle */
        *edge = r->centre.edge;
        for (int i = 0; i < r->n && *edge == BR_EDGE_NONE; i++) *edge = r->s[i].edge;
    }
    return 0;
}

typedef struct inv_ctx {
    const br_gearset *gs; const br_backlash_lin *bl; const br_inverse_opts *o;
    br_tca_result *r; double t[2]; int evals;
    double best_x[2], best_f;  /* best point seen */
} inv_ctx;

/* residual vector and its inf norm at x = (dV, dH); INFINITY outside the bounds or no centre */
static double resid(inv_ctx *c, const double x[2], double f[2])
{
    double s[2];
    c->evals++;
    if (fabs(x[0]) > c->o->limit || fabs(x[1]) > c->o->limit ||
        br_inverse_centre(c->gs, c->bl, c->o, x[0], x[1], c->r, s, NULL, NULL))
        return f[0] = f[1] = INFINITY;
    f[0] = s[0] - c->t[0];
    f[1] = s[1] - c->t[1];
    double n = fmax(fabs(f[0]), fabs(f[1]));
    if (n < c->best_f) { c->best_f = n; c->best_x[0] = x[0]; c->best_x[1] = x[1]; }
    return n;
}

/* one damped Gauss-Newton step from x with residual f; returns 1 when it improved */
static int gn_step(inv_ctx *c, double x[2], double f[2], double *fn)
{
    double J[2][2], xp[2], fp[2], h = c->o->fd_step;
    for (int j = 0; j < 2; j++) {
        memcpy(xp, x, sizeof xp);
        xp[j] += h;
        if (!isfinite(resid(c, xp, fp))) { xp[j] = x[j] - h; if (!isfinite(resid(c, xp, fp))) return 0; h = -h; }
        J[0][j] = (fp[0] - f[0]) / h;
        J[1][j] = (fp[1] - f[1]) / h;
        h = fabs(h);
    }
    double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
    if (!(fabs(det) > 1e-12)) return 0;
    double d[2] = {-(J[1][1] * f[0] - J[0][1] * f[1]) / det, -(-J[1][0] * f[0] + J[0][0] * f[1]) / det};
    double len = hypot(d[0], d[1]);
    if (len > c->o->trust) { d[0] *= c->o->trust / len; d[1] *= c->o->trust / len; }
    for (int half = 0; half < 6; half++, d[0] *= 0.5, d[1] *= 0.5) {
        double xn[2] = {x[0] + d[0], x[1] + d[1]}, fnew[2], n = resid(c, xn, fnew);
        if (n < *fn) { memcpy(x, xn, sizeof xn); memcpy(f, fnew, sizeof fnew); *fn = n; return 1; }
    }
    return 0;
}

/* Nelder-Mead on |f|inf over (dV, dH), simplex size `size` around x */
static void nelder_mead(inv_ctx *c, double x[2], double size, int max_evals)
{
    double P[3][2] = {{x[0], x[1]}, {x[0] + size, x[1]}, {x[0], x[1] + size}}, F[3], f[2];
    for (int i = 0; i < 3; i++) F[i] = resid(c, P[i], f);
    for (int it = 0; it < max_evals && c->best_f > c->o->tol; it++) {
        int hi = 0, lo = 0;
        for (int i = 1; i < 3; i++) { if (F[i] > F[hi]) hi = i; if (F[i] < F[lo]) lo = i; }
        double cen[2] = {0, 0};
        for (int i = 0; i < 3; i++) if (i != hi) { cen[0] += 0.5 * P[i][0]; cen[1] += 0.5 * P[i][1]; }
        double xr[2] = {2 * cen[0] - P[hi][0], 2 * cen[1] - P[hi][1]}, fr = resid(c, xr, f);
        if (fr < F[lo]) {
            double xe[2] = {3 * cen[0] - 2 * P[hi][0], 3 * cen[1] - 2 * P[hi][1]}, fe = resid(c, xe, f);
            if (fe < fr) { memcpy(P[hi], xe, sizeof xe); F[hi] = fe; } else { memcpy(P[hi], xr, sizeof xr); F[hi] = fr; }
        } else if (fr < F[hi]) {
            memcpy(P[hi], xr, sizeof xr); F[hi] = fr;
        } else {
            double xc[2] = {0.5 * (cen[0] + P[hi][0]), 0.5 * (cen[1] + P[hi][1])}, fc = resid(c, xc, f);
            if (fc < F[hi]) { memcpy(P[hi], xc, sizeof xc); F[hi] = fc; }
            else for (int i = 0; i < 3; i++) if (i != lo) {
                P[i][0] = 0.5 * (P[i][0] + P[lo][0]); P[i][1] = 0.5 * (P[i][1] + P[lo][1]);
                F[i] = resid(c, P[i], f);
            }
        }
        if (fabs(P[0][0] - P[1][0]) + fabs(P[0][1] - P[2][1]) + fabs(P[1][1] - P[2][1]) < 1e-7) break;
    }
}

static int gauss_newton(inv_ctx *c, double x[2], double f[2], double *fn, int max_iter)
{
    int it = 0;
    for (; it < max_iter && *fn > c->o->tol; it++)
        if (!isfinite(*fn) || !gn_step(c, x, f, fn)) break;
    return it;
}

/* restart Gauss-Newton from the three nodes of a 7 x 7 forward map of (dV, dH) whose centres are
   nearest the target (the centre map is not one-to-one: another basin may hold the target) */
static void map_restarts(inv_ctx *c, double x[2], double f[2], double *fn, int *iters)
{
    double lim = fmin(1.0, c->o->limit), cand[3][2] = {{0}}, cf[3] = {INFINITY, INFINITY, INFINITY}, g[2];
    for (int a = 0; a < 7; a++)
        for (int b = 0; b < 7; b++) {
            double y[2] = {lim * (a - 3) / 3.0, lim * (b - 3) / 3.0}, n = resid(c, y, g);
            for (int k = 0; k < 3; k++)
                if (n < cf[k]) {
                    for (int m = 2; m > k; m--) { cf[m] = cf[m - 1]; cand[m][0] = cand[m - 1][0]; cand[m][1] = cand[m - 1][1]; }
                    cf[k] = n; cand[k][0] = y[0]; cand[k][1] = y[1];
                    break;
                }
        }
    for (int k = 0; k < 3 && c->best_f > c->o->tol && isfinite(cf[k]); k++) {
        double y[2] = {cand[k][0], cand[k][1]}, h[2], n = resid(c, y, h);
        *iters += gauss_newton(c, y, h, &n, c->o->max_iter);
    }
    x[0] = c->best_x[0]; x[1] = c->best_x[1];
    *fn = resid(c, x, f);
}

int br_inverse_solve(const br_gearset *gs, const br_backlash_lin *bl, const br_inverse_opts *o,
                     double s1t, double s2t, const double *start, br_inverse_result *out)
{
    memset(out, 0, sizeof *out);
    br_tca_result *r = br_malloc(1, sizeof *r, "a TCA result");
    inv_ctx c = {gs, bl, o, r, {s1t, s2t}, 0, {0, 0}, INFINITY};
    double x[2] = {start ? start[0] : 0, start ? start[1] : 0}, f[2], fn = resid(&c, x, f);
    out->iters = gauss_newton(&c, x, f, &fn, o->max_iter);
    if (c.best_f > o->tol) map_restarts(&c, x, f, &fn, &out->iters);
    if (c.best_f > o->tol && isfinite(c.best_f)) { /* stalled: the centre is not smooth here */
        out->fallback = 1;
        memcpy(x, c.best_x, sizeof x);
        nelder_mead(&c, x, 0.03, 120);
        memcpy(x, c.best_x, sizeof x);
        double fn2 = fn;
        resid(&c, x, f);
        fn = fmax(fabs(f[0]), fabs(f[1]));
        for (int it = 0; it < 6 && fn > o->tol && gn_step(&c, x, f, &fn); it++) {}
        (void)fn2;
        /* a jump inside the FD step stalls the Jacobian: polish with a five times smaller step */
        br_inverse_opts fine = *o;
        fine.fd_step = 0.2 * o->fd_step;
        c.o = &fine;
        memcpy(x, c.best_x, sizeof x);
        fn = resid(&c, x, f);
        for (int it = 0; it < 8 && fn > o->tol && gn_step(&c, x, f, &fn); it++) {}
        c.o = o;
    }
    if (!isfinite(c.best_f)) {
        out->status = BR_INV_NO_CONTACT;
        snprintf(out->msg, sizeof out->msg, "no contact centre anywhere on the search path");
        free(r);
        return -1;
    }
    x[0] = c.best_x[0]; x[1] = c.best_x[1];
    double s[2];
    br_inverse_centre(gs, bl, o, x[0], x[1], r, s, &out->te_pp, &out->edge);
    out->dV = x[0]; out->dH = x[1]; out->dJ = br_backlash_dJ(bl, x[0], x[1]);
    out->s1 = s[0]; out->s2 = s[1];
    out->resid = c.best_f;
    out->backlash_mm = br_backlash_change_mm(bl, out->dV, out->dH, out->dJ);
    out->evals = c.evals;
    out->status = c.best_f <= o->tol ? BR_INV_OK : BR_INV_NOT_REACHED;
    if (out->status)
        snprintf(out->msg, sizeof out->msg, "target (%.4f, %.4f) not reached: best centre (%.4f, %.4f), residual %.2g%s",
                 s1t, s2t, s[0], s[1], c.best_f, out->fallback ? " (centre not smooth here; best point returned)" : "");
    free(r);
    return out->status ? -1 : 0;
}
