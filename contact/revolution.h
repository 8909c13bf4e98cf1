/* Transmission error over whole revolutions (GEOMETRY.md §8.2): every mesh of a gear revolution
   (or of the hunting cycle), each pair with its actual teeth, per-tooth peak-to-peak and the
   mesh-order harmonics and sidebands by FFT. */
#ifndef BR_CONTACT_REVOLUTION_H
#define BR_CONTACT_REVOLUTION_H

#include "contact/tca.h"

#define BR_REV_MAX_MESHES 100000
#define BR_REV_MAX_BYTES (1024.0 * 1024 * 1024) /* the samples of one run take at most 1 GiB */
#define BR_REV_SIDEBANDS 3

typedef struct br_rev_opts {
    int side;
    br_misalign mis;
    int n_pos;       /* samples per mesh (default 61) */
    int hunting;     /* 0: one gear revolution (z2 meshes); 1: the hunting cycle (lcm(z1, z2)) */
} br_rev_opts;

br_rev_opts br_rev_default_opts(void);

typedef struct br_rev_sample {
    double phi1, phi2;      /* pinion angle at contact (driving sense, 0 at M of mesh 0), gear angle */
    double te;              /* gear rad */
    int mesh, pair;         /* mesh index m and the pair k (-1, 0, +1) in contact */
    int gear_tooth, pinion_tooth;
    br_gap_point c;
} br_rev_sample;

typedef struct br_rev_result {
    int n_mesh, n_pos, n;   /* meshes, samples per mesh, samples (uniform in the gear angle) */
    br_rev_sample *s;       /* (n) */
    double te_pp;           /* rad */
    double *tooth_pp;       /* (z2) peak-to-peak over the windows of each gear tooth, rad */
    double window[2];       /* the nominal transfer window of a mesh, pinion rad relative to M */
    double revs;            /* gear revolutions sampled */
    double h[3];            /* mesh-order harmonics 1..3, 0-to-peak, rad */
    double side_lo[BR_REV_SIDEBANDS], side_hi[BR_REV_SIDEBANDS]; /* first-order sidebands z2 -+ m per rev */
    int n_edge, n_extrap;   /* samples in edge contact; on an extrapolated flank zone (tca.h BR_EXTRAP_WARNING) */
    char err[240];          /* why the run was refused (return 2) */
} br_rev_result;

/* Returns 0, 2 (too many meshes or samples: checked before allocating, the numbers in r->err), or
   3 (no contact at some position). */
int br_revolution_run(const br_gearset *gs, const br_rev_opts *o, br_rev_result *r);
void br_revolution_free(br_rev_result *r);

#endif
