/* bevelrig design: the blank (ISO 23509 names) and the machine settings of all four flanks. */
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "util/vec.h"
#include "util/mem.h"

enum { U_NONE, U_MM, U_DEG };
typedef struct blank_key { const char *key; size_t off; int unit; const char *what; } blank_key;
#define BK(k, f, u, w) {k, offsetof(br_blank, f), u, w}

static const blank_key BLANK_KEYS[] = {
    BK("u", u, U_NONE, "ratio z2/z1"),
    BK("delta1", delta1, U_DEG, "pinion pitch angle"),
    BK("delta2", delta2, U_DEG, "gear pitch angle"),
    BK("eta", eta, U_DEG, "wheel offset angle in the pinion axial plane"),
    BK("zeta_m", zeta_m, U_DEG, "pinion offset angle in the axial plane"),
    BK("zeta_mp", zeta_mp, U_DEG, "pinion offset angle in the pitch plane"),
    BK("beta_m1", beta_m1, U_DEG, "pinion mean spiral angle"),
    BK("beta_m2", beta_m2, U_DEG, "gear mean spiral angle"),
    BK("Rm1", Rm1, U_MM, "pinion mean cone distance"),
    BK("Rm2", Rm2, U_MM, "gear mean cone distance"),
    BK("Re1", Re1, U_MM, "pinion outer cone distance"),
    BK("Re2", Re2, U_MM, "gear outer cone distance"),
    BK("Ri1", Ri1, U_MM, "pinion inner cone distance"),
    BK("Ri2", Ri2, U_MM, "gear inner cone distance"),
    BK("rmpt1", r_mpt1, U_MM, "pinion mean pitch radius"),
    BK("rmpt2", r_mpt2, U_MM, "gear mean pitch radius"),
    BK("c_be2", c_be2, U_NONE, "face width factor"),
    BK("m_mn", m_mn, U_MM, "mean normal module"),
    BK("m_et2", m_et2, U_MM, "outer transverse module"),
    BK("alpha_lim", alpha_lim, U_DEG, "limit pressure angle"),
    BK("alpha_nD", alpha_nD, U_DEG, "generated pressure angle, drive"),
    BK("alpha_nC", alpha_nC, U_DEG, "generated pressure angle, coast"),
    BK("rho_lim", rho_lim, U_MM, "limit curvature radius"),
    BK("tz1", tz1, U_MM, "pinion pitch apex beyond crossing point"),
    BK("tz2", tz2, U_MM, "gear pitch apex beyond crossing point"),
    BK("tzF1", tzF1, U_MM, "pinion face apex beyond crossing point"),
    BK("tzF2", tzF2, U_MM, "gear face apex beyond crossing point"),
    BK("tzR1", tzR1, U_MM, "pinion root apex beyond crossing point"),
    BK("tzR2", tzR2, U_MM, "gear root apex beyond crossing point"),
    BK("h_mw", h_mw, U_MM, "mean working depth"),
    BK("ham1", ham1, U_MM, "pinion mean addendum"),
    BK("hfm1", hfm1, U_MM, "pinion mean dedendum"),
    BK("ham2", ham2, U_MM, "gear mean addendum"),
    BK("hfm2", hfm2, U_MM, "gear mean dedendum"),
    BK("c", c, U_MM, "clearance"),
    BK("theta_a1", theta_a1, U_DEG, "pinion addendum angle"),
    BK("theta_f1", theta_f1, U_DEG, "pinion dedendum angle"),
    BK("theta_a2", theta_a2, U_DEG, "gear addendum angle"),
    BK("theta_f2", theta_f2, U_DEG, "gear dedendum angle"),
    BK("delta_a1", delta_a1, U_DEG, "pinion face angle"),
    BK("delta_f1", delta_f1, U_DEG, "pinion root angle"),
    BK("delta_a2", delta_a2, U_DEG, "gear face angle"),
    BK("delta_f2", delta_f2, U_DEG, "gear root angle"),
    BK("b1", b1, U_MM, "pinion face width"),
    BK("b2", b2, U_MM, "gear face width"),
    BK("be1", be1, U_MM, "pinion face width, mean point to heel"),
    BK("bi1", bi1, U_MM, "pinion face width, mean point to toe"),
    BK("hae1", hae1, U_MM, "pinion outer addendum"),
    BK("hae2", hae2, U_MM, "gear outer addendum"),
    BK("hfe1", hfe1, U_MM, "pinion outer dedendum"),
    BK("hfe2", hfe2, U_MM, "gear outer dedendum"),
    BK("de1", de1, U_MM, "pinion outer pitch diameter"),
    BK("de2", de2, U_MM, "gear outer pitch diameter"),
    BK("dae1", dae1, U_MM, "pinion outside diameter"),
    BK("dae2", dae2, U_MM, "gear outside diameter"),
    BK("txo1", txo1, U_MM, "pinion crown to crossing point"),
    BK("txo2", txo2, U_MM, "gear crown to crossing point"),
    BK("j_mn", j_mn, U_MM, "mean normal backlash"),
    BK("rc0", rc0, U_MM, "cutter mean radius"),
    BK("s_mn1_approx", smn1, U_MM, "pinion mean normal thickness (simplified, GEOMETRY.md 1.4)"),
    BK("s_mn2_approx", smn2, U_MM, "gear mean normal thickness (simplified)"),
};
#define N_BLANK_KEYS (sizeof BLANK_KEYS / sizeof BLANK_KEYS[0])

