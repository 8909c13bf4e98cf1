/* Revolution and hunting-cycle TE with the actual teeth of every pair. */
#include "contact/revolution.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/orders.h"
#include "util/mem.h"

br_rev_opts br_rev_default_opts(void)
{
    br_rev_opts o = {BR_DRIVE, {0, 0, 0, 0}, 61, 0};
    return o;
}

static int gcd(int a, int b) { return b ? gcd(b, a % b) : a; }

/* the nominal transfer window of pair 0 (identical teeth), else one pitch centred at M */
static void nominal_window(const br_gearset *gs, const br_rev_opts *o, double w[2])
{
    br_tca_result *r = br_malloc(1, sizeof *r, "a TCA result");
    br_tca_opts t = br_tca_default_opts();
    t.side = o->side; t.mis = o->mis; t.ellipses = 0; t.ignore_mods = 1;
    double half = BR_PI / gs->a.z1;
    w[0] = -half; w[1] = half;
    if (br_tca_run(gs, &t, r) == 0 && r->have_transfers) {
        w[0] = r->phi1_transfer[0];
        w[1] = w[0] + 2 * half; /* exactly one pitch, so that the meshes tile the revolution */
    }
    free(r);
}

/* warm starts move one pair down from mesh m to m + 1 (absolute pair m + 1 + k = m + (k + 1)) */
static void shift_warm(double warm[3][2])
{
    memmove(warm[0], warm[1], 2 * sizeof warm[0]);
    warm[2][0] = warm[2][1] = NAN;
}

static int sample_meshes(const br_gearset *gs, const br_rev_opts *o, br_rev_result *r)
{
    br_gap g;
    br_gap_init(&g, gs, o->side, &o->mis);
    double warm[3][2] = {{NAN, NAN}, {NAN, NAN}, {NAN, NAN}}, p1 = 2 * BR_PI / gs->a.z1;
    for (int m = 0; m < r->n_mesh; m++) {
        g.base = m;
        if (m) shift_warm(warm);
        for (int j = 0; j < r->n_pos; j++) {
            br_rev_sample *s = &r->s[m * r->n_pos + j];
            double phi1n = r->window[0] + p1 * j / r->n_pos;
            s->phi2 = g.phi20 + m * g.pitch2 + g.m21 * phi1n;
            s->pair = br_tca_contact(&g, s->phi2, warm, &s->c);
            if (j % 15 == 7) br_tca_recheck(&g, s->phi2, warm, &s->pair, &s->c);
            if (s->pair == -2) return 3;
            s->mesh = m;
            s->te = -g.m21 * s->c.delta;
            s->phi1 = m * p1 + phi1n + s->c.delta;
            s->gear_tooth = br_gap_gear_tooth(&g, s->pair);
            s->pinion_tooth = br_gap_pinion_tooth(&g, s->pair);
            r->n_edge += s->c.edge != BR_EDGE_NONE;
            r->n_extrap += br_gap_point_extrapolated(&g, &s->c);
        }
    }
    return 0;
}

/* per-tooth and total peak-to-peak: gear tooth (m mod z2) + 1 owns the window of mesh m */
static void peak_to_peak(const br_gearset *gs, br_rev_result *r)
{
    int z2 = gs->a.z2;
    double *lo = br_malloc((size_t)z2, sizeof(double), "per-tooth TE"), *hi = br_malloc((size_t)z2, sizeof(double), "per-tooth TE");
    double a = INFINITY, b = -INFINITY;
    for (int t = 0; t < z2; t++) { lo[t] = INFINITY; hi[t] = -INFINITY; }
    for (int i = 0; i < r->n; i++) {
        int t = r->s[i].mesh % z2;
        lo[t] = fmin(lo[t], r->s[i].te); hi[t] = fmax(hi[t], r->s[i].te);
        a = fmin(a, r->s[i].te); b = fmax(b, r->s[i].te);
    }
    for (int t = 0; t < z2; t++) r->tooth_pp[t] = hi[t] - lo[t];
    r->te_pp = b - a;
    free(lo);
    free(hi);
}

/* mesh orders k z2 (per gear revolution) at bins k z2 R, sidebands (z2 -+ m) R */
static void harmonics(const br_gearset *gs, br_rev_result *r)
{
    double *x = br_malloc((size_t)r->n, sizeof(double), "the revolution TE");
    for (int i = 0; i < r->n; i++) x[i] = r->s[i].te;
    int R = (int)lround(r->revs), z2 = gs->a.z2, bins[3 + 2 * BR_REV_SIDEBANDS];
    double amp[3 + 2 * BR_REV_SIDEBANDS];
    for (int k = 0; k < 3; k++) bins[k] = (k + 1) * z2 * R;
    for (int m = 0; m < BR_REV_SIDEBANDS; m++) { bins[3 + m] = (z2 - m - 1) * R; bins[3 + BR_REV_SIDEBANDS + m] = (z2 + m + 1) * R; }
    if (br_orders(x, r->n, bins, 3 + 2 * BR_REV_SIDEBANDS, amp) == 0) {
        memcpy(r->h, amp, sizeof r->h);
        memcpy(r->side_lo, amp + 3, sizeof r->side_lo);
        memcpy(r->side_hi, amp + 3 + BR_REV_SIDEBANDS, sizeof r->side_hi);
    }
    free(x);
}

int br_revolution_run(const br_gearset *gs, const br_rev_opts *o, br_rev_result *r)
{
    memset(r, 0, sizeof *r);
    int z1 = gs->a.z1, z2 = gs->a.z2;
    r->n_mesh = o->hunting ? z1 / gcd(z1, z2) * z2 : z2;
    r->n_pos = o->n_pos + (o->n_pos & 1); /* even, for the real FFT */
    double bytes = (double)r->n_mesh * r->n_pos * sizeof *r->s;
    if (r->n_mesh > BR_REV_MAX_MESHES || bytes > BR_REV_MAX_BYTES || r->n_pos < 4) {
        char b[32], lim[32];
        snprintf(r->err, sizeof r->err, "%s of %d/%d teeth: %d meshes (at most %d) x %d positions = %.0f samples need %s, "
                 "more than %s: use fewer --positions", o->hunting ? "the hunting cycle" : "a revolution", z1, z2, r->n_mesh,
                 BR_REV_MAX_MESHES, r->n_pos, (double)r->n_mesh * r->n_pos, br_mem_str(bytes, b, sizeof b),
                 br_mem_str(BR_REV_MAX_BYTES, lim, sizeof lim));
        return 2;
    }
    r->n = r->n_mesh * r->n_pos;
    r->revs = (double)r->n_mesh / z2;
    r->s = br_calloc((size_t)r->n, sizeof *r->s, "the revolution samples");
    r->tooth_pp = br_calloc((size_t)z2, sizeof(double), "per-tooth TE");
    nominal_window(gs, o, r->window);
    int rc = sample_meshes(gs, o, r);
    if (rc) return rc;
    peak_to_peak(gs, r);
    harmonics(gs, r);
    return 0;
}

void br_revolution_free(br_rev_result *r)
{
    free(r->s);
    free(r->tooth_pp);
    r->s = NULL;
    r->tooth_pp = NULL;
}
