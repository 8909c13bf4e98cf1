/* Per-tooth flank modifications of a gear set: measured deviation fields and synthetic bumps,
   per member and side, in um along the outward normal (+ = extra material), GEOMETRY.md §7.
   Teeth are 1-based. Immutable after loading; the TCA reads them through br_gap. */
#ifndef BR_CONTACT_TOOTHMODS_H
#define BR_CONTACT_TOOTHMODS_H

#include "contact/bump.h"
#include "contact/chart.h"
#include "contact/deviation.h"

#define BR_MAX_PEAKS 8 /* candidate start points per tooth from a deviation field */

typedef struct br_tooth_cands { int n; double s[BR_MAX_PEAKS + BR_MAX_BUMPS][2]; } br_tooth_cands;

typedef struct br_toothmods {
    int z[2];                    /* tooth counts [member] */
    br_chart chart[2];           /* member charts (bump radii are in mm of the chart) */
    br_devfield dev[2][2];       /* [member][side] measured fields (n_measured = 0: none) */
    int n_bumps;
    br_bump bumps[BR_MAX_BUMPS];
    br_tooth_cands *cands[2][2]; /* [member][side] per tooth (z entries) or NULL when unmodified */
    int any[2][2];               /* the member side has any modification */
} br_toothmods;

/* No modifications at all (for the nominal, identical-teeth analysis). */
extern const br_toothmods br_toothmods_none;

/* Load the design's deviation files and bumps; chart and z are [member] arrays of 2 (pointers,
   not [2] parameters: GCC 12 -O3 misreads those as 8-byte regions). Returns 0, or 2 with the
   reader's message. */
int br_toothmods_load(br_toothmods *m, const br_spec *spec, const br_chart *chart, const int *z,
                      char *err, int err_sz);
void br_toothmods_free(br_toothmods *m);

/* does the tooth (1-based) carry any deviation or bump? */
int br_toothmods_tooth_any(const br_toothmods *m, int member, int side, int tooth);

/* total modification (um) of `tooth` (1-based) at (s1, s2); exactly 0 where there is none */
double br_toothmods_um(const br_toothmods *m, int member, int side, int tooth, double s1, double s2);

/* the tooth's candidate points (bump centres, deviation peaks) for the minimum search, or NULL */
const br_tooth_cands *br_toothmods_cands(const br_toothmods *m, int member, int side, int tooth);

#endif
