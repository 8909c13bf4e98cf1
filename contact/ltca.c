/* Loaded TCA: strips x cells, influence coefficients, active-set LCP, torque balance. */
#include "contact/ltca.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "contact/compliance.h"
#include "util/solve.h"
#include "util/mem.h"

typedef struct cell {
    double delta;          /* unloaded rotational gap, rad */
    double lever1, lever2; /* normal distance per pinion / gear rotation, mm/rad */
    br_v3 r, t1, t2;       /* centre and orthonormal tangents (lengthwise, profile) in S_h */
    double a, b, area;     /* half sides along t1, t2 and area, mm */
    double x;              /* cone distance of the gear point, mm (bending kernel) */
    double yg, yp;         /* heights above the gear and pinion root, scaled to the mean section */
    double s1, s2;         /* gear flank coordinates */
    int strip;
} cell;

typedef struct pair_set {
    int n;                 /* cells */
    cell *c;               /* (n_strips * n_cells) */
    double *W;             /* per strip: half window across the line, mm */
    double *F;             /* loads at the last solve, N */
    double *Cc;            /* (ncap x ncap) cache of the symmetric compliance */
    unsigned *stamp;       /* (ncap x ncap) entry valid when it equals `build` */
    unsigned build;        /* bumped whenever the cells are rebuilt */
    int ncap;
    double dmin;           /* the pair's refined first-contact gap, rad */
    double dmin_lever;
    int ok;
} pair_set;

typedef struct ltca_ctx {
    const br_gearset *gs;
    const br_ltca_opts *o;
    br_gap g;
    double phi2;
    double Es;
    br_tooth_beam beam[2];
    pair_set p[3];
    double *C, *rhs;       /* scratch for the active set (n_a^2, n_a) */
    int *act;
    int cap;
    /* per-run scratch of the active-set solver, one entry per cell of a pair (strips x cells): no
       static buffers, so runs may go on in several threads */
    int *cand, *P, *P2, *viol;
    double *excess, *wu, *wv;
} ltca_ctx;

static void scratch_init(ltca_ctx *x, size_t n)
{
    x->cand = br_malloc(n, sizeof(int), "LTCA scratch");
    x->P = br_malloc(n, sizeof(int), "LTCA scratch");
    x->P2 = br_malloc(n, sizeof(int), "LTCA scratch");
    x->viol = br_malloc(n, sizeof(int), "LTCA scratch");
    x->excess = br_malloc(n, sizeof(double), "LTCA scratch");
    x->wu = br_malloc(n, sizeof(double), "LTCA scratch");
    x->wv = br_malloc(n, sizeof(double), "LTCA scratch");
}

br_ltca_opts br_ltca_default_opts(void)
{
    br_ltca_opts o = {0};
    o.side = BR_DRIVE; o.torque_gear = 20e3; o.n_pos = 41; o.n_strips = 41; o.n_cells = 15;
    o.lambda_factor = 0.8; o.pattern_n1 = 41; o.pattern_n2 = 21;
    return o;
}

/* ---- compliance and the active-set LCP ------------------------------------------------------ */

static double compliance(const ltca_ctx *x, const cell *ci, const cell *cj)
{
    br_v3 d = v3_sub(ci->r, cj->r);
    double c = br_love_rect(v3_dot(d, cj->t1), v3_dot(d, cj->t2), cj->a, cj->b, x->Es);
    double k = br_tooth_beam_kernel(&x->beam[BR_GEAR], ci->x - cj->x);
    return c + k * (br_tooth_beam_c(&x->beam[BR_GEAR], ci->yg, cj->yg) + br_tooth_beam_c(&x->beam[BR_PINION], ci->yp, cj->yp));
}

/* Cholesky solve of the SPD system A x = b (n x n, overwritten). Returns 0 or -1. */
static int cholesky_solve(int n, double *A, double *b)
{
    for (int j = 0; j < n; j++) {
        double s = A[j * n + j];
        for (int k = 0; k < j; k++) s -= A[j * n + k] * A[j * n + k];
        if (!(s > 0)) return -1;
        A[j * n + j] = sqrt(s);
        for (int i = j + 1; i < n; i++) {
            double t = A[i * n + j];
            for (int k = 0; k < j; k++) t -= A[i * n + k] * A[j * n + k];
            A[i * n + j] = t / A[j * n + j];
        }
    }
    for (int i = 0; i < n; i++) {
        double t = b[i];
        for (int k = 0; k < i; k++) t -= A[i * n + k] * b[k];
        b[i] = t / A[i * n + i];
    }
    for (int i = n - 1; i >= 0; i--) {
        double t = b[i];
        for (int k = i + 1; k < n; k++) t -= A[k * n + i] * b[k];
        b[i] = t / A[i * n + i];
    }
    return 0;
}

