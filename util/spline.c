/* Not-a-knot cubic spline slopes and bicubic Hermite patches. */
#include "util/spline.h"
#include "util/mem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* tridiagonal system (Thomas algorithm): a sub, b diag, c super, r rhs -> x (n <= 4096) */
static void tridiag(int n, double *a, double *b, double *c, double *r)
{
    for (int i = 1; i < n; i++) {
        double m = a[i] / b[i - 1];
        b[i] -= m * c[i - 1];
        r[i] -= m * r[i - 1];
    }
    r[n - 1] /= b[n - 1];
    for (int i = n - 2; i >= 0; i--) r[i] = (r[i] - c[i] * r[i + 1]) / b[i];
}

int br_spline_slopes(int n, double h, const double *y, int ys, double *d, int ds)
{
    if (n < 4) return -1;
    double *w = br_malloc(4 * (size_t)n, sizeof(double), "spline work");
    double *a = w, *b = w + n, *c = w + 2 * n, *r = w + 3 * n;
    /* not-a-knot: continuous third derivative at the second and the second-last node */
    a[0] = 0; b[0] = 1; c[0] = 2;
    r[0] = (-5 * y[0] + 4 * y[ys] + y[2 * ys]) / (2 * h);
    for (int i = 1; i < n - 1; i++) {
        a[i] = 1; b[i] = 4; c[i] = 1;
        r[i] = 3 * (y[(i + 1) * ys] - y[(i - 1) * ys]) / h;
    }
    a[n - 1] = 2; b[n - 1] = 1; c[n - 1] = 0;
    r[n - 1] = (5 * y[(n - 1) * ys] - 4 * y[(n - 2) * ys] - y[(n - 3) * ys]) / (2 * h);
    tridiag(n, a, b, c, r);
    for (int i = 0; i < n; i++) d[i * ds] = r[i];
    free(w);
    return 0;
}

/* power-basis coefficients of one Hermite bicubic patch from corner data F (4x4, see below) */
static void hermite_patch(const double F[4][4], double *cf)
{
    static const double M[4][4] = {{1, 0, 0, 0}, {0, 0, 1, 0}, {-3, 3, -2, -1}, {2, -2, 1, 1}};
    double T[4][4];
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++) s += M[i][k] * F[k][j];
            T[i][j] = s;
        }
    for (int i = 0; i < 4; i++)
        for (int j = 0; j < 4; j++) {
            double s = 0;
            for (int k = 0; k < 4; k++) s += T[i][k] * M[j][k];
            cf[i * 4 + j] = s;
        }
}

int br_bicubic_build(br_bicubic *b, int n1, int n2, double a1, double b1, double a2, double b2,
                     const double *f)
{
    memset(b, 0, sizeof *b);
    if (n1 < 4 || n2 < 4) return -1;
    size_t nn = (size_t)n1 * n2;
    double *fx = br_malloc(3 * nn, sizeof(double), "spline slopes");
    b->coef = br_malloc(16 * (size_t)(n1 - 1) * (n2 - 1), sizeof(double), "spline coefficients");
    double *fy = fx + nn, *fxy = fy + nn;
    b->n1 = n1; b->n2 = n2; b->a1 = a1; b->a2 = a2;
    b->h1 = (b1 - a1) / (n1 - 1); b->h2 = (b2 - a2) / (n2 - 1);
    int err = 0;
    for (int j = 0; j < n2; j++) err |= br_spline_slopes(n1, b->h1, f + j, n2, fx + j, n2);
    for (int i = 0; i < n1; i++) {
        err |= br_spline_slopes(n2, b->h2, f + i * n2, 1, fy + i * n2, 1);
        err |= br_spline_slopes(n2, b->h2, fx + i * n2, 1, fxy + i * n2, 1);
    }
    for (int i = 0; i < n1 - 1; i++)
        for (int j = 0; j < n2 - 1; j++) {
            int k00 = i * n2 + j, k01 = k00 + 1, k10 = k00 + n2, k11 = k10 + 1;
            double H1 = b->h1, H2 = b->h2;
            double F[4][4] = {
                {f[k00], f[k01], fy[k00] * H2, fy[k01] * H2},
                {f[k10], f[k11], fy[k10] * H2, fy[k11] * H2},
                {fx[k00] * H1, fx[k01] * H1, fxy[k00] * H1 * H2, fxy[k01] * H1 * H2},
                {fx[k10] * H1, fx[k11] * H1, fxy[k10] * H1 * H2, fxy[k11] * H1 * H2}};
            hermite_patch(F, b->coef + 16 * (size_t)(i * (n2 - 1) + j));
        }
    free(fx);
    return err ? -1 : 0;
}

void br_bicubic_free(br_bicubic *b)
{
    free(b->coef);
    b->coef = NULL;
}

/* locate the cell and the local coordinates (t, w) in [0, 1] inside it (beyond at the edges) */
static const double *locate(const br_bicubic *b, double s1, double s2, double *t, double *w)
{
    double x = (s1 - b->a1) / b->h1, y = (s2 - b->a2) / b->h2;
    /* clamp before converting: (int) of a value beyond INT_MAX (a point far off the grid) is undefined */
    int i = x >= 0 ? (int)fmin(x, b->n1 - 2) : 0, j = y >= 0 ? (int)fmin(y, b->n2 - 2) : 0;
    *t = x - i;
    *w = y - j;
    return b->coef + 16 * (size_t)(i * (b->n2 - 1) + j);
}

