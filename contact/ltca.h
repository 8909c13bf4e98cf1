/* Loaded tooth contact analysis at light load (GEOMETRY.md §6): Method B gaps on strips across the
   potential contact line of each pair, influence coefficients for contact (Love rectangles on the
   half-space) and tooth bending + shear (beam x lengthwise kernel) per member, load sharing as the
   linear complementarity problem it is (active set), and the torque balance on the gear by Brent. */
#ifndef BR_CONTACT_LTCA_H
#define BR_CONTACT_LTCA_H

#include <stdio.h>

#include "contact/pattern.h"
#include "contact/tca.h"

#define BR_LTCA_MAX_POS 1001
#define BR_LTCA_MAX_STRIPS 201
#define BR_LTCA_MAX_CELLS 61
/* strips x cells: the cell matrices grow with its square (3 pairs x 12 bytes, and the active-set
   system up to 8 (3 n)^2): 2500 keeps them under about 0.7 GB */
#define BR_LTCA_MAX_GRID 2500

typedef struct br_ltca_opts {
    int side;
    br_misalign mis;
    double torque_gear;  /* N mm, gear (wheel) torque */
    int n_pos;           /* positions over one mesh cycle (default 41) */
    int n_strips;        /* lengthwise strips over the gear face (default 41) */
    int n_cells;         /* cells across the contact line per strip, odd (default 15) */
    int base;            /* mesh index (teeth base + 1 in pair 0) */
    double lambda_factor;/* bending coupling length / whole depth (default 0.8) */
    int pattern_n1, pattern_n2; /* pattern map cells (default 41 x 21) */
    FILE *cells_csv;     /* when set: every loaded cell of every position, as CSV rows */
} br_ltca_opts;

br_ltca_opts br_ltca_default_opts(void);

typedef struct br_ltca_pos {
    double phi1, phi2;       /* pinion angle (loaded contact), gear angle */
    double te;               /* loaded TE, gear rad */
    double te_unloaded;      /* unloaded TE at the same gear angle, rad */
    double load[3];          /* normal load per pair (-1, 0, +1), N */
    double torque_gear, torque_pinion; /* N mm, from the loads */
    double max_q;            /* largest load per unit length of contact line, N/mm */
    double stiffness;        /* normal load / (normal approach x loaded length), N/mm/mm */
    int n_loaded;            /* loaded cells */
} br_ltca_pos;

typedef struct br_ltca_result {
    int n;
    br_ltca_pos pos[BR_LTCA_MAX_POS];
    double te_pp, te_pp_unloaded;  /* rad */
    double max_q;                  /* N/mm over the run */
    double stiffness;              /* mean mesh stiffness, N/(mm um) */
    double share_max;              /* largest share of the second pair */
    br_pattern pressure;           /* gap_um holds the largest pressure seen per cell (N/mm^2) */
    br_pattern marking;            /* light-load marking compound (6.35 um) */
    int warnings;
    char warning[256];
} br_ltca_result;

/* Returns 0, 2 (bad options: the reason in r->warning, before anything is allocated) or 3 (no
   contact / the torque cannot be balanced). */
int br_ltca_run(const br_gearset *gs, const br_ltca_opts *o, br_ltca_result *r);
void br_ltca_free(br_ltca_result *r);

/* The contact model alone on one strip (for the Hertz check): a line contact of two cylinders
   with relative radius R (mm) and line load q (N/mm) over a strip of length len (mm), composite
   modulus Es, discretised in n cells across a window of half-width W (mm), refined until the
   loaded zone spans >= 7 cells. Returns the half-width and peak pressure found (0), or -1 (n < 1,
   or the solver failed). */
int br_ltca_strip_hertz(double R, double q, double len, double Es, int n, double W, double *half_width,
                        double *p_max);

#endif
