/* Conjugate pinion by the 4-equation node solve (GEOMETRY.md §3.6 step 1) and ease-off. */
#include "contact/conjugate.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "scenes/spec.h"
#include "util/solve.h"
#include "util/mem.h"

typedef struct cj_ctx {
    const br_generator *gg; const br_assembly *a; const br_mesh_point *mp;
    double R, Z;
} cj_ctx;

/* gear point at generator parameters y[0..2], turned to gear angle y[3]; pinion-frame image */
static void cj_points(const cj_ctx *c, const double *y, br_v3 *rh, br_v3 *nh, br_v3 *r1, br_v3 *n1)
{
    br_v3 r2, n2;
    br_gen_work(c->gg, y[0], y[1], y[2], &r2, &n2);
    br_pose pg = br_pose_gear(c->a, NULL, c->mp->sigma2 * y[3]);
    *rh = br_pose_point(&pg, r2);
    *nh = br_pose_dir(&pg, n2);
    double phi1 = (y[3] - c->mp->phi20) / c->a->m21;
    br_pose pp = br_pose_pinion(c->a, NULL, c->mp->sigma1 * phi1);
    *r1 = br_pose_point_inv(&pp, *rh);
    *n1 = v3_neg(br_pose_dir_inv(&pp, *nh));
}

static int cj_resid(const double *y, double *f, void *user)
{
    const cj_ctx *c = user;
    br_v3 rh, nh, r1, n1;
    cj_points(c, y, &rh, &nh, &r1, &n1);
    f[0] = c->gg->m.formate ? y[2] : br_gen_mesh(c->gg, y[0], y[1], y[2]);
    f[1] = v3_dot(nh, br_mesh_v12(c->a, c->mp->sigma1, c->mp->sigma2, rh));
    f[2] = hypot(r1.x, r1.y) - c->R;
    f[3] = r1.z - c->Z;
    return 0;
}

int br_conjugate_point(const br_generator *gg, const br_assembly *a, const br_mesh_point *mp,
                       double R, double Z, double y[4], br_v3 *r1, br_v3 *n1)
{
    static const double fd[4] = {1e-6, 1e-8, 1e-7, 1e-8}, lim[4] = {5.0, 0.2, 0.2, 0.05};
    br_newton_opts o = {.max_iter = 40, .ftol = 1e-13, .xtol = 1e-13, .accept = 1e-9,
                        .fd_step = fd, .max_step = lim};
    cj_ctx c = {gg, a, mp, R, Z};
    br_newton_result res = br_newton(4, y, cj_resid, &c, &o);
    if (!res.converged || !(fabs(y[2]) < 1.5)) return BR_NODE_NOCONV;
    br_v3 rh, nh, p, n;
    cj_points(&c, y, &rh, &nh, &p, &n);
    if (r1) *r1 = p;
    if (n1) *n1 = n;
    return BR_NODE_OK;
}

typedef struct cj_grid {
    br_flank *pin; const br_generator *gg; const br_chart *gchart;
    const br_assembly *a; const br_mesh_point *mp;
    double *lever;          /* R (n1 . e_theta) per node: normal distance -> polar angle */
    unsigned char *outside; /* gear image outside the gear's active flank */
} cj_grid;

static int cj_node(void *user, int i, int j, double *x)
{
    cj_grid *g = user;
    br_flank *f = g->pin;
    double R, Z, y[4];
    memcpy(y, x, sizeof y);
    br_chart_s_to_rz(&f->chart, br_flank_s1(f, i), br_flank_s2(f, j), &R, &Z);
    br_v3 r1, n1;
    int k = i * f->n2 + j;
    int st = br_conjugate_point(g->gg, g->a, g->mp, R, Z, y, &r1, &n1);
    f->status[k] = (unsigned char)st;
    if (st != BR_NODE_OK) return st;
    double th = atan2(r1.y, r1.x);
    f->theta[k] = th;
    g->lever[k] = R * (-sin(th) * n1.x + cos(th) * n1.y);
    br_v3 r2, n2;
    br_gen_work(g->gg, y[0], y[1], y[2], &r2, &n2);
    double gs1, gs2, eps = 1e-9;
    br_chart_rz_to_s(g->gchart, hypot(r2.x, r2.y), r2.z, &gs1, &gs2);
    g->outside[k] = gs1 < -eps || gs1 > 1 + eps || gs2 < -eps || gs2 > 1 + eps || y[0] < 0;
    if (f->par) memcpy(f->par + 3 * k, y, 3 * sizeof(double));
    memcpy(x, y, sizeof y);
    return st;
}