static double blank_value(const br_blank *b, const blank_key *k)
{
    double v = *(const double *)((const char *)b + k->off);
    return k->unit == U_DEG ? v / BR_DEG : v;
}

/* the settings keys of one flank, in scene units, as (name, value) pairs; formate last */
#define N_SET_KEYS 14
static void settings_values(const br_machine *m, const char **names, double *vals)
{
    static const char *nm[N_SET_KEYS] = {
        "blade_point_radius_mm", "blade_angle_deg", "edge_radius_mm", "radial_setting_mm",
        "cradle_angle_deg", "swivel_deg", "tilt_deg", "machine_root_angle_deg", "blank_offset_mm",
        "sliding_base_mm", "work_crossing_point_mm", "ratio_of_roll", "modified_roll_c2",
        "modified_roll_c3"};
    double v[N_SET_KEYS] = {m->Rp, m->alpha / BR_DEG, m->edge_radius, m->Sr, m->q / BR_DEG,
                            m->j / BR_DEG, m->i / BR_DEG, m->gamma_m / BR_DEG, m->Em, m->XB, m->XG,
                            m->Ra, m->C2, m->C3};
    memcpy(names, nm, sizeof nm);
    memcpy(vals, v, sizeof v);
}

static const char *SECTION[2][2] = {{"pinion.drive", "pinion.coast"}, {"gear.drive", "gear.coast"}};

static void print_text(const br_design *d, const char *scene)
{
    static const char *unit[] = {"", "mm", "deg"};
    printf("# bevelrig %s: blank design of %s (ISO 23509 method %d, %s)\n", BEVELRIG_VERSION, scene,
           d->in.method, d->in.method ? "face-milled hypoid" : "spiral bevel");
    for (size_t i = 0; i < N_BLANK_KEYS; i++)
        printf("%-14s %14.6f %-4s %s\n", BLANK_KEYS[i].key, blank_value(&d->blank, &BLANK_KEYS[i]),
               unit[BLANK_KEYS[i].unit], BLANK_KEYS[i].what);
    printf("\n# machine settings (GEOMETRY.md 2.1-2.2 signs; paste into a scene to make them explicit)\n");
    for (int m = 1; m >= 0; m--)
        for (int s = 0; s < 2; s++) {
            const char *names[N_SET_KEYS];
            double v[N_SET_KEYS];
            settings_values(&d->mach[m][s], names, v);
            if (m == BR_PINION && !d->pinion_generated[s])
                printf("# the %s pinion is the conjugate of the gear with the designed ease-off; these are\n"
                       "# the basic settings (GEOMETRY.md 2.7): pasting them makes a generated pinion\n",
                       s == BR_DRIVE ? "drive" : "coast");
            printf("[%s]\n", SECTION[m][s]);
            for (int k = 0; k < N_SET_KEYS; k++) {
                unsigned bit = 1u << k; /* BR_SET_* bits follow the key order */
                printf("%s = %.10g%s\n", names[k], v[k], (d->given[m][s] & bit) ? "" : "   ; computed");
            }
            printf("formate = %s\n\n", d->mach[m][s].formate ? "true" : "false");
        }
    printf("# ease-off (um): profile_crowning_um = %g, lengthwise_crowning_um = %g, bias_um = %g%s\n",
           d->easeoff_um[0], d->easeoff_um[1], d->easeoff_um[2], d->easeoff_default ? " (default rule)" : "");
}