static void grow(ltca_ctx *x, int n)
{
    if (n <= x->cap) return;
    free(x->C); free(x->rhs); free(x->act);
    x->cap = n;
    x->C = br_malloc((size_t)n * n, sizeof(double), "the LTCA influence matrix");
    x->rhs = br_malloc((size_t)n, sizeof(double), "the LTCA system");
    x->act = br_malloc((size_t)n, sizeof(int), "the LTCA active set");
}

/* Love's coefficients of unequal cells differ slightly: use the symmetric part everywhere */
static double sym_compliance(const ltca_ctx *x, const cell *a, const cell *b)
{
    return 0.5 * (compliance(x, a, b) + compliance(x, b, a));
}

typedef struct ccache { double *v; unsigned *stamp; unsigned build; int ncap; } ccache;

/* the cached symmetric compliance of cells i, j (cache NULL: computed every time) */
static double cached(const ltca_ctx *x, const cell *c, const ccache *k, int i, int j)
{
    if (!k) return sym_compliance(x, &c[i], &c[j]);
    size_t a = (size_t)i * k->ncap + j, b = (size_t)j * k->ncap + i;
    if (k->stamp[a] != k->build) {
        k->v[a] = k->v[b] = sym_compliance(x, &c[i], &c[j]);
        k->stamp[a] = k->stamp[b] = k->build;
    }
    return k->v[a];
}

/* solve C_PP z = w_P for the cells in P (indices idx, np of them) into z */
static int solve_free(ltca_ctx *x, const cell *c, const ccache *cache, const int *idx, int np, const double *w, double *z)
{
    for (int a = 0; a < np; a++) {
        for (int b = a; b < np; b++) {
            double v = cached(x, c, cache, idx[a], idx[b]);
            x->C[a * np + b] = x->C[b * np + a] = v;
        }
        z[a] = w[idx[a]];
    }
    return np ? cholesky_solve(np, x->C, z) : 0;
}

/* loads F >= 0 with C F - w >= 0 and F (C F - w) = 0: the convex QP min F'CF/2 - w'F, F >= 0, by
   the primal active-set method (Lawson-Hanson): solve on the free set, step back to keep F >= 0,
   free the violated cells. Only cells with interference w > 0 can carry load. F holds a feasible
   start (e.g. the previous solution) and receives the loads. */
