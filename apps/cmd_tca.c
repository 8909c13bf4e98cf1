/* bevelrig tca: forward unloaded TCA of one side at given assembly errors. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "contact/revolution.h"
#include "contact/tca.h"
#include "util/vec.h"
#include "util/jsonstream.h"
#include "util/mem.h"

static void tca_help(FILE *fp)
{
    fprintf(fp,
            "usage: bevelrig tca SCENE [--dV MM] [--dH MM] [--dJ MM] [--dSigma DEG] [--side drive|coast]\n"
            "                    [--revolution | --hunting] [--bump SPEC]... [--deviations MEMBER.SIDE=CSV]...\n"
            "                    [--positions N] [--json] [--out FILE.csv] [--set section.key=value]...\n"
            "Unloaded tooth contact analysis over one mesh cycle (pairs -1, 0, +1): transmission error\n"
            "(arc-seconds, + = gear ahead), transfer points, contact centre, path of contact with the\n"
            "contact ellipse for 6.35 um elastic approach, and edge contact. Signs of dV, dH, dJ, dSigma:\n"
            "GEOMETRY.md 4.1 (dV offset increase, dH pinion withdrawn, dJ gear withdrawn).\n"
            "--revolution: all meshes of one gear revolution with the actual teeth (bumps, deviations);\n"
            "--hunting: the hunting cycle; both add per-tooth p-p and the mesh-order harmonics.\n"
            "A bump SPEC: member=gear,tooth=6,s1=0.5,s2=0.5,height_um=5,radius_mm=2.5 (docs/deviations.md).\n");
}

int br_cli_misalign_arg(br_misalign *m, int argc, char **argv, int *i)
{
    static const char *names[4] = {"--dV", "--dH", "--dJ", "--dSigma"};
    for (int k = 0; k < 4; k++) {
        if (!br_cli_is(argv[*i], names[k])) continue;
        const char *v = br_cli_value(argc, argv, i, names[k]);
        double x, lim = k == 3 ? 2.0 : 5.0;
        if (!v || br_cli_number(names[k], v, -lim, lim, &x)) return -1;
        if (k == 0) m->dV = x;
        if (k == 1) m->dH = x;
        if (k == 2) m->dJ = x;
        if (k == 3) m->dSigma = x * BR_DEG;
        return 1;
    }
    return 0;
}

int br_cli_side_arg(int *side, int argc, char **argv, int *i)
{
    if (!br_cli_is(argv[*i], "--side")) return 0;
    const char *v = br_cli_value(argc, argv, i, "--side");
    if (v && !strcmp(v, "drive")) { *side = BR_DRIVE; return 1; }
    if (v && !strcmp(v, "coast")) { *side = BR_COAST; return 1; }
    fprintf(stderr, "bevelrig: --side %s: expected drive or coast\n", v ? v : "");
    return -1;
}

typedef struct tca_args { br_cli_common c; br_tca_opts o; const char *out; int rev; } tca_args;

static int parse_tca(tca_args *a, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&a->c, argc, argv, &i);
        if (!t) t = br_cli_misalign_arg(&a->o.mis, argc, argv, &i);
        if (!t) t = br_cli_side_arg(&a->o.side, argc, argv, &i);
        if (t < 0) return -1;
        if (t) continue;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { tca_help(stdout); exit(0); }
        if (!strcmp(argv[i], "--revolution") || !strcmp(argv[i], "--hunting")) {
            int want = argv[i][2] == 'r' ? 1 : 2;
            if (a->rev && a->rev != want) { fprintf(stderr, "bevelrig tca: --revolution and --hunting exclude each other\n"); return -1; }
            a->rev = want;
        } else if (br_cli_is(argv[i], "--out")) {
            if (!(a->out = br_cli_value(argc, argv, &i, "--out")) || br_cli_out_check("--out", a->out)) return -1;
        } else if (br_cli_is(argv[i], "--positions")) {
            const char *v = br_cli_value(argc, argv, &i, "--positions");
            double x;
            if (!v || br_cli_number("--positions", v, 3, BR_TCA_MAX_POS, &x) || x != (int)x) return -1;
            a->o.n_pos = (int)x;
        } else if (argv[i][0] != '-' && !a->c.scene) {
            a->c.scene = argv[i];
        } else {
            fprintf(stderr, "bevelrig tca: unexpected argument '%s'\n", argv[i]);
            return -1;
        }
    }
    if (!a->c.scene) { fprintf(stderr, "bevelrig tca: missing SCENE\n"); return -1; }
    return 0;
}

/* a number, or null when it is not finite (never a sentinel value) */
static void add_num_or_null(cJSON *o, const char *key, double x)
{
    if (isfinite(x)) cJSON_AddNumberToObject(o, key, x);
    else cJSON_AddNullToObject(o, key);
}

