/* Forward unloaded TCA over a mesh cycle (GEOMETRY.md §4.4-4.7). */
#include "contact/tca.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "contact/curvature.h"
#include "contact/ellipse.h"
#include "util/solve.h"

br_tca_opts br_tca_default_opts(void)
{
    br_tca_opts o = {0};
    o.side = BR_DRIVE;
    o.n_pos = 61;
    o.ellipses = 1;
    o.delta = BR_DELTA_MARK;
    return o;
}

static void warn(br_tca_result *r, const char *msg)
{
    if (!r->warnings++) snprintf(r->warning, sizeof r->warning, "%s", msg);
}

int br_tca_contact(const br_gap *g, double phi2, double warm[3][2], br_gap_point *out)
{
    int best = -2;
    out->delta = INFINITY;
    for (int k = -1; k <= 1; k++) {
        br_gap_point p;
        const double *st = warm && !isnan(warm[k + 1][0]) ? warm[k + 1] : NULL;
        if (!br_gap_pair_min(g, phi2, k, st, &p)) continue;
        if (warm) { warm[k + 1][0] = p.chain[0]; warm[k + 1][1] = p.chain[1]; }
        if (p.delta < out->delta) { *out = p; best = k; }
    }
    return best;
}

/* refined gap of pair k at any phi2, warm-started from the nearest cycle sample of that pair */
typedef struct pair_fn { const br_gap *g; const br_tca_result *r; int k, kb; } pair_fn;

static double pair_delta(const pair_fn *f, int k, double phi2)
{
    const br_tca_result *r = f->r;
    int best = -1;
    for (int i = 0; i < r->n; i++)
        if (!isnan(r->s[i].warm[k + 1][0]) && (best < 0 || fabs(r->s[i].phi2 - phi2) < fabs(r->s[best].phi2 - phi2)))
            best = i;
    br_gap_point p;
    if (!br_gap_pair_min(f->g, phi2, k, best >= 0 ? r->s[best].warm[k + 1] : NULL, &p)) return INFINITY;
    return p.delta;
}

/* delta_k - delta_kb: its roots are the transfer points */
static double transfer_fn(double phi2, void *user)
{
    pair_fn *f = user;
    double a = pair_delta(f, f->k, phi2), b = pair_delta(f, f->kb, phi2);
    if (!isfinite(a) && !isfinite(b)) return NAN;
    if (!isfinite(a)) return 1.0;
    if (!isfinite(b)) return -1.0;
    return a - b;
}

static double delta0_fn(double phi2, void *user)
{
    pair_fn *f = user;
    double d = pair_delta(f, 0, phi2);
    return isfinite(d) ? d : 1.0;
}

/* transfer between pair 0 and pair kb (+1 after, -1 before), scanning outward from phi2c */
static int find_transfer(const br_gap *g, const br_tca_result *r, int kb, double phi2c, double *phi2t)
{
    pair_fn f = {g, r, 0, kb};
    double step = g->pitch2 / 20.0, a = phi2c, fa = transfer_fn(a, &f);
    if (!(fa < 0)) return -1;
    for (int i = 1; i <= 24; i++) {
        double b = phi2c + kb * i * step, fb = transfer_fn(b, &f);
        if (fb > 0) {
            double lo = fmin(a, b), hi = fmax(a, b);
            return br_brent(transfer_fn, &f, lo, hi, 1e-13, phi2t);
        }
        a = b;
    }
    return -1;
}

void br_tca_recheck(const br_gap *g, double phi2, double warm[3][2], int *pair, br_gap_point *c)
{
    for (int k = -1; k <= 1; k++) {
        br_gap_point p;
        if (!br_gap_pair_min(g, phi2, k, NULL, &p)) continue;
        double cur = *pair == k ? c->delta : INFINITY;
        if (isnan(warm[k + 1][0]) || p.delta < cur - 1e-15) {
            if (*pair == k || isnan(warm[k + 1][0])) { warm[k + 1][0] = p.chain[0]; warm[k + 1][1] = p.chain[1]; }
            if (p.delta < c->delta) { *c = p; *pair = k; warm[k + 1][0] = p.chain[0]; warm[k + 1][1] = p.chain[1]; }
        }
    }
}