static int lcp(ltca_ctx *x, const cell *c, const ccache *cache, int n, const double *w, double *F)
{
    int *cand = x->cand, *P = x->P, nc = 0, np = 0;
    for (int i = 0; i < n; i++) {
        if (w[i] > 0) cand[nc++] = i; else F[i] = 0;
    }
    if (!nc) return 0;
    grow(x, nc);
    double *z = x->rhs;
    int start_free = 1;
    for (int k = 0; k < nc; k++) start_free &= !(F[cand[k]] > 0);
    for (int k = 0; k < nc; k++) if (start_free || F[cand[k]] > 0) P[np++] = cand[k];
    if (start_free) { /* cold start: the unconstrained solution clipped to F >= 0 is feasible */
        if (solve_free(x, c, cache, P, np, w, z)) return -1;
        int m = 0;
        for (int a = 0; a < np; a++) { F[P[a]] = fmax(z[a], 0); if (z[a] > 0) P[m++] = P[a]; }
        np = m;
    }
    int batch = nc, last_np = -1;
    for (int outer = 0; outer < 4 * nc + 20; outer++) {
        for (int inner = 0; inner < 4 * nc + 20; inner++) {
            if (solve_free(x, c, cache, P, np, w, z)) return -1;
            double alpha = 1;
            for (int a = 0; a < np; a++)
                if (z[a] <= 0) alpha = fmin(alpha, F[P[a]] / (F[P[a]] - z[a]));
            for (int a = 0; a < np; a++) F[P[a]] += alpha * (z[a] - F[P[a]]);
            if (alpha >= 1) break;
            int m = 0; /* drop the cells the step took to zero */
            for (int a = 0; a < np; a++) if (F[P[a]] > 1e-13 * fabs(z[a])) P[m++] = P[a]; else F[P[a]] = 0;
            np = m;
        }
        /* KKT: free the cells whose interference exceeds their deflection: all of them while that
           makes progress, then the eight worst, then one at a time (Lawson-Hanson, which
           guarantees the next free solve a positive load for it) */
        int *viol = x->viol, np0 = np, nv = 0;
        double *excess = x->excess;
        double wmax = 0;
        for (int k = 0; k < nc; k++) wmax = fmax(wmax, w[cand[k]]);
        for (int k = 0; k < nc; k++) {
            int i = cand[k], inP = 0;
            for (int a = 0; a < np0 && !inP; a++) inP = P[a] == i;
            if (inP) continue;
            double u = 0;
            for (int a = 0; a < np0; a++) u += cached(x, c, cache, i, P[a]) * F[P[a]];
            if (w[i] - u > 1e-9 * wmax) { viol[nv] = i; excess[nv++] = w[i] - u; }
        }
        if (!nv) return 0;
        if (np0 <= last_np && outer > 0 && batch > 1) batch = batch == nc ? 8 : 1; /* no progress */
        last_np = np0;
        int take = batch < nv ? batch : nv;
        for (int t = 0; t < take; t++) { /* the `take` largest excesses, by partial selection */
            int m = t;
            for (int q = t + 1; q < nv; q++) if (excess[q] > excess[m]) m = q;
            double e = excess[t]; excess[t] = excess[m]; excess[m] = e;
            int vi = viol[t]; viol[t] = viol[m]; viol[m] = vi;
            P[np++] = viol[t];
        }
    }
    return -1;
}

/* ---- cells of one pair at one position ------------------------------------------------------ */

typedef struct s2_ctx { const br_gap *g; double phi2, s1; int k; } s2_ctx;

static double delta_s2(double s2, void *u)
{
    const s2_ctx *c = u;
    double d = br_gap_delta(c->g, c->phi2, c->k, c->s1, s2);
    return isfinite(d) ? d : 1.0;
}

/* height above the root cone of a point of a member (chart), mm */
static double height_above_root(const br_chart *ch, br_v3 r)
{
    double L, h;
    br_chart_rz_to_lh(ch, hypot(r.x, r.y), r.z, &L, &h);
    return h - (br_chart_h_low(ch, L) - ch->c);
}

/* one cell at gear (s1, s2) of pair k; 0 when it has no mate */
static int make_cell(ltca_ctx *x, int k, double s1, double s2, double ds1, double ds2, int strip, cell *c)
{
    br_gap_point q;
    if (!br_gap_eval(&x->g, x->phi2, k, s1, s2, &q)) return 0;
    const br_blank *b = &x->gs->d.blank;
    br_v3 ra, rb, n, r1;
    br_flank_point(x->g.gf, fmin(s1 + 1e-5, 1), s2, &ra);
    br_flank_point(x->g.gf, fmax(s1 - 1e-5, 0), s2, &rb);
    br_v3 t1 = v3_sub(ra, rb);
    br_flank_point(x->g.gf, s1, fmin(s2 + 1e-5, 1), &ra);
    br_flank_point(x->g.gf, s1, fmax(s2 - 1e-5, 0), &rb);
    br_v3 t2 = v3_sub(ra, rb);
    double l1 = v3_norm(t1) / (fmin(s1 + 1e-5, 1) - fmax(s1 - 1e-5, 0)), l2 = v3_norm(t2) / (fmin(s2 + 1e-5, 1) - fmax(s2 - 1e-5, 0));
    double rot = x->g.sg2 * (x->phi2 - ((double)x->g.base + k) * x->g.pitch2);
    n = q.nh;
    c->t1 = v3_unit(v3_rotz(t1, rot));
    c->t2 = v3_unit(v3_cross(n, c->t1));
    c->r = q.rh;
    c->delta = q.delta;
    c->lever1 = q.lever1;
    c->lever2 = fabs(v3_dot(v3_cross(v3(0, 0, 1), q.rh), n));
    c->a = 0.5 * l1 * ds1;
    c->area = l1 * ds1 * l2 * ds2 * sqrt(fmax(1 - pow(v3_dot(v3_unit(t1), v3_unit(t2)), 2), 0));
    c->b = c->area / (4 * c->a);
    br_v3 rg;
    br_flank_point(x->g.gf, s1, s2, &rg);
    double L, h;
    br_chart_rz_to_lh(&x->g.gf->chart, hypot(rg.x, rg.y), rg.z, &L, &h);
    c->x = L;
    c->yg = height_above_root(&x->g.gf->chart, rg) * b->Rm2 / L;
    br_chart_s_to_rz(&x->g.pf->chart, q.p1, q.p2, &r1.x, &r1.z);
    br_v3 rp = v3(r1.x, 0, r1.z);
    double Lp, hp;
    br_chart_rz_to_lh(&x->g.pf->chart, rp.x, rp.z, &Lp, &hp);
    c->yp = height_above_root(&x->g.pf->chart, rp) * b->Rm1 / Lp;
    c->s1 = s1; c->s2 = s2; c->strip = strip;
    return 1;
}