/* the path fields every sample has (DESIGN.md: phi1_deg, te_arcsec, pair, s1, s2, pinion_s1, pinion_s2) */
static cJSON *sample_json(double phi1, double te, int pair, const br_gap_point *c)
{
    cJSON *p = cJSON_CreateObject();
    cJSON_AddNumberToObject(p, "phi1_deg", phi1 / BR_DEG);
    cJSON_AddNumberToObject(p, "te_arcsec", te / BR_ARCSEC);
    cJSON_AddNumberToObject(p, "pair", pair);
    cJSON_AddNumberToObject(p, "s1", c->s1);
    cJSON_AddNumberToObject(p, "s2", c->s2);
    cJSON_AddNumberToObject(p, "pinion_s1", c->p1);
    cJSON_AddNumberToObject(p, "pinion_s2", c->p2);
    return p;
}

static cJSON *path_json(const br_tca_result *r)
{
    cJSON *path = cJSON_CreateArray();
    for (int i = 0; i < r->n; i++) {
        const br_tca_sample *s = &r->s[i];
        if (s->pair == -2) continue;
        cJSON *p = sample_json(s->phi1, s->te, s->pair, &s->c);
        add_num_or_null(p, "a_mm", s->a);
        add_num_or_null(p, "b_mm", s->b); /* was -1 when not finite */
        cJSON_AddStringToObject(p, "edge", br_edge_names[s->edge]);
        cJSON_AddItemToObject(p, "k_gear_per_mm", cJSON_CreateDoubleArray(s->kg, 2));
        cJSON_AddNumberToObject(p, "k_gear_dir_deg", s->kg_dir / BR_DEG);
        cJSON_AddItemToObject(p, "k_pinion_per_mm", cJSON_CreateDoubleArray(s->kp, 2));
        cJSON_AddNumberToObject(p, "k_pinion_dir_deg", s->kp_dir / BR_DEG);
        cJSON_AddNumberToObject(p, "ellipse_angle_deg", s->ell_angle / BR_DEG);
        cJSON_AddItemToArray(path, p);
    }
    return path;
}

static cJSON *tca_json(const br_tca_result *r, const br_tca_opts *o)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
    cJSON_AddStringToObject(root, "side", o->side == BR_DRIVE ? "drive" : "coast");
    cJSON *m = cJSON_AddObjectToObject(root, "misalignment");
    cJSON_AddNumberToObject(m, "dV_mm", o->mis.dV);
    cJSON_AddNumberToObject(m, "dH_mm", o->mis.dH);
    cJSON_AddNumberToObject(m, "dJ_mm", o->mis.dJ);
    cJSON_AddNumberToObject(m, "dSigma_deg", o->mis.dSigma / BR_DEG);
    cJSON_AddNumberToObject(root, "te_pp_arcsec", r->te_pp / BR_ARCSEC);
    cJSON_AddBoolToObject(root, "line_contact", r->line_contact);
    if (r->centre_ok) {
        cJSON *c = cJSON_AddObjectToObject(root, "mean_contact");
        cJSON_AddNumberToObject(c, "s1", r->centre.s1);
        cJSON_AddNumberToObject(c, "s2", r->centre.s2);
        cJSON_AddStringToObject(c, "edge", br_edge_names[r->centre_edge]);
    } else {
        cJSON_AddNullToObject(root, "mean_contact");
    }
    if (r->have_transfers) {
        double t[2] = {r->phi1_transfer[0] / BR_DEG, r->phi1_transfer[1] / BR_DEG};
        cJSON_AddItemToObject(root, "transfer_points_deg", cJSON_CreateDoubleArray(t, 2));
    } else {
        cJSON_AddNullToObject(root, "transfer_points_deg");
    }
    cJSON *dp = cJSON_AddObjectToObject(root, "design_point");
    cJSON_AddNumberToObject(dp, "s1", 0.5);
    cJSON_AddNumberToObject(dp, "s2", 0.5);
    cJSON_AddNumberToObject(root, "edge_samples", r->n_edge);
    cJSON_AddNumberToObject(root, "extrapolated_samples", r->n_extrap);
    cJSON_AddNumberToObject(root, "warnings", r->warnings);
    if (r->warnings) cJSON_AddStringToObject(root, "warning", r->warning);
    cJSON_AddItemToObject(root, "path", path_json(r));
    return root;
}

