/* Marking-compound pattern from Method B gaps. */
#include "contact/pattern.h"
#include "util/mem.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int br_pattern_alloc(br_pattern *p, int n1, int n2)
{
    memset(p, 0, sizeof *p);
    if (n1 < 1 || n2 < 1 || (long)n1 * n2 > BR_FLANK_MAX_NODES) return -1;
    p->n1 = n1; p->n2 = n2;
    p->mark = br_calloc((size_t)n1 * n2, 1, "a contact pattern");
    p->gap_um = br_malloc((size_t)n1 * n2, sizeof(float), "a contact pattern");
    for (long k = 0; k < (long)n1 * n2; k++) p->gap_um[k] = INFINITY;
    return 0;
}

void br_pattern_free(br_pattern *p)
{
    free(p->mark);
    free(p->gap_um);
    memset(p, 0, sizeof *p);
}

void br_pattern_marking(const br_gearset *gs, const br_tca_opts *o, const br_tca_result *r,
                        double delta_mark, br_pattern *p)
{
    br_gap g;
    br_gap_init(&g, gs, o->side, &o->mis);
    for (int t = 0; t < r->n; t++) {
        const br_tca_sample *s = &r->s[t];
        if (s->pair == -2) continue;
        for (int k = -1; k <= 1; k++)
            for (int i = 0; i < p->n1; i++)
                for (int j = 0; j < p->n2; j++) {
                    br_gap_point q;
                    if (!br_gap_eval(&g, s->phi2, k, br_pattern_s1(p, i), br_pattern_s2(p, j), &q)) continue;
                    float gap = (float)((q.delta - s->c.delta) * q.lever1 * 1e3);
                    int c = i * p->n2 + j;
                    if (gap < p->gap_um[c]) p->gap_um[c] = gap;
                }
    }
    for (long c = 0; c < (long)p->n1 * p->n2; c++) p->mark[c] = p->gap_um[c] <= delta_mark * 1e3;
}