double br_bicubic_eval(const br_bicubic *b, double s1, double s2, double *fs1, double *fs2)
{
    double t, w;
    const double *c = locate(b, s1, s2, &t, &w);
    double p[4], dp[4];
    /* p[k] = sum_l c[k][l] w^l, dp[k] = d/dw */
    for (int k = 0; k < 4; k++) {
        const double *r = c + 4 * k;
        p[k] = r[0] + w * (r[1] + w * (r[2] + w * r[3]));
        dp[k] = r[1] + w * (2 * r[2] + w * 3 * r[3]);
    }
    double f = p[0] + t * (p[1] + t * (p[2] + t * p[3]));
    if (fs1) *fs1 = (p[1] + t * (2 * p[2] + t * 3 * p[3])) / b->h1;
    if (fs2) *fs2 = (dp[0] + t * (dp[1] + t * (dp[2] + t * dp[3]))) / b->h2;
    return f;
}

double br_bicubic_eval2(const br_bicubic *b, double s1, double s2, double d1[2], double d2[3])
{
    double t, w;
    const double *c = locate(b, s1, s2, &t, &w);
    double p[4], dp[4], ddp[4];
    for (int k = 0; k < 4; k++) {
        const double *r = c + 4 * k;
        p[k] = r[0] + w * (r[1] + w * (r[2] + w * r[3]));
        dp[k] = r[1] + w * (2 * r[2] + w * 3 * r[3]);
        ddp[k] = 2 * r[2] + 6 * w * r[3];
    }
    double f = p[0] + t * (p[1] + t * (p[2] + t * p[3]));
    d1[0] = (p[1] + t * (2 * p[2] + t * 3 * p[3])) / b->h1;
    d1[1] = (dp[0] + t * (dp[1] + t * (dp[2] + t * dp[3]))) / b->h2;
    d2[0] = (2 * p[2] + 6 * t * p[3]) / (b->h1 * b->h1);
    d2[1] = (dp[1] + t * (2 * dp[2] + t * 3 * dp[3])) / (b->h1 * b->h2);
    d2[2] = (ddp[0] + t * (ddp[1] + t * (ddp[2] + t * ddp[3]))) / (b->h2 * b->h2);
    return f;
}

/* ---- non-uniform grids ----------------------------------------------------------------------- */

/* The not-a-knot slope system for nodes x (spacings h[i] = x[i+1] - x[i]), as in de Boor's
   "A Practical Guide to Splines": rows 0 and n-1 enforce a continuous third derivative at x[1] and
   x[n-2]. For n >= 4 and increasing x every Thomas pivot is positive (rows 1..n-2 are diagonally
   dominant once row 0 is eliminated), so no pivoting is needed. */
static void nu_system(int n, const double *x, const double *y, int ys, double *a, double *b,
                      double *c, double *r)
{
    double h0 = x[1] - x[0], h1 = x[2] - x[1];
    double g0 = x[n - 2] - x[n - 3], g1 = x[n - 1] - x[n - 2];
    double q0 = (y[ys] - y[0]) / h0, q1 = (y[2 * ys] - y[ys]) / h1;
    double p0 = (y[(n - 2) * ys] - y[(n - 3) * ys]) / g0;
    double p1 = (y[(n - 1) * ys] - y[(n - 2) * ys]) / g1;
    a[0] = 0; b[0] = h1; c[0] = h0 + h1;
    r[0] = ((h0 + 2 * (h0 + h1)) * h1 * q0 + h0 * h0 * q1) / (h0 + h1);
    for (int i = 1; i < n - 1; i++) {
        double hl = x[i] - x[i - 1], hr = x[i + 1] - x[i];
        double ql = (y[i * ys] - y[(i - 1) * ys]) / hl, qr = (y[(i + 1) * ys] - y[i * ys]) / hr;
        a[i] = hr; b[i] = 2 * (hl + hr); c[i] = hl;
        r[i] = 3 * (hr * ql + hl * qr);
    }
    a[n - 1] = g0 + g1; b[n - 1] = g0; c[n - 1] = 0;
    r[n - 1] = (g1 * g1 * p0 + (2 * (g0 + g1) + g1) * g0 * p1) / (g0 + g1);
}

int br_spline_slopes_nu(int n, const double *x, const double *y, int ys, double *d, int ds)
{
    if (n < 4)
        return -1;
    for (int i = 0; i + 1 < n; i++)
        if (!(x[i + 1] > x[i]))
            return -1;
    double *w = br_malloc(4 * (size_t)n, sizeof(double), "spline work");
    double *a = w, *b = w + n, *c = w + 2 * n, *r = w + 3 * n;
    nu_system(n, x, y, ys, a, b, c, r);
    tridiag(n, a, b, c, r);
    for (int i = 0; i < n; i++)
        d[i * ds] = r[i];
    free(w);
    return 0;
}

