/* Per-tooth deviations and bumps: loading, evaluation, candidate points. */
#include "contact/toothmods.h"
#include "util/mem.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

const br_toothmods br_toothmods_none;

void br_toothmods_free(br_toothmods *m)
{
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            br_dev_free(&m->dev[a][b]);
            free(m->cands[a][b]);
        }
    memset(m, 0, sizeof *m);
}

static void add_cand(br_toothmods *m, int member, int side, int tooth, double s1, double s2)
{
    br_tooth_cands *c = &m->cands[member][side][tooth - 1];
    if (c->n >= BR_MAX_PEAKS + BR_MAX_BUMPS) return;
    c->s[c->n][0] = s1;
    c->s[c->n][1] = s2;
    c->n++;
}

/* local maxima (> 0.01 um) of a tooth's field on a 41 x 21 sampling, highest first */
static void add_peaks(br_toothmods *m, int member, int side, int tooth)
{
    enum { N1 = 41, N2 = 21 };
    static double v[N1][N2];
    for (int i = 0; i < N1; i++)
        for (int j = 0; j < N2; j++) v[i][j] = br_dev_eval_um(&m->dev[member][side], tooth, i / (N1 - 1.0), j / (N2 - 1.0));
    for (int k = 0; k < BR_MAX_PEAKS; k++) {
        int bi = -1, bj = -1;
        for (int i = 1; i < N1 - 1; i++)
            for (int j = 1; j < N2 - 1; j++) {
                int peak = v[i][j] > 0.01;
                for (int a = -1; a <= 1 && peak; a++)
                    for (int b = -1; b <= 1; b++) peak &= (a == 0 && b == 0) || v[i][j] >= v[i + a][j + b];
                if (peak && (bi < 0 || v[i][j] > v[bi][bj])) { bi = i; bj = j; }
            }
        if (bi < 0) return;
        add_cand(m, member, side, tooth, bi / (N1 - 1.0), bj / (N2 - 1.0));
        v[bi][bj] = -INFINITY; /* next peak */
    }
}

static int alloc_cands(br_toothmods *m, int member, int side)
{
    if (m->cands[member][side]) return 0;
    m->cands[member][side] = br_calloc((size_t)m->z[member], sizeof(br_tooth_cands), "per-tooth start points");
    m->any[member][side] = 1;
    return 0;
}

int br_toothmods_load(br_toothmods *m, const br_spec *spec, const br_chart *chart, const int *z,
                      char *err, int err_sz)
{
    memset(m, 0, sizeof *m);
    for (int a = 0; a < 2; a++) { m->z[a] = z[a]; m->chart[a] = chart[a]; }
    for (int a = 0; a < 2; a++)
        for (int b = 0; b < 2; b++) {
            if (!spec->deviation_path[a][b][0]) continue;
            if (br_dev_load_csv(spec->deviation_path[a][b], &chart[a], z[a], &m->dev[a][b], err, err_sz)) {
                br_toothmods_free(m);
                return 2;
            }
            if (m->dev[a][b].n_measured == 0) continue;
            if (alloc_cands(m, a, b)) { snprintf(err, err_sz, "out of memory"); br_toothmods_free(m); return 2; }
            for (int t = 1; t <= z[a]; t++)
                if (br_dev_has_tooth(&m->dev[a][b], t)) add_peaks(m, a, b, t);
        }
    for (int i = 0; i < spec->n_bumps; i++) {
        const br_bump *bp = &spec->bumps[i];
        if (bp->height_um == 0.0) continue; /* a zero bump changes nothing, bit for bit */
        if (alloc_cands(m, bp->member, bp->side)) { snprintf(err, err_sz, "out of memory"); br_toothmods_free(m); return 2; }
        m->bumps[m->n_bumps++] = *bp;
        if (bp->height_um > 0) add_cand(m, bp->member, bp->side, bp->tooth, bp->s1, bp->s2);
    }
    return 0;
}

int br_toothmods_tooth_any(const br_toothmods *m, int member, int side, int tooth)
{
    if (!m->any[member][side]) return 0;
    if (br_dev_has_tooth(&m->dev[member][side], tooth)) return 1;
    for (int i = 0; i < m->n_bumps; i++)
        if (m->bumps[i].member == member && m->bumps[i].side == side && m->bumps[i].tooth == tooth) return 1;
    return 0;
}

double br_toothmods_um(const br_toothmods *m, int member, int side, int tooth, double s1, double s2)
{
    if (!m->any[member][side]) return 0.0;
    double d = br_dev_eval_um(&m->dev[member][side], tooth, s1, s2);
    for (int i = 0; i < m->n_bumps; i++) {
        const br_bump *b = &m->bumps[i];
        if (b->member == member && b->side == side && b->tooth == tooth) d += br_bump_eval_um(b, &m->chart[member], s1, s2);
    }
    return d;
}

const br_tooth_cands *br_toothmods_cands(const br_toothmods *m, int member, int side, int tooth)
{
    if (!m->cands[member][side]) return NULL;
    const br_tooth_cands *c = &m->cands[member][side][tooth - 1];
    return c->n ? c : NULL;
}