/* strips through the pair's first-contact point, cells centred on each strip's gap valley */
static void build_pair(ltca_ctx *x, int k, int first)
{
    pair_set *p = &x->p[k + 1];
    const br_ltca_opts *o = x->o;
    br_gap_point m;
    p->n = 0;
    memset(p->F, 0, sizeof(double) * (size_t)x->o->n_strips * x->o->n_cells); /* a cold start */
    p->build++; /* new cells: the cached compliances are stale */
    p->ok = br_gap_pair_min(&x->g, x->phi2, k, NULL, &m);
    if (!p->ok) return;
    p->dmin = m.delta;
    p->dmin_lever = m.lever1;
    double ds1 = 1.0 / o->n_strips;
    int i0 = (int)floor(m.s1 / ds1);
    for (int i = 0; i < o->n_strips; i++) {
        double s1 = m.s1 + (i - i0) * ds1;
        if (s1 < 0 || s1 > 1) continue;
        s2_ctx sc = {&x->g, x->phi2, s1, k};
        double dm, s2c = i == i0 ? m.s2 : br_brent_min(delta_s2, &sc, 0, 1, 1e-9, &dm);
        if (first) p->W[i] = 1.0; /* mm; refined after the first solve */
        double l2;
        br_v3 ra, rb;
        br_flank_point(x->g.gf, s1, fmin(s2c + 1e-5, 1), &ra);
        br_flank_point(x->g.gf, s1, fmax(s2c - 1e-5, 0), &rb);
        l2 = v3_norm(v3_sub(ra, rb)) / (fmin(s2c + 1e-5, 1) - fmax(s2c - 1e-5, 0));
        double ds2 = 2 * p->W[i] / (o->n_cells * l2);
        for (int j = 0; j < o->n_cells; j++) {
            double s2 = s2c + (j - o->n_cells / 2) * ds2;
            if (s2 < 0 || s2 > 1) continue;
            if (make_cell(x, k, s1, s2, ds1, ds2, i, &p->c[p->n])) p->n++;
        }
    }
}

/* ---- torque balance ---------------------------------------------------------------------- */

typedef struct torque_ctx { ltca_ctx *x; double target; int fail; } torque_ctx;

/* gear torque (N mm) carried at pinion rotation D; loads left in p->F */
static double gear_torque(ltca_ctx *x, double D, int *fail)
{
    double T = 0, w[BR_LTCA_MAX_GRID]; /* p->n <= strips x cells <= BR_LTCA_MAX_GRID */
    for (int k = 0; k < 3; k++) {
        pair_set *p = &x->p[k];
        if (!p->ok) continue;
        for (int i = 0; i < p->n; i++) w[i] = (D - p->c[i].delta) * p->c[i].lever1;
        ccache kc = {p->Cc, p->stamp, p->build, p->ncap};
        if (lcp(x, p->c, &kc, p->n, w, p->F)) *fail = 1;
        for (int i = 0; i < p->n; i++) T += p->F[i] * p->c[i].lever2;
    }
    return T;
}

static double torque_resid(double D, void *u)
{
    torque_ctx *t = u;
    return gear_torque(t->x, D, &t->fail) - t->target;
}

/* on the pair's current loaded set P the loads are linear in D: F_P = D u - v with
   C_PP u = lever1_P and C_PP v = (delta lever1)_P; returns sum lever2 u and sum lever2 v */