/* samples over one cycle: phi1 nominal in [-pi/z1, pi/z1] */
static int sample_cycle(const br_gap *g, const br_tca_opts *o, br_tca_result *r)
{
    double warm[3][2] = {{NAN, NAN}, {NAN, NAN}, {NAN, NAN}}, half = BR_PI / g->gs->a.z1;
    int found = 0;
    r->n = o->n_pos;
    for (int i = 0; i < o->n_pos; i++) {
        br_tca_sample *s = &r->s[i];
        double phi1n = -half + 2 * half * i / (o->n_pos - 1);
        s->phi2 = g->phi20 + (double)g->base * g->pitch2 + g->m21 * phi1n;
        s->pair = br_tca_contact(g, s->phi2, warm, &s->c);
        if (i % 15 == 7) br_tca_recheck(g, s->phi2, warm, &s->pair, &s->c); /* a second minimum? */
        memcpy(s->warm, warm, sizeof warm);
        if (s->pair == -2) { s->te = NAN; warn(r, "no pair in contact at a sampled position"); continue; }
        found++;
        s->phi1 = phi1n + s->c.delta;
        s->te = -g->m21 * s->c.delta;
        s->edge = s->c.edge;
        r->n_edge += s->c.edge != BR_EDGE_NONE;
        if (br_gap_point_extrapolated(g, &s->c)) {
            r->n_extrap++;
            warn(r, BR_EXTRAP_WARNING);
        }
    }
    return found;
}

static void sample_ellipses(const br_gap *g, const br_tca_opts *o, br_tca_result *r)
{
    for (int i = 0; i < r->n; i++) {
        br_tca_sample *s = &r->s[i];
        br_ellipse e;
        if (s->pair == -2 || br_ellipse_at(g, s->phi2, s->pair, &s->c, o->delta, &e)) continue;
        s->a = e.a; s->b = e.b; s->truncated = e.truncated; s->ell_angle = e.angle;
        if (s->edge == BR_EDGE_NONE) s->edge = e.trunc_edge;
        s->major[0] = e.major_s[0]; s->major[1] = e.major_s[1];
        s->minor[0] = e.minor_s[0]; s->minor[1] = e.minor_s[1];
        br_curvature cg, cp;
        if (br_flank_curvature(g->gf, s->c.s1, s->c.s2, &cg) == 0) {
            s->kg[0] = cg.k[0]; s->kg[1] = cg.k[1]; s->kg_dir = cg.angle[0];
        }
        if (br_flank_curvature(g->pf, s->c.p1, s->c.p2, &cp) == 0) {
            s->kp[0] = cp.k[0]; s->kp[1] = cp.k[1]; s->kp_dir = cp.angle[0];
        }
    }
}

/* pair-0 contact at the pinion angle phi1 (fixed point of the gear angle) */
int br_tca_contact_at_phi1(const br_gap *g, double phi1, br_gap_point *c, double *phi2_out)
{
    double phi2 = g->phi20 + (double)g->base * g->pitch2 + g->m21 * phi1, st[2];
    int have = 0;
    for (int it = 0; it < 20; it++) {
        if (!br_gap_pair_min(g, phi2, 0, have ? st : NULL, c)) return -1;
        st[0] = c->s1; st[1] = c->s2; have = 1;
        double next = g->phi20 + (double)g->base * g->pitch2 + g->m21 * (phi1 - c->delta);
        if (fabs(next - phi2) < 1e-14) break;
        phi2 = next;
    }
    *phi2_out = phi2;
    return 0;
}

typedef struct valley_ctx { const br_gap *g; const br_tca_sample *s; int along_s2; double fixed; } valley_ctx;

/* normal gap of the gear point on the station `fixed` at coordinate x, relative to the contact */
static double valley_gap(double x, void *user)
{
    const valley_ctx *v = user;
    br_gap_point p;
    double s1 = v->along_s2 ? v->fixed : x, s2 = v->along_s2 ? x : v->fixed;
    if (!br_gap_eval(v->g, v->s->phi2, v->s->pair, s1, s2, &p)) return 1.0;
    return (p.delta - v->s->c.delta) * p.lever1;
}

/* fraction of the stations (s1 = const when along_s2, else s2 = const) whose smallest gap is
   below tol, measured as the span between the first and the last such station */