static int nodes_ok(int n, const double *x)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(x[i]) || (i > 0 && !(x[i] > x[i - 1])))
            return 0;
    return 1;
}

/* slopes fx (along s1), fy (along s2) and the cross slopes fxy at every node */
static int nu_node_slopes(const br_bicubic_nu *b, const double *f, double *fx, double *fy,
                          double *fxy)
{
    int n1 = b->n1, n2 = b->n2, err = 0;
    for (int j = 0; j < n2; j++)
        err |= br_spline_slopes_nu(n1, b->x1, f + j, n2, fx + j, n2);
    for (int i = 0; i < n1; i++) {
        err |= br_spline_slopes_nu(n2, b->x2, f + i * n2, 1, fy + i * n2, 1);
        err |= br_spline_slopes_nu(n2, b->x2, fx + i * n2, 1, fxy + i * n2, 1);
    }
    return err;
}

/* the Hermite patch of cell (i, j), derivatives scaled to the cell's own sizes */
static void nu_patch(br_bicubic_nu *b, int i, int j, const double *f, const double *fx,
                     const double *fy, const double *fxy)
{
    int n2 = b->n2, k00 = i * n2 + j, k01 = k00 + 1, k10 = k00 + n2, k11 = k10 + 1;
    double H1 = b->x1[i + 1] - b->x1[i], H2 = b->x2[j + 1] - b->x2[j];
    double F[4][4] = {
        {f[k00], f[k01], fy[k00] * H2, fy[k01] * H2},
        {f[k10], f[k11], fy[k10] * H2, fy[k11] * H2},
        {fx[k00] * H1, fx[k01] * H1, fxy[k00] * H1 * H2, fxy[k01] * H1 * H2},
        {fx[k10] * H1, fx[k11] * H1, fxy[k10] * H1 * H2, fxy[k11] * H1 * H2}};
    hermite_patch(F, b->coef + 16 * ((size_t)i * (n2 - 1) + j));
}

int br_bicubic_nu_build(br_bicubic_nu *b, int n1, int n2, const double *x1, const double *x2,
                        const double *f)
{
    memset(b, 0, sizeof *b);
    if (n1 < 4 || n2 < 4 || !nodes_ok(n1, x1) || !nodes_ok(n2, x2))
        return -1;
    size_t nn = (size_t)n1 * n2;
    double *fx = br_malloc(3 * nn, sizeof(double), "spline slopes");
    b->x1 = br_malloc((size_t)n1 + n2, sizeof(double), "spline knots");
    b->coef = br_malloc(16 * (size_t)(n1 - 1) * (n2 - 1), sizeof(double), "spline coefficients");
    b->n1 = n1;
    b->n2 = n2;
    b->x2 = b->x1 + n1;
    memcpy(b->x1, x1, sizeof(double) * (size_t)n1);
    memcpy(b->x2, x2, sizeof(double) * (size_t)n2);
    int err = nu_node_slopes(b, f, fx, fx + nn, fx + 2 * nn);
    for (int i = 0; i < n1 - 1 && !err; i++)
        for (int j = 0; j < n2 - 1; j++)
            nu_patch(b, i, j, f, fx, fx + nn, fx + 2 * nn);
    free(fx);
    if (err)
        br_bicubic_nu_free(b);
    return err ? -1 : 0;
}

void br_bicubic_nu_free(br_bicubic_nu *b)
{
    free(b->x1);
    free(b->coef);
    memset(b, 0, sizeof *b);
}

/* the cell i with x[i] <= s < x[i+1] (0 below, n-2 above; NaN gives 0) */
static int nu_cell(int n, const double *x, double s)
{
    int lo = 0, hi = n - 2;
    if (!(s >= x[1]))
        return 0;
    while (lo < hi) {
        int mid = (lo + hi + 1) / 2;
        if (s >= x[mid])
            lo = mid;
        else
            hi = mid - 1;
    }
    return lo;
}

double br_bicubic_nu_eval(const br_bicubic_nu *b, double s1, double s2, double *fs1, double *fs2)
{
    int i = nu_cell(b->n1, b->x1, s1), j = nu_cell(b->n2, b->x2, s2);
    double H1 = b->x1[i + 1] - b->x1[i], H2 = b->x2[j + 1] - b->x2[j];
    double t = (s1 - b->x1[i]) / H1, w = (s2 - b->x2[j]) / H2;
    const double *c = b->coef + 16 * ((size_t)i * (b->n2 - 1) + j);
    double p[4], dp[4];
    for (int k = 0; k < 4; k++) {
        const double *r = c + 4 * k;
        p[k] = r[0] + w * (r[1] + w * (r[2] + w * r[3]));
        dp[k] = r[1] + w * (2 * r[2] + w * 3 * r[3]);
    }
    if (fs1)
        *fs1 = (p[1] + t * (2 * p[2] + t * 3 * p[3])) / H1;
    if (fs2)
        *fs2 = (dp[0] + t * (dp[1] + t * (dp[2] + t * dp[3]))) / H2;
    return p[0] + t * (p[1] + t * (p[2] + t * p[3]));
}