static int linear_torque(ltca_ctx *x, pair_set *p, double *su, double *sv)
{
    int *P = x->P2, np = 0;
    double *wu = x->wu, *wv = x->wv;
    *su = *sv = 0;
    for (int i = 0; i < p->n; i++) if (p->F[i] > 0) P[np++] = i;
    if (!np) return 0;
    grow(x, np);
    ccache kc = {p->Cc, p->stamp, p->build, p->ncap};
    for (int i = 0; i < p->n; i++) { wu[i] = p->c[i].lever1; wv[i] = p->c[i].delta * p->c[i].lever1; }
    double *z = br_malloc((size_t)np, sizeof(double), "the LTCA solution");
    if (solve_free(x, p->c, &kc, P, np, wu, z)) { free(z); return -1; }
    for (int a = 0; a < np; a++) *su += p->c[P[a]].lever2 * z[a];
    if (solve_free(x, p->c, &kc, P, np, wv, z)) { free(z); return -1; }
    for (int a = 0; a < np; a++) *sv += p->c[P[a]].lever2 * z[a];
    free(z);
    return 0;
}

/* pinion rotation that carries the torque: Newton steps that are exact while the loaded sets
   stay (the loads are linear in D on a fixed set), from a small interference; Brent if they cycle */
static int solve_delta(ltca_ctx *x, double T, double *D)
{
    double d0 = INFINITY;
    for (int k = 0; k < 3; k++) if (x->p[k].ok) d0 = fmin(d0, x->p[k].dmin);
    if (!isfinite(d0)) return -1;
    torque_ctx t = {x, T, 0};
    if (T <= 0) { *D = d0; return 0; }
    double Dk = d0 + 1e-7;
    for (int it = 0; it < 30; it++) {
        double r = torque_resid(Dk, &t), su = 0, sv = 0;
        if (t.fail) break;
        if (fabs(r) <= 1e-7 * T) { *D = Dk; return 0; }
        for (int k = 0; k < 3; k++) {
            double a, b;
            if (x->p[k].ok && linear_torque(x, &x->p[k], &a, &b)) { t.fail = 1; break; }
            if (x->p[k].ok) { su += a; sv += b; }
        }
        double next = su > 0 ? (T + sv) / su : Dk + 2 * (Dk - d0);
        if (!(next > d0)) next = 0.5 * (Dk + d0);
        if (fabs(next - Dk) < 1e-15) { torque_resid(next, &t); *D = next; return t.fail ? -1 : 0; }
        Dk = next;
    }
    /* fallback: bracket upward from first contact, then Brent */
    t.fail = 0;
    double lo = d0, step = 1e-8, hi = d0 + step;
    for (int it = 0; it < 60 && torque_resid(hi, &t) < 0; it++) { lo = hi; step *= 2; hi = d0 + step; }
    if (br_brent(torque_resid, &t, lo, hi, 1e-16, D) || t.fail) return -1;
    torque_resid(*D, &t); /* leave the loads of the solution */
    return t.fail ? -1 : 0;
}

/* refine the windows: each strip's window becomes 1.6 x its loaded half-extent (>= 2 cells) */
static int refine_windows(ltca_ctx *x)
{
    int changed = 0;
    for (int k = 0; k < 3; k++) {
        pair_set *p = &x->p[k];
        int cnt[BR_LTCA_MAX_STRIPS] = {0};
        for (int i = 0; i < p->n; i++)
            if (p->F[i] > 0) cnt[p->c[i].strip]++;
        for (int s = 0; s < x->o->n_strips; s++) {
            if (!cnt[s]) continue;
            double cellw = 2 * p->W[s] / x->o->n_cells, half = 0.5 * cnt[s] * cellw;
            if (cnt[s] < 7 || cnt[s] > x->o->n_cells - 2) { p->W[s] = fmax(1.6 * half, 1e-3); changed = 1; }
        }
    }
    return changed;
}

/* ---- one position, the run ----------------------------------------------------------------- */

/* the loaded cells of one position as CSV rows */
static void write_cells(const ltca_ctx *x, int pos, const br_ltca_pos *q)
{
    for (int k = 0; k < 3; k++)
        for (int i = 0; i < x->p[k].n; i++) {
            const cell *c = &x->p[k].c[i];
            if (!(x->p[k].F[i] > 0)) continue;
            fprintf(x->o->cells_csv, "%d,%.6f,%d,%d,%.6f,%.6f,%.6e,%.4f\n", pos, q->phi1 / BR_DEG, k - 1,
                    br_gap_gear_tooth(&x->g, k - 1), c->s1, c->s2, x->p[k].F[i], x->p[k].F[i] / c->area);
        }
}