static double valley_span(const br_gap *g, const br_tca_sample *s, int along_s2, double tol)
{
    valley_ctx v = {g, s, along_s2, 0};
    int n = 41, first = -1, last = -1;
    for (int i = 0; i < n; i++) {
        double gmin;
        v.fixed = (double)i / (n - 1);
        br_brent_min(valley_gap, &v, 0, 1, 1e-6, &gmin);
        if (gmin < tol) { if (first < 0) first = i; last = i; }
    }
    return first < 0 ? 0 : (double)(last - first) / (n - 1);
}

/* line contact: at the middle sample the gap stays below 0.1 um along a valley that crosses
   more than 40 % of the flank (lengthwise or in profile); a crowned pair rises above 0.1 um
   within a few mm of the contact point */
static int is_line_contact(const br_gap *g, const br_tca_result *r)
{
    /* pair 0 at the middle sample: its contact line passes through the design point */
    br_tca_sample s = r->s[r->n / 2];
    if (!br_gap_pair_min(g, s.phi2, 0, s.warm[1], &s.c)) return 0;
    s.pair = 0;
    /* quick exit for a crowned pair: the valley is above tol 0.2 away from the contact */
    valley_ctx v = {g, &s, 1, 0};
    int low = 0;
    for (int k = 0; k < 4; k++) {
        double gmin, off = k & 1 ? 0.2 : -0.2, c0 = k < 2 ? s.c.s1 : s.c.s2;
        v.along_s2 = k < 2;
        v.fixed = c0 + off;
        if (v.fixed < 0 || v.fixed > 1) continue;
        br_brent_min(valley_gap, &v, 0, 1, 1e-6, &gmin);
        low += gmin < 1e-4;
    }
    if (!low) return 0;
    return valley_span(g, &s, 1, 1e-4) > 0.4 || valley_span(g, &s, 0, 1e-4) > 0.4;
}

/* transfers, exact TE extremes and the contact centre */
static void cycle_extremes(const br_gap *g, br_tca_result *r)
{
    double t_in, t_out, best = INFINITY, phi2c = g->phi20 + (double)g->base * g->pitch2;
    for (int i = 0; i < r->n; i++)
        if (r->s[i].pair == 0 && r->s[i].c.delta < best) { best = r->s[i].c.delta; phi2c = r->s[i].phi2; }
    if (find_transfer(g, r, -1, phi2c, &t_in) || find_transfer(g, r, +1, phi2c, &t_out)) {
        warn(r, "transfer points not found (pair 0 never carries the mesh alone?)");
        return;
    }
    pair_fn f = {g, r, 0, 0};
    double dmin, phi2m = br_brent_min(delta0_fn, &f, t_in, t_out, 1e-12, &dmin);
    (void)phi2m;
    double d_in = delta0_fn(t_in, &f), d_out = delta0_fn(t_out, &f);
    r->have_transfers = 1;
    r->phi1_transfer[0] = br_gap_phi1_nominal(g, t_in, 0) + d_in;
    r->phi1_transfer[1] = br_gap_phi1_nominal(g, t_out, 0) + d_out;
    r->te_max = fmax(r->te_max, -g->m21 * dmin);
    r->te_min = fmin(fmin(r->te_min, -g->m21 * d_in), -g->m21 * d_out);
    double phi2;
    if (br_tca_contact_at_phi1(g, 0.5 * (r->phi1_transfer[0] + r->phi1_transfer[1]), &r->centre, &phi2) == 0) {
        r->centre_ok = 1;
        r->centre_edge = r->centre.edge;
    }
}

int br_tca_run(const br_gearset *gs, const br_tca_opts *o, br_tca_result *r)
{
    memset(r, 0, sizeof *r);
    if (o->n_pos < 3 || o->n_pos > BR_TCA_MAX_POS || !gs->side[o->side].built) return 3;
    br_gap g;
    br_gap_init(&g, gs, o->side, &o->mis);
    g.base = o->base;
    if (o->ignore_mods) g.mods = &br_toothmods_none;
    if (!sample_cycle(&g, o, r)) return 3;
    r->te_max = -INFINITY; r->te_min = INFINITY;
    for (int i = 0; i < r->n; i++)
        if (isfinite(r->s[i].te)) { r->te_max = fmax(r->te_max, r->s[i].te); r->te_min = fmin(r->te_min, r->s[i].te); }
    r->line_contact = is_line_contact(&g, r);
    if (!r->line_contact) cycle_extremes(&g, r);
    r->te_pp = r->te_max - r->te_min;
    if (o->ellipses) sample_ellipses(&g, o, r);
    return 0;
}
