/* Method B: rotational gap, grid scan and refined minimum (GEOMETRY.md §4.5). */
#include "contact/gap.h"

#include <math.h>
#include <string.h>

const char *const br_edge_names[9] = {"none", "tip", "root", "toe", "heel",
                                      "pinion_tip", "pinion_root", "pinion_toe", "pinion_heel"};

void br_gap_init(br_gap *g, const br_gearset *gs, int side, const br_misalign *mis)
{
    memset(g, 0, sizeof *g);
    const br_side_model *sm = &gs->side[side];
    br_pose pp = br_pose_pinion(&gs->a, mis, 0.0);
    g->gs = gs; g->side = side;
    g->gf = &sm->flank[BR_GEAR]; g->pf = &sm->flank[BR_PINION];
    g->sg1 = sm->mp.sigma1; g->sg2 = sm->mp.sigma2;
    g->phi20 = sm->mp.phi20; g->m21 = gs->a.m21; g->pitch2 = 2 * BR_PI / gs->a.z2;
    g->RyT = m3_transpose(&pp.R);
    g->o1 = pp.o; g->k1 = pp.k;
    g->dJ = mis ? mis->dJ : 0.0;
    g->mods = &gs->mods;
    g->base = 0;
}

static int mod_pos(long a, int z) { long r = a % z; return (int)(r < 0 ? r + z : r); }
int br_gap_point_extrapolated(const br_gap *g, const br_gap_point *c)
{
    return !br_flank_cell_valid(g->gf, c->s1, c->s2) || !br_flank_cell_valid(g->pf, c->p1, c->p2);
}

int br_gap_gear_tooth(const br_gap *g, int k) { return mod_pos((long)g->base + k, g->gs->a.z2) + 1; }
int br_gap_pinion_tooth(const br_gap *g, int k) { return mod_pos((long)g->base + k, g->gs->a.z1) + 1; }

double br_gap_phi1_nominal(const br_gap *g, double phi2, int k)
{
    return (phi2 - ((double)g->base + k) * g->pitch2 - g->phi20) / g->m21;
}

/* the rotations and teeth of pair k at phi2, computed once per minimum search */
typedef struct pair_pose { double rot2, phi1n; int k, tg, tp, modg, modp; } pair_pose;

static pair_pose pose_of(const br_gap *g, double phi2, int k)
{
    pair_pose p;
    p.rot2 = g->sg2 * (phi2 - ((double)g->base + k) * g->pitch2);
    p.phi1n = br_gap_phi1_nominal(g, phi2, k);
    p.k = k;
    p.tg = br_gap_gear_tooth(g, k);
    p.tp = br_gap_pinion_tooth(g, k);
    p.modg = br_toothmods_tooth_any(g->mods, BR_GEAR, g->side, p.tg);
    p.modp = br_toothmods_tooth_any(g->mods, BR_PINION, g->side, p.tp);
    return p;
}

static int node_ok(const br_flank *f, double s1, double s2)
{
    int i = (int)(s1 * (f->n1 - 1) + 0.5), j = (int)(s2 * (f->n2 - 1) + 0.5);
    return f->status[i * f->n2 + j] == BR_NODE_OK;
}

/* gear point in S_h, moved along its normal by the tooth's deviation; nh only when asked */
static br_v3 gear_point(const br_gap *g, const pair_pose *pp, double s1, double s2, br_v3 *nh)
{
    double d = pp->modg ? br_toothmods_um(g->mods, BR_GEAR, g->side, pp->tg, s1, s2) * 1e-3 : 0.0;
    if (d == 0.0 && !nh) { /* the fast path: one sincos */
        double R, Z;
        br_chart_s_to_rz(&g->gf->chart, s1, s2, &R, &Z);
        double th = br_bicubic_eval(&g->gf->sp, s1, s2, NULL, NULL) + pp->rot2;
        return v3(R * cos(th), R * sin(th), Z + g->dJ);
    }
    br_v3 r, n;
    br_flank_eval(g->gf, s1, s2, &r, &n);
    r = v3_axpy(d, n, r);
    if (nh) *nh = v3_rotz(n, pp->rot2);
    return v3_add(v3_rotz(r, pp->rot2), v3(0, 0, g->dJ));
}

/* delta at gear s for a prepared pair pose; the pinion's deviation enters as -d_p / lever.
   p (may be NULL) receives the pinion coordinates. */