static void accumulate(const ltca_ctx *x, br_ltca_result *r, br_ltca_pos *q, double D)
{
    double total = 0, best = 0, second = 0;
    for (int k = 0; k < 3; k++) {
        const pair_set *p = &x->p[k];
        double strip_q[BR_LTCA_MAX_STRIPS] = {0}, len = 0;
        int loaded_strips = 0;
        q->load[k] = 0;
        for (int i = 0; i < p->n; i++) {
            const cell *c = &p->c[i];
            if (!(p->F[i] > 0)) continue;
            q->load[k] += p->F[i];
            q->torque_gear += p->F[i] * c->lever2;
            q->torque_pinion += p->F[i] * c->lever1;
            strip_q[c->strip] += p->F[i] / (2 * c->a);
            len = 2 * c->a;
            q->n_loaded++;
            int a = (int)(fmin(fmax(c->s1, 0), 1) * r->pressure.n1), b = (int)(fmin(fmax(c->s2, 0), 1) * r->pressure.n2);
            if (a >= r->pressure.n1) a = r->pressure.n1 - 1;
            if (b >= r->pressure.n2) b = r->pressure.n2 - 1;
            float pr = (float)(p->F[i] / c->area), *cellp = &r->pressure.gap_um[a * r->pressure.n2 + b];
            if (!(*cellp >= pr)) *cellp = pr;
            r->pressure.mark[a * r->pressure.n2 + b] = 1;
        }
        for (int s = 0; s < x->o->n_strips; s++) { q->max_q = fmax(q->max_q, strip_q[s]); loaded_strips += strip_q[s] > 0; }
        if (q->load[k] > best) {
            second = best; best = q->load[k];
            double approach = (D - p->dmin) * p->dmin_lever;
            q->stiffness = approach > 0 && loaded_strips ? q->load[k] / (approach * loaded_strips * len) : 0;
        } else if (q->load[k] > second) {
            second = q->load[k];
        }
        total += q->load[k];
    }
    if (total > 0) r->share_max = fmax(r->share_max, second / total);
}

static int one_position(ltca_ctx *x, br_ltca_result *r, int i)
{
    const br_ltca_opts *o = x->o;
    br_ltca_pos *q = &r->pos[i];
    double half = BR_PI / x->gs->a.z1, phi1n = -half + 2 * half * i / (o->n_pos - 1), D = 0;
    x->phi2 = x->g.phi20 + (double)x->g.base * x->g.pitch2 + x->g.m21 * phi1n;
    for (int k = -1; k <= 1; k++) build_pair(x, k, 1);
    int rc = solve_delta(x, o->torque_gear, &D);
    for (int pass = 0; rc == 0 && pass < 2 && o->torque_gear > 0 && refine_windows(x); pass++) {
        for (int k = -1; k <= 1; k++) build_pair(x, k, 0);
        rc = solve_delta(x, o->torque_gear, &D);
    }
    if (rc) return -1;
    double d0 = INFINITY;
    for (int k = 0; k < 3; k++) if (x->p[k].ok) d0 = fmin(d0, x->p[k].dmin);
    memset(q, 0, sizeof *q);
    q->phi2 = x->phi2;
    q->phi1 = phi1n + D;
    q->te = -x->g.m21 * D;
    q->te_unloaded = -x->g.m21 * d0;
    accumulate(x, r, q, D);
    if (o->cells_csv) write_cells(x, i, q);
    return 0;
}

