/* Probe-path planning: targets, reachable map, inverse solves with continuation, coverage. */
#include "rigs/plan.h"
#include "util/mem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *const SEVEN_NAMES[7] = {
    "centre, mid-face", "mid-face, towards tip", "toe side, near tip", "toe side, near root",
    "mid-face, towards root", "heel side, near root", "heel side, near tip"};

br_plan_opts br_plan_default_opts(void)
{
    br_plan_opts o = {BR_DRIVE, BR_PATH_SEVEN, 3, 3, {0.5, 0.5}, 0.05, 1.0, 1, 41, 21};
    return o;
}

/* the TCA sample nearest the middle of the transfers, and its ellipse's half-extent in s */
static int ellipse_extent(const br_tca_result *r, double e[2])
{
    if (!r->have_transfers) return -1;
    double mid = 0.5 * (r->phi1_transfer[0] + r->phi1_transfer[1]);
    int best = -1;
    for (int i = 0; i < r->n; i++)
        if (r->s[i].pair != -2 && r->s[i].a > 0 && isfinite(r->s[i].a) &&
            (best < 0 || fabs(r->s[i].phi1 - mid) < fabs(r->s[best].phi1 - mid)))
            best = i;
    if (best < 0) return -1;
    const br_tca_sample *s = &r->s[best];
    for (int k = 0; k < 2; k++) e[k] = hypot(s->a * s->major[k], s->b * s->minor[k]);
    return 0;
}

/* TCA with ellipses at a setting */
static int tca_at(const br_gearset *gs, int side, double dV, double dH, double dJ, int ellipses, br_tca_result *r)
{
    br_tca_opts t = br_tca_default_opts();
    t.side = side;
    t.ellipses = ellipses;
    t.n_pos = 41;
    t.mis = (br_misalign){dV, dH, dJ, 0};
    return br_tca_run(gs, &t, r);
}

static int targets(const br_plan_opts *o, const double e[2], br_plan *p)
{
    double lo1 = o->margin + e[0], hi1 = 1 - o->margin - e[0], lo2 = o->margin + e[1], hi2 = 1 - o->margin - e[1];
    if (o->path == BR_PATH_TARGET) {
        p->n = 1;
        p->pos[0] = (br_plan_pos){1, "target", o->target[0], o->target[1], o->target[0], o->target[1], 0, {0}};
        return 0;
    }
    if (o->path == BR_PATH_SEVEN) {
        double t[7][2] = {{0.5, 0.5}, {0.5, hi2}, {lo1, hi2}, {lo1, lo2}, {0.5, lo2}, {hi1, lo2}, {hi1, hi2}};
        p->n = 7;
        for (int i = 0; i < 7; i++) p->pos[i] = (br_plan_pos){i + 1, SEVEN_NAMES[i], t[i][0], t[i][1], t[i][0], t[i][1], 0, {0}};
        return 0;
    }
    if (o->grid_n1 * o->grid_n2 > BR_PLAN_MAX_POS) return -1;
    p->n = 0;
    for (int i = 0; i < o->grid_n1; i++)
        for (int j = 0; j < o->grid_n2; j++) {
            double s1 = o->grid_n1 == 1 ? 0.5 : lo1 + (hi1 - lo1) * i / (o->grid_n1 - 1);
            double s2 = o->grid_n2 == 1 ? 0.5 : lo2 + (hi2 - lo2) * j / (o->grid_n2 - 1);
            p->pos[p->n] = (br_plan_pos){p->n + 1, "grid", s1, s2, s1, s2, 0, {0}};
            p->n++;
        }
    return 0;
}

static void reachable_map(const br_gearset *gs, const br_plan_opts *o, br_plan *p, br_tca_result *r)
{
    br_inverse_opts io = br_inverse_default_opts();
    io.side = o->side;
    for (int a = 0; a < BR_PLAN_MAP; a++)
        for (int b = 0; b < BR_PLAN_MAP; b++) {
            br_plan_map_node *m = &p->map[a][b];
            m->dV = o->map_limit * (2.0 * a / (BR_PLAN_MAP - 1) - 1);
            m->dH = o->map_limit * (2.0 * b / (BR_PLAN_MAP - 1) - 1);
            m->dJ = br_backlash_dJ(&p->bl, m->dV, m->dH);
            double s[2];
            m->ok = br_inverse_centre(gs, &p->bl, &io, m->dV, m->dH, r, s, &m->te_pp, &m->edge) == 0;
            m->s1 = m->ok ? s[0] : NAN;
            m->s2 = m->ok ? s[1] : NAN;
        }
}

/* the map node (without edge contact) whose centre is nearest the target */
static void map_start(const br_plan *p, double s1, double s2, double x[2])
{
    double best = INFINITY;
    x[0] = x[1] = 0;
    for (int a = 0; a < BR_PLAN_MAP; a++)
        for (int b = 0; b < BR_PLAN_MAP; b++) {
            const br_plan_map_node *m = &p->map[a][b];
            double d = hypot(m->s1 - s1, m->s2 - s2);
            if (m->ok && m->edge == BR_EDGE_NONE && d < best) { best = d; x[0] = m->dV; x[1] = m->dH; }
        }
}

/* solve one position from the continuation start and from the map; keep the better */
static void solve_pos(const br_gearset *gs, const br_plan_opts *o, br_plan *p, br_plan_pos *q, const double *prev)
{
    br_inverse_opts io = br_inverse_default_opts();
    io.side = o->side;
    io.limit = fmax(1.5, o->map_limit * 1.5);
    double ms[2];
    map_start(p, q->s1, q->s2, ms);
    br_inverse_solve(gs, &p->bl, &io, q->s1, q->s2, prev ? prev : ms, &q->inv);
    if (q->inv.status != BR_INV_OK && prev) {
        br_inverse_result alt;
        br_inverse_solve(gs, &p->bl, &io, q->s1, q->s2, ms, &alt);
        if (alt.resid < q->inv.resid) q->inv = alt;
    }
}