static int write_csv(FILE *fp, const br_tca_result *r)
{
    fprintf(fp, "phi1_deg,te_arcsec,pair,s1,s2,pinion_s1,pinion_s2,a_mm,b_mm,edge\n");
    for (int i = 0; i < r->n; i++) {
        const br_tca_sample *s = &r->s[i];
        if (s->pair == -2) continue;
        char a[32] = "", b[32] = ""; /* empty, as in the revolution CSV, when there is no finite axis */
        if (isfinite(s->a)) snprintf(a, sizeof a, "%.4f", s->a);
        if (isfinite(s->b)) snprintf(b, sizeof b, "%.4f", s->b);
        fprintf(fp, "%.8f,%.6f,%d,%.6f,%.6f,%.6f,%.6f,%s,%s,%s\n", s->phi1 / BR_DEG, s->te / BR_ARCSEC,
                s->pair, s->c.s1, s->c.s2, s->c.p1, s->c.p2, a, b, br_edge_names[s->edge]);
    }
    return ferror(fp) ? -1 : 0;
}

static cJSON *rev_sample_json(long i, void *ctx)
{
    const br_rev_sample *s = &((const br_rev_result *)ctx)->s[i];
    cJSON *p = sample_json(s->phi1, s->te, s->pair, &s->c);
    cJSON_AddNullToObject(p, "a_mm");
    cJSON_AddNullToObject(p, "b_mm");
    cJSON_AddStringToObject(p, "edge", br_edge_names[s->c.edge]);
    cJSON_AddNumberToObject(p, "gear_tooth", s->gear_tooth);
    cJSON_AddNumberToObject(p, "pinion_tooth", s->pinion_tooth);
    return p;
}

/* the revolution's additions: TE p-p of the revolution, per_tooth, harmonics (its path streams) */
static void add_revolution(cJSON *root, const br_rev_result *v, int z2, int hunting)
{
    cJSON_ReplaceItemInObject(root, "te_pp_arcsec", cJSON_CreateNumber(v->te_pp / BR_ARCSEC));
    cJSON_AddStringToObject(root, "span", hunting ? "hunting" : "revolution");
    cJSON_AddNumberToObject(root, "meshes", v->n_mesh);
    cJSON_AddNumberToObject(root, "gear_revolutions", v->revs);
    cJSON_AddNumberToObject(root, "revolution_edge_samples", v->n_edge);
    cJSON_AddNumberToObject(root, "revolution_extrapolated_samples", v->n_extrap);
    cJSON *pt = cJSON_AddArrayToObject(root, "per_tooth");
    for (int t = 0; t < z2; t++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "tooth", t + 1);
        cJSON_AddNumberToObject(o, "te_pp_arcsec", v->tooth_pp[t] / BR_ARCSEC);
        cJSON_AddItemToArray(pt, o);
    }
    cJSON *h = cJSON_AddObjectToObject(root, "harmonics");
    cJSON_AddNumberToObject(h, "h1_arcsec", v->h[0] / BR_ARCSEC);
    cJSON_AddNumberToObject(h, "h2_arcsec", v->h[1] / BR_ARCSEC);
    cJSON_AddNumberToObject(h, "h3_arcsec", v->h[2] / BR_ARCSEC);
    cJSON *sb = cJSON_AddArrayToObject(h, "sidebands");
    for (int m = 0; m < BR_REV_SIDEBANDS; m++) {
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "order", z2 - m - 1);
        cJSON_AddNumberToObject(o, "amplitude_arcsec", v->side_lo[m] / BR_ARCSEC);
        cJSON_AddItemToArray(sb, o);
        o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "order", z2 + m + 1);
        cJSON_AddNumberToObject(o, "amplitude_arcsec", v->side_hi[m] / BR_ARCSEC);
        cJSON_AddItemToArray(sb, o);
    }
    cJSON_DeleteItemFromObject(root, "path");
}

static int write_rev_csv(FILE *fp, const br_rev_result *v)
{
    fprintf(fp, "phi1_deg,te_arcsec,pair,s1,s2,pinion_s1,pinion_s2,a_mm,b_mm,edge,gear_tooth,pinion_tooth\n");
    for (int i = 0; i < v->n; i++) {
        const br_rev_sample *s = &v->s[i];
        fprintf(fp, "%.8f,%.6f,%d,%.6f,%.6f,%.6f,%.6f,,,%s,%d,%d\n", s->phi1 / BR_DEG, s->te / BR_ARCSEC, s->pair,
                s->c.s1, s->c.s2, s->c.p1, s->c.p2, br_edge_names[s->c.edge], s->gear_tooth, s->pinion_tooth);
    }
    return ferror(fp) ? -1 : 0;
}

static void print_summary(FILE *fp, const br_tca_result *r)
{
    fprintf(fp, "TE peak-to-peak %.4f arcsec%s\n", r->te_pp / BR_ARCSEC, r->line_contact ? " (line contact)" : "");
    if (r->have_transfers)
        fprintf(fp, "transfer points %.4f, %.4f deg (pinion, 0 at M)\n", r->phi1_transfer[0] / BR_DEG,
                r->phi1_transfer[1] / BR_DEG);
    if (r->centre_ok)
        fprintf(fp, "contact centre s1 %.4f s2 %.4f (edge %s)\n", r->centre.s1, r->centre.s2, br_edge_names[r->centre_edge]);
    fprintf(fp, "%d of %d samples in edge contact\n", r->n_edge, r->n);
    if (r->warnings) fprintf(stderr, "bevelrig tca: warning (%d): %s\n", r->warnings, r->warning);
}