static void ctx_init(ltca_ctx *x, const br_gearset *gs, const br_ltca_opts *o)
{
    memset(x, 0, sizeof *x);
    x->gs = gs; x->o = o;
    br_gap_init(&x->g, gs, o->side, &o->mis);
    x->g.base = o->base;
    const br_design *d = &gs->d;
    const br_blank *b = &d->blank;
    x->Es = br_composite_modulus(d->E_mod_MPa, d->nu, d->E_mod_MPa, d->nu);
    double lam = o->lambda_factor * (b->ham2 + b->hfm2), an = b->alpha_n;
    br_tooth_beam_init(&x->beam[BR_GEAR], b->ham2 + b->hfm2, b->smn2 + 2 * b->hfm2 * tan(an),
                       fmax(b->smn2 - 2 * b->ham2 * tan(an), 0.1 * b->m_mn), an, d->E_mod_MPa, d->nu, lam);
    br_tooth_beam_init(&x->beam[BR_PINION], b->ham1 + b->hfm1, b->smn1 + 2 * b->hfm1 * tan(an),
                       fmax(b->smn1 - 2 * b->ham1 * tan(an), 0.1 * b->m_mn), an, d->E_mod_MPa, d->nu, lam);
    size_t nc = (size_t)o->n_strips * o->n_cells;
    scratch_init(x, nc);
    for (int k = 0; k < 3; k++) {
        x->p[k].c = br_malloc(nc, sizeof(cell), "LTCA cells");
        x->p[k].W = br_malloc((size_t)o->n_strips, sizeof(double), "LTCA strips");
        x->p[k].F = br_calloc(nc, sizeof(double), "LTCA cells");
        x->p[k].ncap = (int)nc;
        x->p[k].Cc = br_malloc(nc * nc, sizeof(double), "the LTCA cell matrix");
        x->p[k].stamp = br_calloc(nc * nc, sizeof(unsigned), "the LTCA cell matrix");
    }
}

static void ctx_free(ltca_ctx *x)
{
    for (int k = 0; k < 3; k++) { free(x->p[k].c); free(x->p[k].W); free(x->p[k].F); free(x->p[k].Cc); free(x->p[k].stamp); }
    free(x->C); free(x->rhs); free(x->act);
    free(x->cand); free(x->P); free(x->P2); free(x->viol); free(x->excess); free(x->wu); free(x->wv);
}

/* summary figures over the positions and the marking-compound pattern */
static void summarize(const br_gearset *gs, const br_ltca_opts *o, br_ltca_result *r)
{
    double lo = INFINITY, hi = -INFINITY, ulo = INFINITY, uhi = -INFINITY, ks = 0;
    int nk = 0;
    for (int i = 0; i < r->n; i++) {
        const br_ltca_pos *q = &r->pos[i];
        lo = fmin(lo, q->te); hi = fmax(hi, q->te);
        ulo = fmin(ulo, q->te_unloaded); uhi = fmax(uhi, q->te_unloaded);
        r->max_q = fmax(r->max_q, q->max_q);
        if (q->stiffness > 0) { ks += q->stiffness; nk++; }
    }
    r->te_pp = hi - lo;
    r->te_pp_unloaded = uhi - ulo;
    r->stiffness = nk ? ks / nk * 1e-3 : 0; /* N/mm/mm -> N/(mm um) */
    br_tca_opts t = br_tca_default_opts();
    t.side = o->side; t.mis = o->mis; t.base = o->base; t.ellipses = 0;
    br_tca_result *tr = br_malloc(1, sizeof *tr, "a TCA result");
    if (br_tca_run(gs, &t, tr) == 0) br_pattern_marking(gs, &t, tr, BR_DELTA_MARK, &r->marking);
    free(tr);
}

int br_ltca_run(const br_gearset *gs, const br_ltca_opts *o, br_ltca_result *r)
{
    memset(r, 0, sizeof *r);
    if (o->n_pos < 3 || o->n_pos > BR_LTCA_MAX_POS || o->n_strips < 3 || o->n_strips > BR_LTCA_MAX_STRIPS ||
        o->n_cells < 3 || o->n_cells > BR_LTCA_MAX_CELLS || o->n_strips * o->n_cells > BR_LTCA_MAX_GRID ||
        o->pattern_n1 < 1 || o->pattern_n2 < 1 || o->pattern_n1 > 1000 || o->pattern_n2 > 1000 ||
        !(o->torque_gear >= 0) || !gs->side[o->side].built) {
        snprintf(r->warning, sizeof r->warning, "expected positions in [3, %d], strips in [3, %d], cells in [3, %d] with "
                 "strips x cells <= %d, pattern cells in [1, 1000], a torque >= 0 and the side built; got %d, %d, %d, "
                 "%d x %d, %g N mm", BR_LTCA_MAX_POS, BR_LTCA_MAX_STRIPS, BR_LTCA_MAX_CELLS, BR_LTCA_MAX_GRID, o->n_pos,
                 o->n_strips, o->n_cells, o->pattern_n1, o->pattern_n2, o->torque_gear);
        return 2;
    }
    ltca_ctx *x = br_malloc(1, sizeof *x, "the LTCA workspace");
    ctx_init(x, gs, o);
    br_pattern_alloc(&r->pressure, o->pattern_n1, o->pattern_n2); /* sizes checked above */
    br_pattern_alloc(&r->marking, o->pattern_n1, o->pattern_n2);
    int rc = 0;
    for (long c = 0; !rc && c < (long)o->pattern_n1 * o->pattern_n2; c++) r->pressure.gap_um[c] = 0;
    if (!rc && o->cells_csv && o->base == 0)
        fprintf(o->cells_csv, "position,phi1_deg,pair,gear_tooth,s1,s2,load_N,pressure_MPa\n");
    for (int i = 0; !rc && i < o->n_pos; i++) {
        if (one_position(x, r, i)) {
            snprintf(r->warning, sizeof r->warning, "the torque could not be balanced at position %d", i);
            rc = 3;
        }
        r->n = i + 1;
    }
    if (x) ctx_free(x);
    free(x);
    if (!rc) summarize(gs, o, r);
    return rc;
}