static double delta_at_p(const br_gap *g, const pair_pose *pp, double s1, double s2, double p[2])
{
    if (!(s1 >= 0 && s1 <= 1 && s2 >= 0 && s2 <= 1) || !node_ok(g->gf, s1, s2)) return INFINITY;
    br_v3 nh, rh = gear_point(g, pp, s1, s2, pp->modp ? &nh : NULL);
    br_v3 Q = m3_mul_v(&g->RyT, v3_sub(rh, g->o1));
    double p1, p2;
    br_chart_rz_to_s(&g->pf->chart, sqrt(Q.x * Q.x + Q.y * Q.y), Q.z, &p1, &p2);
    if (p) { p[0] = p1; p[1] = p2; }
    if (!(p1 >= 0 && p1 <= 1 && p2 >= 0 && p2 <= 1) || !node_ok(g->pf, p1, p2)) return INFINITY;
    double th1 = br_bicubic_eval(&g->pf->sp, p1, p2, NULL, NULL);
    double delta = g->sg1 * br_wrap_pi(atan2(Q.y, Q.x) - g->sg1 * pp->phi1n - th1);
    if (pp->modp) {
        double dp = br_toothmods_um(g->mods, BR_PINION, g->side, pp->tp, p1, p2) * 1e-3;
        if (dp != 0.0) delta -= dp / fabs(v3_dot(v3_cross(g->k1, v3_sub(rh, g->o1)), nh));
    }
    return delta;
}

static double delta_at(const br_gap *g, const pair_pose *pp, double s1, double s2)
{
    return delta_at_p(g, pp, s1, s2, NULL);
}

int br_gap_eval(const br_gap *g, double phi2, int k, double s1, double s2, br_gap_point *out)
{
    pair_pose pp = pose_of(g, phi2, k);
    double p[2];
    out->s1 = s1; out->s2 = s2; out->edge = BR_EDGE_NONE;
    out->chain[0] = s1; out->chain[1] = s2;
    out->delta = delta_at_p(g, &pp, s1, s2, p);
    out->rh = gear_point(g, &pp, fmin(fmax(s1, 0), 1), fmin(fmax(s2, 0), 1), &out->nh);
    if (!isfinite(out->delta)) { /* the pinion image still, for the caller's information */
        br_v3 Q = m3_mul_v(&g->RyT, v3_sub(out->rh, g->o1));
        br_chart_rz_to_s(&g->pf->chart, hypot(Q.x, Q.y), Q.z, &p[0], &p[1]);
    }
    out->p1 = p[0]; out->p2 = p[1];
    out->lever1 = fabs(v3_dot(v3_cross(g->k1, v3_sub(out->rh, g->o1)), out->nh));
    return isfinite(out->delta);
}

double br_gap_delta(const br_gap *g, double phi2, int k, double s1, double s2)
{
    pair_pose pp = pose_of(g, phi2, k);
    return delta_at(g, &pp, s1, s2);
}

/* coarse scan over about 25 x 13 gear nodes, boundary rows included */
static int coarse_scan(const br_gap *g, double phi2, int k, br_gap_point *best)
{
    int n1 = 21, n2 = 11, bi = -1, bj = -1;
    double dbest = INFINITY;
    pair_pose pp = pose_of(g, phi2, k);
    for (int i = 0; i < n1; i++)
        for (int j = 0; j < n2; j++) {
            double d = delta_at(g, &pp, (double)i / (n1 - 1), (double)j / (n2 - 1));
            if (d < dbest) { dbest = d; bi = i; bj = j; }
        }
    return bi >= 0 && br_gap_eval(g, phi2, k, (double)bi / (n1 - 1), (double)bj / (n2 - 1), best);
}

static double clamp01(double x) { return x < 0 ? 0 : (x > 1 ? 1 : x); }

