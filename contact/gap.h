/* Method B: the rotational gap between the gear flank and the pinion flank (GEOMETRY.md §4.5).
   The gear is held at a gear angle; for a gear flank point P, delta(P) is the pinion rotation in
   the driving sense that brings the pinion flank onto P. First contact is the smallest delta. */
#ifndef BR_CONTACT_GAP_H
#define BR_CONTACT_GAP_H

#include "contact/gearset.h"

/* Edges a contact point can lie on (DESIGN.md `edge` values, same order). */
enum { BR_EDGE_NONE = 0, BR_EDGE_TIP, BR_EDGE_ROOT, BR_EDGE_TOE, BR_EDGE_HEEL, BR_EDGE_PTIP,
       BR_EDGE_PROOT, BR_EDGE_PTOE, BR_EDGE_PHEEL };
extern const char *const br_edge_names[9];

/* Everything fixed for one side and one misalignment. */
typedef struct br_gap {
    const br_gearset *gs;
    int side;
    const br_flank *gf, *pf;  /* gear and pinion flanks of the side */
    int sg1, sg2;             /* rotation senses */
    double phi20, m21, pitch2;/* reference gear angle, z1/z2, 2 pi/z2 */
    br_m3 RyT;                /* transposed pinion axis rotation Ry(Sigma + dSigma) */
    br_v3 o1, k1;             /* pinion origin and axis in S_h (misaligned) */
    double dJ;                /* gear axial shift */
    const br_toothmods *mods; /* per-tooth deviations and bumps */
    int base;                 /* mesh index: pair k is the absolute pair base + k (teeth 1 + base + k) */
} br_gap;

/* A gap evaluation. */
typedef struct br_gap_point {
    double delta;   /* rad, driving sense; INFINITY when P has no pinion mate (outside its flank) */
    double s1, s2;  /* gear flank coordinates */
    double p1, p2;  /* pinion flank coordinates of P's image */
    br_v3 rh, nh;   /* gear point and gear outward normal in S_h */
    double lever1;  /* |(k1 x (r - O1)) . n|: normal distance per pinion rotation (mm/rad) */
    int edge;       /* BR_EDGE_* (set by the minimum search) */
    double chain[2];/* the smooth search's minimum (warm start of the next position) */
} br_gap_point;

/* Does the contact lie in a cell with an invalid node (fillet, undercut, unsolved) of the gear or
   the pinion flank, that is on the extrapolated surface rather than the real flank? */
int br_gap_point_extrapolated(const br_gap *g, const br_gap_point *c);

/* Teeth (1-based) of pair k: gear (base + k) mod z2 + 1, pinion (base + k) mod z1 + 1. */
int br_gap_gear_tooth(const br_gap *g, int k);
int br_gap_pinion_tooth(const br_gap *g, int k);

void br_gap_init(br_gap *g, const br_gearset *gs, int side, const br_misalign *mis);

/* Gap of gear point (s1, s2) of pair k at absolute gear angle phi2 (driven sense): the pair's gear
   is turned to phi2 - K 2pi/z2 and its pinion to the nominal (phi2 - K 2pi/z2 - phi20)/m21 with
   K = base + k; the teeth's deviations and bumps enter along the normals (§7.1).
   Returns 1 when P and its pinion image lie on valid flank, else 0 (delta = INFINITY). */
int br_gap_eval(const br_gap *g, double phi2, int k, double s1, double s2, br_gap_point *out);

/* delta only (the fast path of the minimum search): s inside [0,1]^2 with valid nodes on both
   members, else INFINITY. */
double br_gap_delta(const br_gap *g, double phi2, int k, double s1, double s2);

/* Which edge (BR_EDGE_*) a gap point lies on, within eps of the gear domain or two pinion cells. */
int br_gap_classify_edge(const br_gap *g, const br_gap_point *p, double eps);

/* Pinion nominal angle of pair k at gear angle phi2. */
double br_gap_phi1_nominal(const br_gap *g, double phi2, int k);

/* Smallest gap of pair k at phi2: a coarse scan of the gear grid (or the warm start `start`,
   s1 s2), then a projected Newton refinement on the continuous gap (3x3 stencil, h = 1/4 grid
   step). Returns 1 with the refined point (edge classified), 0 when the pair has no contact
   candidate at all. */
int br_gap_pair_min(const br_gap *g, double phi2, int k, const double *start, br_gap_point *out);

#endif