/* build the model for one side; prints the message and returns the exit status */
int br_cli_build_side(const br_cli_common *c, int side, br_design *d, br_gearset *gs)
{
    char err[BR_ERR_MAX];
    int rc = br_cli_load_design(c, d);
    if (rc) return rc;
    if ((rc = br_gearset_build(gs, d, BR_TCA_N1, BR_TCA_N2, 1u << side, err, sizeof err))) {
        fprintf(stderr, "bevelrig: %s\n", err);
        br_gearset_free(gs);
    }
    return rc;
}

static void print_rev_summary(const br_rev_result *v, int z2)
{
    printf("%s TE peak-to-peak %.4f arcsec over %d meshes; mesh orders %.4f %.4f %.4f arcsec\n",
           v->revs > 1 ? "hunting-cycle" : "revolution", v->te_pp / BR_ARCSEC, v->n_mesh, v->h[0] / BR_ARCSEC,
           v->h[1] / BR_ARCSEC, v->h[2] / BR_ARCSEC);
    printf("%d of %d samples in edge contact\n", v->n_edge, v->n);
    if (v->n_extrap) fprintf(stderr, "bevelrig tca: warning (%d samples of the revolution): %s\n", v->n_extrap, BR_EXTRAP_WARNING);
    printf("per gear tooth TE p-p (arcsec):");
    for (int t = 0; t < z2; t++) printf("%s%d:%.3f", t % 8 ? " " : "\n ", t + 1, v->tooth_pp[t] / BR_ARCSEC);
    printf("\n");
}

/* the analysis itself, output included; returns the exit status */
static int run_tca(const tca_args *a, const br_gearset *gs, br_tca_result *r)
{
    br_rev_result v = {0};
    if (br_tca_run(gs, &a->o, r)) {
        fprintf(stderr, "bevelrig tca: no tooth pair comes into contact at this setting\n");
        return BR_EXIT_NUMERIC;
    }
    if (a->rev) {
        br_rev_opts ro = br_rev_default_opts();
        ro.side = a->o.side; ro.mis = a->o.mis; ro.n_pos = a->o.n_pos; ro.hunting = a->rev == 2;
        int rc = br_revolution_run(gs, &ro, &v);
        if (rc) {
            fprintf(stderr, "bevelrig tca: %s\n", rc == 2 ? v.err : "no contact at some position of the revolution");
            br_revolution_free(&v);
            return rc == 2 ? BR_EXIT_INPUT : BR_EXIT_NUMERIC;
        }
    }
    int rc = 0;
    if (a->c.json) {
        cJSON *root = tca_json(r, &a->o);
        if (a->rev) {
            add_revolution(root, &v, gs->a.z2, a->rev == 2);
            rc = br_json_stream(stdout, root, "path", v.n, rev_sample_json, &v);
        } else {
            char *txt = cJSON_Print(root);
            rc = printf("%s\n", txt) < 0;
            free(txt);
        }
        cJSON_Delete(root);
        if (rc) { fprintf(stderr, "bevelrig tca: cannot write the JSON output\n"); rc = BR_EXIT_INPUT; }
    } else {
        print_summary(stdout, r);
        if (a->rev) print_rev_summary(&v, gs->a.z2);
    }
    if (a->out && !rc) {
        br_cli_out out;
        if (br_cli_out_open(&out, a->out)) rc = BR_EXIT_INPUT;
        else if (br_cli_out_close(&out, (a->rev ? write_rev_csv(out.fp, &v) : write_csv(out.fp, r)) == 0)) rc = BR_EXIT_INPUT;
    }
    br_revolution_free(&v);
    return rc;
}

int br_cmd_tca(int argc, char **argv)
{
    tca_args a = {.o = br_tca_default_opts()};
    if (parse_tca(&a, argc, argv)) { tca_help(stderr); return BR_EXIT_INPUT; }
    br_design *d = br_malloc(1, sizeof *d, "the design");
    br_gearset *gs = br_malloc(1, sizeof *gs, "the gear set");
    br_tca_result *r = br_malloc(1, sizeof *r, "the TCA result");
    int rc = br_cli_build_side(&a.c, a.o.side, d, gs);
    if (!rc) {
        rc = run_tca(&a, gs, r);
        br_gearset_free(gs);
    }
    free(r); free(gs); free(d);
    return rc;
}
