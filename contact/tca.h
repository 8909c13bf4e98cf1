/* Unloaded tooth contact analysis over a mesh cycle (GEOMETRY.md §4.4-4.9): transmission error
   as the envelope of the adjacent pairs, transfer points, exact peak-to-peak, contact centre,
   path of contact with its ellipses and edge flags. Method B (contact/gap.h) underneath. */
#ifndef BR_CONTACT_TCA_H
#define BR_CONTACT_TCA_H

#include "contact/gap.h"

#define BR_DELTA_MARK 0.00635 /* elastic approach for contact ellipses and patterns, mm */
#define BR_TCA_MAX_POS 4001
#define BR_EXTRAP_WARNING "contact on an extrapolated part of a flank (fillet, undercut or unsolved nodes): " \
                          "the result there is not the real flank's"

typedef struct br_tca_opts {
    int side;            /* BR_DRIVE | BR_COAST */
    br_misalign mis;     /* assembly errors */
    int n_pos;           /* samples over one mesh cycle (default 61) */
    int ellipses;        /* compute contact ellipses along the path */
    double delta;        /* elastic approach for the ellipses, mm (default BR_DELTA_MARK) */
    int base;            /* mesh index: pair 0 is gear tooth base+1, pinion tooth base+1 (mod z) */
    int ignore_mods;     /* analyse the nominal, identical teeth (deviations and bumps ignored) */
} br_tca_opts;

br_tca_opts br_tca_default_opts(void);

/* one sample of the path of contact */
typedef struct br_tca_sample {
    double phi1;         /* pinion angle at contact, rad, driving sense, 0 at M (nominal) */
    double phi2;         /* gear angle, driven sense (absolute) */
    double te;           /* transmission error, gear rad (+ = gear ahead) */
    int pair;            /* pair in contact (-1, 0, +1) */
    br_gap_point c;      /* contact point (gear s, pinion s, edge) */
    double a, b;         /* contact ellipse semi-axes, mm (0 when not computed) */
    double ell_angle;    /* major axis angle on the gear flank from the lengthwise tangent, rad */
    double major[2];     /* major-axis direction in gear (s1, s2) per mm on the flank */
    double minor[2];     /* minor-axis direction in gear (s1, s2) per mm on the flank */
    int truncated;       /* the ellipse crosses a flank boundary */
    int edge;            /* BR_EDGE_* of the point, else of the ellipse's first boundary */
    double kg[2], kg_dir;/* gear principal curvatures (1/mm) and the first one's direction from s1, rad */
    double kp[2], kp_dir;/* the same of the pinion (its own outward normal), with ellipses */
    double warm[3][2];   /* refined minima (gear s1, s2) of pairs -1, 0, +1 (NAN: none) */
} br_tca_sample;

typedef struct br_tca_result {
    int n;                     /* samples */
    br_tca_sample s[BR_TCA_MAX_POS];
    double te_pp;              /* exact peak-to-peak, rad */
    double te_max, te_min;     /* rad */
    int line_contact;          /* exact conjugate: no transfer points, no centre */
    int have_transfers;
    double phi1_transfer[2];   /* pinion angles of the transfers into and out of pair 0 */
    int centre_ok;
    br_gap_point centre;       /* contact centre (§4.7) */
    int centre_edge;
    int n_edge;                /* samples in edge contact */
    int n_extrap;              /* (BR_EXTRAP_WARNING) */              /* samples whose contact lies in a cell with an invalid node (fillet, undercut,
                                  unsolved): an extrapolated surface, not the real flank (a warning) */
    int warnings;              /* counted numerical warnings (a pair without contact, ...) */
    char warning[256];         /* the first warning */
} br_tca_result;

/* Forward TCA of one side. Returns 0, or 3 when no sample found any contact. */
int br_tca_run(const br_gearset *gs, const br_tca_opts *o, br_tca_result *res);

/* Pair-0 contact at pinion angle phi1 (driving sense, 0 at M): the gear angle is the fixed point
   phi2 = phi20 + m21 (phi1 - delta_0(phi2)). Returns 0 or -1. */
int br_tca_contact_at_phi1(const br_gap *g, double phi1, br_gap_point *c, double *phi2);

/* Check the warm-started minima of pairs -1..+1 at phi2 against fresh coarse scans; keep the
   lower (a second minimum elsewhere on the flank). Updates *pair, *c and warm. */
void br_tca_recheck(const br_gap *g, double phi2, double warm[3][2], int *pair, br_gap_point *c);

/* Refined smallest gap over pairs -1, 0, +1 at gear angle phi2; `warm` (3 x 2 s-coordinates,
   may be NULL) warm-starts each pair and receives the new minima. Returns the pair index or -2. */
int br_tca_contact(const br_gap *g, double phi2, double warm[3][2], br_gap_point *out);

#endif