/* gradient and Hessian of delta at s by a 3x3 stencil (h1, h2), centre kept inside the domain */
static int stencil(const br_gap *g, const pair_pose *pp, const double s[2], double h1, double h2,
                   double grad[2], double H[3], double *d0)
{
    double c1 = fmin(fmax(s[0], h1), 1 - h1), c2 = fmin(fmax(s[1], h2), 1 - h2), v[3][3];
    for (int a = 0; a < 3; a++)
        for (int b = 0; b < 3; b++) {
            v[a][b] = delta_at(g, pp, c1 + (a - 1) * h1, c2 + (b - 1) * h2);
            if (!isfinite(v[a][b])) return 0;
        }
    double g1 = (v[2][1] - v[0][1]) / (2 * h1), g2 = (v[1][2] - v[1][0]) / (2 * h2);
    H[0] = (v[2][1] - 2 * v[1][1] + v[0][1]) / (h1 * h1);
    H[2] = (v[1][2] - 2 * v[1][1] + v[1][0]) / (h2 * h2);
    H[1] = (v[2][2] - v[2][0] - v[0][2] + v[0][0]) / (4 * h1 * h2);
    /* gradient at s itself (the centre may have been moved inward) */
    grad[0] = g1 + H[0] * (s[0] - c1) + H[1] * (s[1] - c2);
    grad[1] = g2 + H[1] * (s[0] - c1) + H[2] * (s[1] - c2);
    *d0 = v[1][1];
    return 1;
}

/* a Newton step with a Levenberg shift; components pushing out of an active bound are frozen */
static void newton_step(const double s[2], const double gr[2], const double H[3], double step_max, double d[2])
{
    int fr[2];
    for (int i = 0; i < 2; i++) fr[i] = (s[i] <= 0 && gr[i] > 0) || (s[i] >= 1 && gr[i] < 0);
    double a = H[0], b = H[1], c = H[2], g0 = fr[0] ? 0 : gr[0], g1 = fr[1] ? 0 : gr[1];
    if (fr[0]) { a = 1; b = 0; }
    if (fr[1]) { c = 1; b = 0; }
    double mu = 0, tr = fabs(a) + fabs(c) + 1e-300;
    for (int it = 0; it < 40; it++) {
        double A = a + mu, C = c + mu, det = A * C - b * b;
        if (A > 0 && det > 0) {
            d[0] = -(C * g0 - b * g1) / det;
            d[1] = -(A * g1 - b * g0) / det;
            if (hypot(d[0], d[1]) <= step_max) return;
        }
        mu = mu == 0 ? 1e-6 * tr : mu * 4;
    }
    double gn = hypot(g0, g1) + 1e-300;
    d[0] = -step_max * g0 / gn;
    d[1] = -step_max * g1 / gn;
}

/* edges the refined point lies on (gear domain first, then the pinion image) */
static int classify_edge(const br_gap_point *p, double e1, double e2, double ep1, double ep2)
{
    if (p->s2 >= 1 - e2) return BR_EDGE_TIP;
    if (p->s2 <= e2) return BR_EDGE_ROOT;
    if (p->s1 <= e1) return BR_EDGE_TOE;
    if (p->s1 >= 1 - e1) return BR_EDGE_HEEL;
    if (p->p2 >= 1 - ep2) return BR_EDGE_PTIP;
    if (p->p2 <= ep2) return BR_EDGE_PROOT;
    if (p->p1 <= ep1) return BR_EDGE_PTOE;
    if (p->p1 >= 1 - ep1) return BR_EDGE_PHEEL;
    return BR_EDGE_NONE;
}

int br_gap_classify_edge(const br_gap *g, const br_gap_point *p, double eps)
{
    (void)g;
    /* the pinion boundary is reached by step halving: within 1e-4 of it counts as on it */
    return classify_edge(p, eps, eps, fmax(eps, 1e-4), fmax(eps, 1e-4));
}

/* one refinement step: Newton, then halving until delta does not grow (and stays defined) */
static int refine_step(const br_gap *g, const pair_pose *pp, br_gap_point *cur, double h1, double h2)
{
    double s[2] = {cur->s1, cur->s2}, gr[2], H[3], d0, d[2];
    if (!stencil(g, pp, s, h1, h2, gr, H, &d0)) return 0;
    newton_step(s, gr, H, 0.1, d);
    /* converged: the quadratic model predicts no decrease left above round-off */
    double pred = gr[0] * d[0] + gr[1] * d[1] + 0.5 * (H[0] * d[0] * d[0] + 2 * H[1] * d[0] * d[1] + H[2] * d[1] * d[1]);
    if (fabs(pred) < 1e-17) return 0;
    for (int half = 0; half < 12; half++, d[0] *= 0.5, d[1] *= 0.5) {
        double t1 = clamp01(s[0] + d[0]), t2 = clamp01(s[1] + d[1]), dl = delta_at(g, pp, t1, t2);
        if (dl <= cur->delta) {
            double moved = hypot(t1 - cur->s1, t2 - cur->s2);
            cur->s1 = t1; cur->s2 = t2; cur->delta = dl;
            return moved > 1e-10;
        }
    }
    return 0;
}