void br_ltca_free(br_ltca_result *r)
{
    br_pattern_free(&r->pressure);
    br_pattern_free(&r->marking);
}

/* ---- the contact model alone on one strip ------------------------------------------------------ */

int br_ltca_strip_hertz(double R, double q, double len, double Es, int n, double W, double *half_width, double *p_max)
{
    ltca_ctx x;
    memset(&x, 0, sizeof x);
    x.Es = Es;
    /* no bending: a zero-compliance beam table and kernel */
    br_tooth_beam_init(&x.beam[0], 1, 1, 1, 0, 1e300, 0.3, 1);
    x.beam[1] = x.beam[0];
    if (n < 1) return -1;
    scratch_init(&x, (size_t)n);
    cell *c = br_calloc((size_t)n, sizeof *c, "Hertz strip cells");
    double *w = br_malloc((size_t)n, sizeof(double), "Hertz strip cells"), *F = br_calloc((size_t)n, sizeof(double), "Hertz strip cells");
    int rc = 0;
    for (int pass = 0; pass < 6 && rc == 0; pass++) {
        double cw = 2 * W / n, lo = 0, hi = 1e-6;
        for (int j = 0; j < n; j++) {
            double u = -W + cw * (j + 0.5);
            c[j] = (cell){0};
            c[j].r = v3(0, u, 0); c[j].t1 = v3(1, 0, 0); c[j].t2 = v3(0, 1, 0);
            c[j].a = 0.5 * len; c[j].b = 0.5 * cw; c[j].area = len * cw; c[j].delta = u * u / (2 * R);
        }
        /* approach alpha with total load q len: expand, then bisect on the monotone load */
        double tot = 0;
        for (int it = 0; it < 80 && rc == 0; it++) {
            for (int j = 0; j < n; j++) w[j] = hi - c[j].delta;
            if (lcp(&x, c, NULL, n, w, F)) { rc = -1; break; }
            tot = 0;
            for (int j = 0; j < n; j++) tot += F[j];
            if (tot >= q * len) break;
            lo = hi;
            hi *= 2;
        }
        for (int it = 0; it < 100 && rc == 0 && hi - lo > 1e-13 * hi; it++) {
            double a = 0.5 * (lo + hi);
            for (int j = 0; j < n; j++) w[j] = a - c[j].delta;
            if (lcp(&x, c, NULL, n, w, F)) { rc = -1; break; }
            tot = 0;
            for (int j = 0; j < n; j++) tot += F[j];
            if (tot < q * len) lo = a; else hi = a;
        }
        int first = -1, last = -1;
        *p_max = 0;
        for (int j = 0; j < n; j++)
            if (F[j] > 0) { if (first < 0) first = j; last = j; *p_max = fmax(*p_max, F[j] / c[j].area); }
        int cnt = first < 0 ? 0 : last - first + 1;
        *half_width = 0.5 * cnt * cw;
        if (cnt >= n * 2 / 3 && cnt <= n - 2) break;
        W = fmax(*half_width * 1.3, 1e-4); /* refine around the loaded zone */
    }
    free(c); free(w); free(F);
    ctx_free(&x);
    return rc;
}