/* eased point at node (R, Z): find the conjugate point p whose offset p - e(p) n(p) has axial
   coordinates (R, Z) (fixed point; the correction is of order e times the curvature) */
static double eased_theta(const br_flank *f, const br_easeoff *eo, double R, double Z)
{
    double Rp = R, Zp = Z, s1, s2;
    br_v3 p, n, q = v3(0, 0, 0);
    for (int it = 0; it < 6; it++) {
        br_flank_eval_rz(f, Rp, Zp, &p, &n);
        br_chart_rz_to_s(&f->chart, Rp, Zp, &s1, &s2);
        q = v3_axpy(-br_easeoff_um(eo, s1, s2) * 1e-3, n, p);
        double dR = R - hypot(q.x, q.y), dZ = Z - q.z;
        Rp += dR;
        Zp += dZ;
        if (fabs(dR) + fabs(dZ) < 1e-13) break;
    }
    return atan2(q.y, q.x);
}

/* remove the ease-off along the conjugate flank's outward normal (spline of the conjugate) */
static int apply_easeoff(br_flank *f, const br_easeoff *eo, int i0, int j0, br_v3 n_ref)
{
    size_t nn = (size_t)f->n1 * f->n2;
    double *th = br_malloc(nn, sizeof(double), "the conjugate flank");
    if (br_flank_finish(f, i0, j0, n_ref)) { free(th); return -1; }
    for (int i = 0; i < f->n1; i++)
        for (int j = 0; j < f->n2; j++) {
            int k = i * f->n2 + j;
            double R, Z;
            br_chart_s_to_rz(&f->chart, br_flank_s1(f, i), br_flank_s2(f, j), &R, &Z);
            th[k] = f->status[k] == BR_NODE_OK ? eased_theta(f, eo, R, Z) : f->theta[k];
        }
    memcpy(f->theta, th, nn * sizeof(double));
    free(th);
    return 0;
}

int br_conjugate_pinion(br_flank *pin, const br_generator *gg, const br_chart *gchart,
                        const br_assembly *a, const br_mesh_point *mp, const double xM2[3],
                        const br_easeoff *eo, int *n_outside)
{
    size_t nn = (size_t)pin->n1 * pin->n2;
    cj_grid g = {pin, gg, gchart, a, mp, br_malloc(nn, sizeof(double), "the conjugate levers"), br_calloc(nn, 1, "the conjugate grid")};
    for (size_t k = 0; k < nn; k++) pin->status[k] = BR_NODE_NOCONV;
    double s1, s2, x[4] = {xM2[0], xM2[1], xM2[2], mp->phi20};
    br_chart_rz_to_s(&pin->chart, hypot(mp->M1.x, mp->M1.y), mp->M1.z, &s1, &s2);
    int i0 = (int)lround(fmin(fmax(s1, 0), 1) * (pin->n1 - 1));
    int j0 = (int)lround(fmin(fmax(s2, 0), 1) * (pin->n2 - 1));
    int rc = br_flank_march(pin, cj_node, &g, i0, j0, x, 4);
    int ki = i0 * pin->n2 + j0;
    br_v3 n_ref = v3(-sin(pin->theta[ki]), cos(pin->theta[ki]), 0);
    if (g.lever[ki] < 0) n_ref = v3_neg(n_ref);
    if (rc == 0 && eo) rc = apply_easeoff(pin, eo, i0, j0, n_ref);
    if (n_outside) {
        *n_outside = 0;
        for (size_t k = 0; k < nn; k++) *n_outside += pin->status[k] == BR_NODE_OK && g.outside[k];
    }
    if (rc == 0) rc = br_flank_finish(pin, i0, j0, n_ref);
    free(g.lever);
    free(g.outside);
    return rc;
}
