/* ISO 23509 blank design (GEOMETRY.md §1.4) on the pitch cones of blank_hypoid.c: depths, taper,
   face and root cones, apexes, pinion face width, heel values, diameters, thicknesses. */
#include "scenes/blank.h"

#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "scenes/blank_internal.h"
#include "util/vec.h"


/* the message for a recorded domain failure */
static int dom_fail(const dom_err *de, const br_blank *b, char *err, int err_sz)
{
    return fail(err, err_sz, "blank design: asin argument %.6g out of [-1,1] in %s "
                "(eta = %.6g rad)", de->arg, de->what, b->eta);
}

/* every real input finite */
static int inputs_finite(const br_blank_input *in)
{
    const double v[] = {in->Sigma, in->E, in->de2, in->b2, in->b1, in->beta_D1, in->rc0,
                        in->alpha_dD, in->alpha_dC, in->f_alim, in->k_hap, in->k_hfp, in->x_hm1,
                        in->x_smn, in->j_mn, in->theta_a2_in, in->theta_f2_in};
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* inputs outside the domain of the design formulas */
static int check_input(const br_blank_input *in, char *err, int err_sz)
{
#define BAD(...) return fail(err, err_sz, "blank design: " __VA_ARGS__)
    const double h = 0.5 * BR_PI;
    if (!inputs_finite(in)) BAD("an input is not finite");
    if (in->z1 < 1 || in->z2 < in->z1) BAD("teeth %d / %d (need 1 <= z1 <= z2)", in->z1, in->z2);
    if (!(in->Sigma > 0.0 && in->Sigma < BR_PI))
        BAD("shaft angle %.6g deg outside (0, 180)", in->Sigma / BR_DEG);
    if (!(in->E >= 0.0)) BAD("offset E = %.6g < 0", in->E);
    if (in->method != BR_METHOD_SPIRAL && in->method != BR_METHOD_HYPOID)
        BAD("unknown method %d", in->method);
    if (in->method == BR_METHOD_SPIRAL && in->E > 0.0)
        BAD("method 0 (spiral bevel) needs E = 0, got E = %.6g", in->E);
    if (!(in->de2 > 0.0 && in->b2 > 0.0 && in->b2 < in->de2))
        BAD("d_e2 = %.6g, b2 = %.6g (need 0 < b2 < d_e2)", in->de2, in->b2);
    if (in->have_b1 && !(in->b1 > 0.0)) BAD("pinion face width b1 = %.6g <= 0", in->b1);
    if (!(in->rc0 > 0.0)) BAD("cutter radius r_c0 = %.6g <= 0", in->rc0);
    if (!(fabs(in->beta_D1) < h))
        BAD("spiral angle %.6g deg outside (-90, 90)", in->beta_D1 / BR_DEG);
    if (!(in->alpha_dD > 0.0 && in->alpha_dD < h && in->alpha_dC > 0.0 && in->alpha_dC < h))
        BAD("pressure angles %.6g / %.6g deg outside (0, 90)", in->alpha_dD / BR_DEG,
            in->alpha_dC / BR_DEG);
    if (!in->have_angles && (in->taper < BR_TAPER_STANDARD || in->taper > BR_TAPER_TRL))
        BAD("neither a taper rule nor the gear angles given (taper %d)", in->taper);
    return 0;
#undef BAD
}

/* §1.4 basic data: mean diameters, offset angles, module, pressure angles, gear cone distances */
static void basic_data(const br_blank_input *in, br_blank *b, dom_err *de)
{
    b->dm1 = 2.0 * b->Rm1 * sin(b->delta1);
    b->dm2 = 2.0 * b->Rm2 * sin(b->delta2);
    double s = b->dm2 + b->dm1 * cos(b->delta2) / cos(b->delta1);
    b->zeta_m = asin_chk(2.0 * in->E / s, "zeta_m", de);
    b->zeta_mp = asin_chk(sin(b->zeta_m) * sin(in->Sigma) / cos(b->delta1), "zeta_mp", de);
    b->a_p = b->Rm2 * sin(b->zeta_mp);
    b->m_mn = 2.0 * b->Rm2 * sin(b->delta2) * cos(b->beta_m2) / in->z2;
    b->alpha_nD = in->alpha_dD + in->f_alim * b->alpha_lim;
    b->alpha_nC = in->alpha_dC - in->f_alim * b->alpha_lim;
    b->alpha_n = 0.5 * (b->alpha_nD + b->alpha_nC);
    b->b2 = in->b2;
    b->Re2 = b->Rm2 + b->c_be2 * in->b2;
    b->Ri2 = b->Re2 - in->b2;
    b->be2 = b->Re2 - b->Rm2;
    b->bi2 = b->Rm2 - b->Ri2;
    b->m_et2 = 2.0 * b->Re2 * sin(b->delta2) / in->z2;
}

/* crossing point -> calculation point and pitch apexes along both axes (§1.4) */
static void pitch_apexes(const br_blank_input *in, br_blank *b)
{
    double dS = in->Sigma - 0.5 * BR_PI;
    double s = b->dm2 + b->dm1 * cos(b->delta2) / cos(b->delta1);
    b->tzm2 = b->dm1 * sin(b->delta2) / (2.0 * cos(b->delta1)) - 0.5 * cos(b->zeta_m) * tan(dS) * s;
    b->tzm1 = 0.5 * b->dm2 * cos(b->zeta_m) * cos(dS) - b->tzm2 * sin(dS);
    b->tz1 = b->Rm1 * cos(b->delta1) - b->tzm1;
    b->tz2 = b->Rm2 * cos(b->delta2) - b->tzm2;
}

/* mean working depth, addenda, dedenda and clearance */
static void depths(const br_blank_input *in, br_blank *b)
{
    double m = b->m_mn;
    b->h_mw = 2.0 * m * in->k_hap;
    b->ham2 = m * (in->k_hap - in->x_hm1);
    b->hfm2 = m * (in->k_hfp + in->x_hm1);
    b->ham1 = m * (in->k_hap + in->x_hm1);
    b->hfm1 = m * (in->k_hfp - in->x_hm1);
    b->c = m * (in->k_hfp - in->k_hap);
}

/* sum of dedendum angles, standard depth taper */
static double sum_theta_standard(const br_blank *b)
{
    return atan(b->hfm1 / b->Rm2) + atan(b->hfm2 / b->Rm2);
}

/* sum of dedendum angles, constant slot width (duplex). d(normal pitch)/dR at R_m2, divided by
   2 tan alpha_n, with the face-milled spiral angle beta(R): ISO 23509's 90 deg factor, i.e. pi/2.
   GEOMETRY.md §1.4 writes pi: twice the slot-width slope (tests/test_blank.c proves this one). */
static double sum_theta_duplex(const br_blank *b)
{
    return 0.5 * BR_PI * b->m_et2 / (b->Re2 * tan(b->alpha_n) * cos(b->beta_m2)) *
           (1.0 - b->Rm2 * sin(b->beta_m2) / b->rc0);
}

/* gear addendum / dedendum angles: imposed or from the taper rule */
static void taper_angles(const br_blank_input *in, br_blank *b)
{
    double S;
    if (in->have_angles) {
        b->theta_a2 = in->theta_a2_in;
        b->theta_f2 = in->theta_f2_in;
        return;
    }
    switch (in->taper) {
    case BR_TAPER_STANDARD:
        b->theta_a2 = atan(b->hfm1 / b->Rm2);
        b->theta_f2 = sum_theta_standard(b) - b->theta_a2;
        return;
    case BR_TAPER_UNIFORM:
        b->theta_a2 = b->theta_f2 = 0.0;
        return;
    case BR_TAPER_DUPLEX: S = sum_theta_duplex(b); break;
    default: S = fmin(sum_theta_standard(b), sum_theta_duplex(b)); break; /* TRL */
    }
    b->theta_a2 = S * b->ham2 / b->h_mw;
    b->theta_f2 = S - b->theta_a2;
}

/* gear face/root angles and the pinion's, parallel to them with clearance c (§1.4) */
static void cone_angles(const br_blank_input *in, br_blank *b, dom_err *de)
{
    double dS = in->Sigma - 0.5 * BR_PI, E = in->E;
    b->delta_a2 = b->delta2 + b->theta_a2;
    b->delta_f2 = b->delta2 - b->theta_f2;
    double qR = b->Rm2 * cos(b->theta_f2) - b->tz2 * cos(b->delta_f2);
    double qO = b->Rm2 * cos(b->theta_a2) - b->tz2 * cos(b->delta_a2);
    b->phi_R = atan(E * tan(dS) * cos(b->delta_f2) / qR);
    b->phi_O = atan(E * tan(dS) * cos(b->delta_a2) / qO);
    b->zeta_R = asin_chk(E * cos(b->phi_R) * sin(b->delta_f2) / qR, "zeta_R", de) - b->phi_R;
    b->zeta_O = asin_chk(E * cos(b->phi_O) * sin(b->delta_a2) / qO, "zeta_O", de) - b->phi_O;
    b->delta_a1 = asin_chk(sin(dS) * sin(b->delta_f2) + cos(dS) * cos(b->delta_f2) * cos(b->zeta_R),
                           "delta_a1", de);
    b->delta_f1 = asin_chk(sin(dS) * sin(b->delta_a2) + cos(dS) * cos(b->delta_a2) * cos(b->zeta_O),
                           "delta_f1", de);
    b->theta_a1 = b->delta_a1 - b->delta1;
    b->theta_f1 = b->delta1 - b->delta_f1;
}

/* face and root apexes beyond the crossing points */
static void face_root_apexes(const br_blank_input *in, br_blank *b)
{
    double E = in->E;
    b->tzF2 = b->tz2 - (b->Rm2 * sin(b->theta_a2) - b->ham2 * cos(b->theta_a2)) / sin(b->delta_a2);
    b->tzR2 = b->tz2 + (b->Rm2 * sin(b->theta_f2) - b->hfm2 * cos(b->theta_f2)) / sin(b->delta_f2);
    b->tzF1 = (E * sin(b->zeta_R) * cos(b->delta_f2) - b->tzR2 * sin(b->delta_f2) - b->c) /
              sin(b->delta_a1);
    b->tzR1 = (E * sin(b->zeta_O) * cos(b->delta_a2) - b->tzF2 * sin(b->delta_a2) - b->c) /
              sin(b->delta_f1);
}

/* pinion face width heel / toe parts from the calculation point, method 1 */
static void pinion_width_hypoid(const br_blank_input *in, br_blank *b)
{
    double u = b->u, d1 = b->delta1, d2 = b->delta2, zp = b->zeta_mp;
    double lam = atan(sin(zp) * cos(d2) / (u * cos(d1) + cos(d2) * cos(zp)));
    double bp = in->b2 * cos(lam) / cos(zp - lam);
    double dbx = b->h_mw * sin(b->zeta_R) * (1.0 - 1.0 / u);
    double k = cos(b->delta_a1) / cos(b->theta_a1), hs = (b->hfm2 - b->c) * sin(d1);
    double gxe = b->c_be2 * bp * k + dbx - hs, gxi = (1.0 - b->c_be2) * bp * k + dbx + hs;
    b->be1 = (gxe + b->ham1 * sin(d1)) / k;
    b->bi1 = (gxi - b->ham1 * sin(d1)) / (cos(d1) - tan(b->theta_a1) * sin(d1));
}

/* pinion face width: computed (method 1 / method 0), or the given b1 split in the same ratio */
static void pinion_face_width(const br_blank_input *in, br_blank *b)
{
    if (b->eta > 0.0) {
        pinion_width_hypoid(in, b);
    } else {
        b->be1 = b->c_be2 * in->b2;
        b->bi1 = in->b2 - b->be1;
    }
    if (in->have_b1) {
        double f = b->be1 / (b->be1 + b->bi1);
        b->be1 = f * in->b1;
        b->bi1 = in->b1 - b->be1;
    }
    b->b1 = b->be1 + b->bi1;
    b->Re1 = b->Rm1 + b->be1;
    b->Ri1 = b->Rm1 - b->bi1;
}

/* heel addenda / dedenda, pitch and outside diameters, crown to crossing point */
static void heel_values(br_blank *b)
{
    b->hae1 = b->ham1 + b->be1 * tan(b->theta_a1);
    b->hfe1 = b->hfm1 + b->be1 * tan(b->theta_f1);
    b->hae2 = b->ham2 + b->be2 * tan(b->theta_a2);
    b->hfe2 = b->hfm2 + b->be2 * tan(b->theta_f2);
    b->de1 = 2.0 * b->Re1 * sin(b->delta1);
    b->de2 = 2.0 * b->Re2 * sin(b->delta2);
    b->dae1 = b->de1 + 2.0 * b->hae1 * cos(b->delta1);
    b->dae2 = b->de2 + 2.0 * b->hae2 * cos(b->delta2);
    b->txo1 = b->tzm1 + b->be1 * cos(b->delta1) - b->hae1 * sin(b->delta1);
    b->txo2 = b->tzm2 + b->be2 * cos(b->delta2) - b->hae2 * sin(b->delta2);
}

/* outer spiral angle of the face-milled gear (circle of radius rc0 through the mean point) */
static void outer_spiral(br_blank *b, dom_err *de)
{
    double R = b->Rm2, Re = b->Re2, r = b->rc0;
    double s = (2.0 * R * r * sin(b->beta_m2) - R * R + Re * Re) / (2.0 * Re * r);
    b->beta_e2 = asin_chk(s, "beta_e2 (cutter radius too small for the face width)", de);
}

/* mean normal thicknesses (ISO 23509 thickness clause with the mean normal backlash j_mn):
   each member thinned by j_mn / (2 cos alpha_n), x_smn entering as 2 m_mn x_smn */
static void thickness(const br_blank_input *in, br_blank *b)
{
    double m = b->m_mn, x = in->x_smn + in->x_hm1 * tan(b->alpha_n);
    double dj = in->j_mn / (2.0 * cos(b->alpha_n));
    b->j_mn = in->j_mn;
    b->smn1 = m * (0.5 * BR_PI + 2.0 * x) - dj;
    b->smn2 = m * (0.5 * BR_PI - 2.0 * x) - dj;
    b->wmn2 = BR_PI * m - b->smn2;
}

#define BF(f) {#f, offsetof(br_blank, f)}
/* every br_blank field, for the finiteness check */
static const struct { const char *name; size_t off; } blank_fields[] = {
    BF(u), BF(delta1), BF(delta2), BF(eta), BF(zeta_m), BF(zeta_mp), BF(beta_m1), BF(beta_m2),
    BF(Rm1), BF(Rm2), BF(Re1), BF(Re2), BF(Ri1), BF(Ri2), BF(r_mpt1), BF(r_mpt2), BF(c_be2),
    BF(m_mn), BF(m_et2), BF(alpha_lim), BF(alpha_nD), BF(alpha_nC), BF(alpha_n), BF(rho_lim),
    BF(tzm1), BF(tzm2), BF(tz1), BF(tz2), BF(tzF1), BF(tzF2), BF(tzR1), BF(tzR2), BF(h_mw),
    BF(ham1), BF(hfm1), BF(ham2), BF(hfm2), BF(c), BF(theta_a1), BF(theta_f1), BF(theta_a2),
    BF(theta_f2), BF(delta_a1), BF(delta_f1), BF(delta_a2), BF(delta_f2), BF(b1), BF(b2), BF(be1),
    BF(bi1), BF(be2), BF(bi2), BF(hae1), BF(hfe1), BF(hae2), BF(hfe2), BF(de1), BF(de2), BF(dae1),
    BF(dae2), BF(dm1), BF(dm2), BF(txo1), BF(txo2), BF(smn1), BF(smn2), BF(wmn2), BF(j_mn), BF(rc0),
    BF(eps1), BF(epsp1), BF(a_p), BF(phi_R), BF(phi_O), BF(zeta_R), BF(zeta_O), BF(beta_e2),
};
#undef BF

/* value of blank field i */
static double field(const br_blank *b, size_t i)
{
    double v;
    memcpy(&v, (const char *)b + blank_fields[i].off, sizeof v);
    return v;
}

/* the finished blank: finite, positive widths, cone distances and depths (mean, heel, toe) */
static int check_finished(const br_blank *b, char *err, int err_sz)
{
    for (size_t i = 0; i < sizeof blank_fields / sizeof blank_fields[0]; i++)
        if (!isfinite(field(b, i)))
            return fail(err, err_sz, "blank design: %s = %g is not finite", blank_fields[i].name,
                        field(b, i));
    const struct { const char *name; double v; } pos[] = {
        {"b1", b->b1}, {"b2", b->b2}, {"b_e1", b->be1}, {"b_i1", b->bi1}, {"b_e2", b->be2},
        {"b_i2", b->bi2}, {"R_i1", b->Ri1}, {"R_i2", b->Ri2}, {"m_mn", b->m_mn}, {"h_mw", b->h_mw},
        {"h_am1", b->ham1}, {"h_fm1", b->hfm1}, {"h_am2", b->ham2}, {"h_fm2", b->hfm2},
        {"h_ae1", b->hae1}, {"h_fe1", b->hfe1}, {"h_ae2", b->hae2}, {"h_fe2", b->hfe2},
        {"h_ai1 (toe)", b->ham1 - b->bi1 * tan(b->theta_a1)},
        {"h_fi1 (toe)", b->hfm1 - b->bi1 * tan(b->theta_f1)},
        {"h_ai2 (toe)", b->ham2 - b->bi2 * tan(b->theta_a2)},
        {"h_fi2 (toe)", b->hfm2 - b->bi2 * tan(b->theta_f2)},
        {"s_mn1", b->smn1}, {"s_mn2", b->smn2},
    };
    for (size_t i = 0; i < sizeof pos / sizeof pos[0]; i++)
        if (!(pos[i].v > 0.0))
            return fail(err, err_sz, "blank design: %s = %.6g is not positive", pos[i].name,
                        pos[i].v);
    if (!(b->c >= 0.0))
        return fail(err, err_sz, "blank design: clearance c = %.6g < 0 (k_hfp < k_hap)", b->c);
    return 0;
}

/* everything after the pitch cones (§1.4) */
static int dimensions(const br_blank_input *in, br_blank *b, char *err, int err_sz)
{
    dom_err de = {0, 0};
    basic_data(in, b, &de);
    if (de.what) return dom_fail(&de, b, err, err_sz);
    pitch_apexes(in, b);
    depths(in, b);
    taper_angles(in, b);
    cone_angles(in, b, &de);
    if (de.what) return dom_fail(&de, b, err, err_sz);
    face_root_apexes(in, b);
    pinion_face_width(in, b);
    heel_values(b);
    outer_spiral(b, &de);
    if (de.what) return dom_fail(&de, b, err, err_sz);
    thickness(in, b);
    return check_finished(b, err, err_sz);
}

int br_blank_design(const br_blank_input *in, br_blank *out, char *err, int err_sz)
{
    memset(out, 0, sizeof *out);
    if (err && err_sz > 0) err[0] = '\0';
    int rc = check_input(in, err, err_sz);
    if (!rc) rc = br_blank_pitch_cone(in, out, err, err_sz);
    if (!rc) rc = dimensions(in, out, err, err_sz);
    if (rc) memset(out, 0, sizeof *out);
    return rc;
}

double br_blank_default_cutter_radius(const br_blank_input *in)
{
    /* Rule: r_c0 ~ 0.8 R_m2 (a cutter somewhat smaller than the mean cone distance, the usual
       Gleason proportion), R_m2 ~ d_e2 / (2 sin delta) - b2/2 with delta the method-1 start value
       delta_int2 (hypoid) or the spiral-bevel delta2; then the nearest standard Gleason cutter
       radius (1.75 2.5 3 3.75 4.5 5 6 7.5 9 in), the smaller one on a tie; outside
       [1.75 / 1.25, 9 x 1.25] in, 0.8 R_m2 itself.
       Seed 000 (d_e2 294.996, b2 48.76): R_m2 ~ 127.5, 0.8 R_m2 = 102.0 -> 95.25 mm (3.75 in).
       Takeda (d_e2 96, b2 24, E 5): R_m2 ~ 54.2, 0.8 R_m2 = 43.4 -> 44.45 mm (1.75 in). */
    static const double inch[] = {1.75, 2.5, 3.0, 3.75, 4.5, 5.0, 6.0, 7.5, 9.0};
    if (in->z1 < 1 || in->z2 < 1 || !(in->de2 > 0.0) || !(in->b2 > 0.0)) return 0.0;
    double u = (double)in->z2 / in->z1, dS = in->Sigma - 0.5 * BR_PI, q = 1.0 - u * sin(dS);
    double delta = in->Sigma - atan2(sin(in->Sigma), cos(in->Sigma) + u);
    if (in->method == BR_METHOD_HYPOID && in->E > 0.0 && q > 0.0)
        delta = atan(u * cos(dS) / (1.2 * q));
    double target = 0.8 * (in->de2 / (2.0 * sin(delta)) - 0.5 * in->b2), best = 0.0;
    if (!(target > 0.0) || !isfinite(target)) return 0.0;
    /* beyond the standard sizes (a 2 mm or a 5 m gear) the nearest one is no proportion at all:
       the rule's own value */
    if (target < 25.4 * inch[0] / 1.25 || target > 25.4 * inch[8] * 1.25) return target;
    for (size_t i = 0; i < sizeof inch / sizeof inch[0]; i++) {
        double r = 25.4 * inch[i];
        if (best == 0.0 || fabs(r - target) < fabs(best - target)) best = r;
    }
    return best;
}

double br_blank_mean_normal_backlash(int kind, double value, const br_blank *b)
{
    double k = b->Rm2 * cos(b->beta_m2) / b->Re2;
    if (kind == BR_BACKLASH_TRANSVERSE) return value * k * cos(b->alpha_n);
    if (kind == BR_BACKLASH_NORMAL) return value * k / cos(b->beta_e2);
    return 0.0;
}