static char *design_json(const br_design *d)
{
    cJSON *root = cJSON_CreateObject(), *blank = cJSON_AddObjectToObject(root, "blank");
    cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
    cJSON_AddNumberToObject(root, "method", d->in.method);
    for (size_t i = 0; i < N_BLANK_KEYS; i++)
        cJSON_AddNumberToObject(blank, BLANK_KEYS[i].key, blank_value(&d->blank, &BLANK_KEYS[i]));
    cJSON *set = cJSON_AddObjectToObject(root, "settings");
    for (int m = 1; m >= 0; m--)
        for (int s = 0; s < 2; s++) {
            cJSON *o = cJSON_AddObjectToObject(set, SECTION[m][s]);
            const char *names[N_SET_KEYS];
            double v[N_SET_KEYS];
            settings_values(&d->mach[m][s], names, v);
            for (int k = 0; k < N_SET_KEYS; k++) cJSON_AddNumberToObject(o, names[k], v[k]);
            cJSON_AddBoolToObject(o, "formate", d->mach[m][s].formate);
        }
    cJSON *pm = cJSON_AddObjectToObject(root, "pinion_model");
    for (int s = 0; s < 2; s++)
        cJSON_AddStringToObject(pm, s ? "coast" : "drive", d->pinion_generated[s] ? "generated" : "conjugate_easeoff");
    cJSON *eo = cJSON_AddObjectToObject(root, "easeoff");
    cJSON_AddNumberToObject(eo, "profile_crowning_um", d->easeoff_um[0]);
    cJSON_AddNumberToObject(eo, "lengthwise_crowning_um", d->easeoff_um[1]);
    cJSON_AddNumberToObject(eo, "bias_um", d->easeoff_um[2]);
    cJSON_AddBoolToObject(eo, "default_rule", d->easeoff_default);
    char *txt = cJSON_Print(root);
    cJSON_Delete(root);
    return txt;
}

static void design_help(FILE *fp)
{
    fprintf(fp, "usage: bevelrig design SCENE [--json] [--set section.key=value]...\n"
                "Prints the ISO 23509 blank design (lengths mm, angles deg) and the machine settings of\n"
                "the four flanks. Scene keys, defaults and ranges: docs/scene-keys.md.\n");
}

int br_cmd_design(int argc, char **argv)
{
    br_cli_common c = {0};
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&c, argc, argv, &i);
        if (t < 0) return BR_EXIT_INPUT;
        if (t) continue;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { design_help(stdout); return 0; }
        if (argv[i][0] == '-' || c.scene) {
            fprintf(stderr, "bevelrig design: unexpected argument '%s'\n", argv[i]);
            design_help(stderr);
            return BR_EXIT_INPUT;
        }
        c.scene = argv[i];
    }
    if (!c.scene) { design_help(stderr); return BR_EXIT_INPUT; }
    br_design *d = br_malloc(1, sizeof *d, "the design");
    int rc = br_cli_load_design(&c, d);
    if (rc == 0) {
        if (c.json) {
            char *txt = design_json(d);
            printf("%s\n", txt);
            free(txt);
        } else {
            print_text(d, c.scene);
        }
    }
    free(d);
    return rc;
}