/* move the target a fifth of the way to the centre until the mesh is free of edge contact */
static void avoid_edges(const br_gearset *gs, const br_plan_opts *o, br_plan *p, br_plan_pos *q)
{
    for (int pass = 0; pass < 4 && q->inv.edge != BR_EDGE_NONE && q->inv.status == BR_INV_OK; pass++) {
        q->s1 += 0.2 * (0.5 - q->s1);
        q->s2 += 0.2 * (0.5 - q->s2);
        q->target_moved = 1;
        double start[2] = {q->inv.dV, q->inv.dH};
        solve_pos(gs, o, p, q, start);
    }
}

/* move the target inward where the ellipse at the solution crosses the margin; re-solve */
static void respect_margin(const br_gearset *gs, const br_plan_opts *o, br_plan *p, br_plan_pos *q, br_tca_result *r)
{
    for (int pass = 0; pass < 2; pass++) {
        double e[2];
        if (tca_at(gs, o->side, q->inv.dV, q->inv.dH, q->inv.dJ, 1, r) || ellipse_extent(r, e)) return;
        double t[2] = {q->s1, q->s2}, c[2] = {q->inv.s1, q->inv.s2};
        int moved = 0;
        for (int k = 0; k < 2; k++) {
            double lo = o->margin + e[k], hi = 1 - o->margin - e[k];
            if (lo > hi) lo = hi = 0.5;
            if (c[k] < lo - 1e-3) { t[k] += lo - c[k]; moved = 1; }
            if (c[k] > hi + 1e-3) { t[k] -= c[k] - hi; moved = 1; }
        }
        if (!moved) return;
        q->s1 = t[0]; q->s2 = t[1]; q->target_moved = 1;
        double start[2] = {q->inv.dV, q->inv.dH};
        solve_pos(gs, o, p, q, start);
    }
}

/* union of the positions' marking patterns inside the margins */
static void coverage(const br_gearset *gs, const br_plan_opts *o, br_plan *p, br_tca_result *r)
{
    br_pattern one;
    if (br_pattern_alloc(&p->cover, o->cov_n1, o->cov_n2) || br_pattern_alloc(&one, o->cov_n1, o->cov_n2)) return;
    for (int i = 0; i < p->n; i++) {
        const br_inverse_result *v = &p->pos[i].inv;
        br_tca_opts t = br_tca_default_opts();
        t.side = o->side; t.ellipses = 0; t.n_pos = 41;
        t.mis = (br_misalign){v->dV, v->dH, v->dJ, 0};
        if (br_tca_run(gs, &t, r)) continue;
        for (long c = 0; c < (long)one.n1 * one.n2; c++) one.gap_um[c] = INFINITY;
        br_pattern_marking(gs, &t, r, BR_DELTA_MARK, &one);
        for (long c = 0; c < (long)one.n1 * one.n2; c++) p->cover.mark[c] |= one.mark[c];
    }
    int inside = 0, cov = 0;
    for (int a = 0; a < p->cover.n1; a++)
        for (int b = 0; b < p->cover.n2; b++) {
            double s1 = br_pattern_s1(&p->cover, a), s2 = br_pattern_s2(&p->cover, b);
            if (s1 < o->margin || s1 > 1 - o->margin || s2 < o->margin || s2 > 1 - o->margin) continue;
            inside++;
            cov += p->cover.mark[a * p->cover.n2 + b] != 0;
        }
    p->coverage = inside ? (double)cov / inside : 0;
    p->have_coverage = 1;
    br_pattern_free(&one);
}

int br_plan_run(const br_gearset *gs, const br_plan_opts *o, br_plan *p)
{
    memset(p, 0, sizeof *p);
    br_tca_result *r = br_malloc(1, sizeof *r, "a TCA result");
    if (br_backlash_linear(gs, &p->bl)) { free(r); return 3; }
    if (tca_at(gs, o->side, 0, 0, 0, 1, r) || ellipse_extent(r, p->e_s)) p->e_s[0] = p->e_s[1] = 0.1;
    if (targets(o, p->e_s, p)) { free(r); return 2; }
    reachable_map(gs, o, p, r);
    int solved = 0;
    for (int i = 0; i < p->n; i++) {
        br_plan_pos *q = &p->pos[i];
        /* continuation along the traverses 1-2-3-4 and 1-5-6-7 (grid: from the previous) */
        const br_plan_pos *from = o->path == BR_PATH_SEVEN ? (i == 4 ? &p->pos[0] : (i > 0 ? &p->pos[i - 1] : NULL))
                                                           : (i > 0 ? &p->pos[i - 1] : NULL);
        double prev[2] = {from ? from->inv.dV : 0, from ? from->inv.dH : 0};
        solve_pos(gs, o, p, q, from ? prev : NULL);
        if (q->inv.status == BR_INV_NO_CONTACT) continue;
        respect_margin(gs, o, p, q, r);
        avoid_edges(gs, o, p, q);
        if (q->inv.status != BR_INV_OK) { q->target_moved = 1; q->s1 = q->inv.s1; q->s2 = q->inv.s2; }
        solved++;
    }
    if (o->coverage) coverage(gs, o, p, r);
    free(r);
    return solved ? 0 : 3;
}

void br_plan_free(br_plan *p) { br_pattern_free(&p->cover); }