/* refined minimum from the point cur (in place) */
static void refine(const br_gap *g, const pair_pose *pp, br_gap_point *cur)
{
    /* a small stencil: in the flat valley along the ellipse major axis the gradient's O(h^2)
       truncation error moves the minimum by error / (small eigenvalue); 1/32 of a cell keeps
       delta exact to ~1e-14 rad while round-off stays far below the curvature */
    double h1 = (1.0 / 32) / (g->gf->n1 - 1), h2 = (1.0 / 32) / (g->gf->n2 - 1);
    for (int it = 0; it < 25 && refine_step(g, pp, cur, h1, h2); it++) {}
}

/* the gear point whose pinion image is (c1, c2): Newton on the image map from s */
static int gear_s_for_pinion(const br_gap *g, const pair_pose *pp, double c1, double c2, double s[2])
{
    for (int it = 0; it < 20; it++) {
        double p[2], pa[2], pb[2], h = 1e-5;
        delta_at_p(g, pp, s[0], s[1], p);
        delta_at_p(g, pp, s[0] + h, s[1], pa);
        delta_at_p(g, pp, s[0], s[1] + h, pb);
        double J[4] = {(pa[0] - p[0]) / h, (pb[0] - p[0]) / h, (pa[1] - p[1]) / h, (pb[1] - p[1]) / h};
        double det = J[0] * J[3] - J[1] * J[2], r0 = c1 - p[0], r1 = c2 - p[1];
        if (!(fabs(det) > 1e-12)) return 0;
        s[0] = clamp01(s[0] + (J[3] * r0 - J[1] * r1) / det);
        s[1] = clamp01(s[1] + (-J[2] * r0 + J[0] * r1) / det);
        if (fabs(r0) + fabs(r1) < 1e-9) return 1;
    }
    return 1;
}

/* minima started from the modified teeth's candidate points (bump centres, deviation peaks) */
static void try_candidates(const br_gap *g, const pair_pose *pp, br_gap_point *best)
{
    for (int m = 0; m < 2; m++) {
        const br_tooth_cands *c = br_toothmods_cands(g->mods, m, g->side, m == BR_GEAR ? pp->tg : pp->tp);
        for (int i = 0; c && i < c->n; i++) {
            double s[2] = {c->s[i][0], c->s[i][1]};
            if (m == BR_PINION) { /* start at the current minimum, walk to the pinion point's mate */
                s[0] = best->s1; s[1] = best->s2;
                if (!gear_s_for_pinion(g, pp, c->s[i][0], c->s[i][1], s)) continue;
            }
            br_gap_point p = *best;
            p.s1 = s[0]; p.s2 = s[1];
            p.delta = delta_at(g, pp, s[0], s[1]);
            if (!isfinite(p.delta)) continue;
            refine(g, pp, &p);
            /* a candidate that only rolls back into the smooth valley differs by round-off: it
               must beat the smooth minimum by more than the refinement's noise (1e-11 rad) */
            if (p.delta < best->delta - 1e-11) { best->s1 = p.s1; best->s2 = p.s2; best->delta = p.delta; }
        }
    }
}

int br_gap_pair_min(const br_gap *g, double phi2, int k, const double *start, br_gap_point *out)
{
    br_gap_point cur;
    int ok = 0;
    if (start) ok = br_gap_eval(g, phi2, k, clamp01(start[0]), clamp01(start[1]), &cur);
    if (!ok && !coarse_scan(g, phi2, k, &cur)) return 0;
    pair_pose pp = pose_of(g, phi2, k);
    refine(g, &pp, &cur);
    double chain[2] = {cur.s1, cur.s2};
    if (pp.modg || pp.modp) try_candidates(g, &pp, &cur);
    br_gap_eval(g, phi2, k, cur.s1, cur.s2, &cur); /* the full point at the minimum */
    cur.chain[0] = chain[0]; cur.chain[1] = chain[1];
    cur.edge = br_gap_classify_edge(g, &cur, 1e-7);
    *out = cur;
    return 1;
}
