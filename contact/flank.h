/* A tooth flank as an R-Z grid (GEOMETRY.md §2.5): polar angle theta(s1, s2) at the nodes of a
   regular (s1, s2) grid of the member's axial-plane chart, a validity status per node, and a
   bicubic spline of theta for fast point + normal evaluation. Frame: the member frame S_k. */
#ifndef BR_CONTACT_FLANK_H
#define BR_CONTACT_FLANK_H

#include "contact/chart.h"
#include "contact/machine.h"
#include "util/spline.h"
#include "util/vec.h"

typedef struct br_flank {
    int member, side;        /* BR_PINION|BR_GEAR, BR_DRIVE|BR_COAST */
    br_chart chart;          /* the member's axial-plane chart */
    int n1, n2;              /* nodes lengthwise (s1) x profile (s2) */
    double *theta;           /* node polar angles (n1 x n2, s1-major: [i*n2 + j]), rad */
    double *par;             /* generator parameters (u, theta_t, psi) per node (n1 x n2 x 3), or NULL */
    unsigned char *status;   /* BR_NODE_* per node (n1 x n2) */
    br_bicubic sp;           /* spline of theta over [0,1]^2 */
    double nsign;            /* orientation that makes the spline normal point out of the material */
    int n_bad;               /* nodes whose status is not BR_NODE_OK */
} br_flank;

/* Allocate an n1 x n2 grid (n1, n2 >= 4; at most BR_FLANK_MAX_NODES nodes). Returns 0 or -1. */
#define BR_FLANK_MAX_NODES (4096 * 1024)
int br_flank_alloc(br_flank *f, int member, int side, const br_chart *chart, int n1, int n2,
                   int with_par);
void br_flank_free(br_flank *f);

/* s-coordinates of node (i, j) */
static inline double br_flank_s1(const br_flank *f, int i) { return (double)i / (f->n1 - 1); }
static inline double br_flank_s2(const br_flank *f, int j) { return (double)j / (f->n2 - 1); }

/* Node solver for marching: solve node (i, j) from the start value x (nx <= BR_MARCH_NX
   unknowns), store the node, put the solution into x and return its BR_NODE_* status. */
#define BR_MARCH_NX 4
typedef int (*br_node_solver)(void *ctx, int i, int j, double *x);

/* March over the grid from node (i0, j0): along the profile first, then column by column
   lengthwise, each node started from its neighbour's solution (§2.4). Nodes never reached keep
   their status. Returns 0, or -1 when the first node does not solve. */
int br_flank_march(br_flank *f, br_node_solver solve, void *ctx, int i0, int j0, double *x0, int nx);

/* Generate a flank with the cutter and machine of `g`, rotated by `phase` about the member axis.
   Marches from the mean node (§2.4). Returns 0, or -1 when the mean node does not solve. */
int br_flank_generate(br_flank *f, const br_generator *g, double phase);

/* Fill invalid nodes by linear extrapolation along the profile, build the spline, and orient the
   normal so that it agrees with `n_ref` (an outward normal) at node (i_ref, j_ref). Returns 0/-1. */
int br_flank_finish(br_flank *f, int i_ref, int j_ref, br_v3 n_ref);

/* Point and outward unit normal at (s1, s2) from the spline. Returns 1 when the nearest node is
   valid, 0 otherwise ("no surface"; r and n are still filled). */
int br_flank_eval(const br_flank *f, double s1, double s2, br_v3 *r, br_v3 *n);

/* Point only (no normal), and the spline polar angle only: the fast paths of the gap search. */
void br_flank_point(const br_flank *f, double s1, double s2, br_v3 *r);
double br_flank_theta_at(const br_flank *f, double R, double Z);

/* The same at axial-plane coordinates (R, Z). */
void br_flank_eval_rz(const br_flank *f, double R, double Z, br_v3 *r, br_v3 *n);

/* Is the node nearest (s1, s2) valid? Are all four corners of the cell holding (s1, s2) valid
   (0 outside [0, 1]^2 and for NaN)? */
int br_flank_node_valid(const br_flank *f, double s1, double s2);
int br_flank_cell_valid(const br_flank *f, double s1, double s2);

/* Spline polar angle at axial-plane (R, Z) and its gradient dtheta/dR, dtheta/dZ. */
double br_flank_theta_rz(const br_flank *f, double R, double Z, double *tR, double *tZ);

#endif
