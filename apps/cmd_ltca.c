/* bevelrig ltca: loaded TCA at light load over a mesh cycle (or a revolution). */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "contact/ltca.h"
#include "util/orders.h"
#include "util/vec.h"
#include "util/mem.h"

static void ltca_help(FILE *fp)
{
    fprintf(fp,
            "usage: bevelrig ltca SCENE --torque NM [--dV MM --dH MM --dJ MM] [--side drive|coast] [--revolution]\n"
            "                     [--bump SPEC]... [--deviations MEMBER.SIDE=CSV]... [--positions N] [--json]\n"
            "                     [--cells FILE.csv]   (every loaded cell: position, pair, tooth, s1, s2, load, pressure)\n"
            "Loaded TCA at light load (GEOMETRY.md 6): --torque is the gear (wheel) torque in N m.\n"
            "Reports loaded TE, load per pair, mesh stiffness, the largest load per unit length, and the\n"
            "contact pattern on the gear flank (largest pressure per cell, s1-major), with the\n"
            "marking-compound pattern (6.35 um) beside it.\n");
}

typedef struct ltca_args { br_cli_common c; br_ltca_opts o; int rev, have_torque; const char *cells; } ltca_args;

static int parse_ltca(ltca_args *a, int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&a->c, argc, argv, &i);
        if (!t) t = br_cli_misalign_arg(&a->o.mis, argc, argv, &i);
        if (!t) t = br_cli_side_arg(&a->o.side, argc, argv, &i);
        if (t < 0) return -1;
        if (t) continue;
        const char *arg = argv[i];
        double x;
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) { ltca_help(stdout); exit(0); }
        if (!strcmp(arg, "--revolution")) { a->rev = 1; continue; }
        if (br_cli_is(arg, "--cells")) { if (!(a->cells = br_cli_value(argc, argv, &i, arg)) || br_cli_out_check("--cells", a->cells)) return -1; continue; }
        if (arg[0] != '-' && !a->c.scene) { a->c.scene = arg; continue; }
        const char *v = br_cli_is(arg, "--torque") || br_cli_is(arg, "--positions") ? br_cli_value(argc, argv, &i, arg) : NULL;
        if (br_cli_is(arg, "--torque")) {
            if (!v || br_cli_number("--torque", v, 0, 1e5, &x)) return -1;
            a->o.torque_gear = x * 1e3;
            a->have_torque = 1;
        } else if (br_cli_is(arg, "--positions")) {
            if (!v || br_cli_number("--positions", v, 3, BR_LTCA_MAX_POS, &x) || x != (int)x) return -1;
            a->o.n_pos = (int)x;
        } else {
            fprintf(stderr, "bevelrig ltca: unexpected argument '%s'\n", arg);
            return -1;
        }
    }
    if (!a->c.scene || !a->have_torque) {
        fprintf(stderr, "bevelrig ltca: %s\n", !a->c.scene ? "missing SCENE" : "missing --torque NM");
        return -1;
    }
    return 0;
}

static cJSON *pattern_json(const br_pattern *p, int pressure)
{
    cJSON *o = cJSON_CreateObject();
    cJSON_AddNumberToObject(o, "n_s1", p->n1);
    cJSON_AddNumberToObject(o, "n_s2", p->n2);
    cJSON *v = cJSON_AddArrayToObject(o, "values");
    /* pressure: the largest pressure per cell (N/mm^2); marking: the depth of the cell inside the
       6.35 um band, 6.35 - gap (um, 0 outside the pattern) */
    for (long c = 0; c < (long)p->n1 * p->n2; c++)
        cJSON_AddItemToArray(v, cJSON_CreateNumber(pressure ? p->gap_um[c] : fmax(0.0, 6.35 - p->gap_um[c])));
    return o;
}

/* a run's summary object; `rev` adds per_tooth and harmonics over the meshes in r[0..n_mesh-1] */
static cJSON *ltca_json(const br_ltca_result *r, int n_mesh, const br_ltca_opts *o)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
    cJSON_AddStringToObject(root, "side", o->side == BR_DRIVE ? "drive" : "coast");
    cJSON_AddNumberToObject(root, "torque_gear_Nm", o->torque_gear * 1e-3);
    double tp = 0, lo = INFINITY, hi = -INFINITY, mq = 0;
    int n = 0;
    for (int m = 0; m < n_mesh; m++)
        for (int i = 0; i < r[m].n; i++) {
            tp += r[m].pos[i].torque_pinion; n++;
            lo = fmin(lo, r[m].pos[i].te); hi = fmax(hi, r[m].pos[i].te);
            mq = fmax(mq, r[m].pos[i].max_q);
        }
    cJSON_AddNumberToObject(root, "torque_pinion_Nm", n ? tp / n * 1e-3 : 0);
    cJSON_AddNumberToObject(root, "te_pp_arcsec", (hi - lo) / BR_ARCSEC);
    cJSON_AddNumberToObject(root, "te_pp_unloaded_arcsec", r[0].te_pp_unloaded / BR_ARCSEC);
    cJSON_AddNumberToObject(root, "max_load_N_per_mm", mq);
    cJSON_AddNumberToObject(root, "mesh_stiffness_N_per_mm_um", r[0].stiffness);
    cJSON_AddNumberToObject(root, "second_pair_share_max", r[0].share_max);
    cJSON *pos = cJSON_AddArrayToObject(root, "positions");
    for (int m = 0; m < n_mesh; m++)
        for (int i = 0; i < r[m].n; i++) {
            const br_ltca_pos *q = &r[m].pos[i];
            cJSON *p = cJSON_CreateObject();
            cJSON_AddNumberToObject(p, "phi1_deg", q->phi1 / BR_DEG);
            cJSON_AddNumberToObject(p, "te_arcsec", q->te / BR_ARCSEC);
            cJSON_AddNumberToObject(p, "te_unloaded_arcsec", q->te_unloaded / BR_ARCSEC);
            cJSON_AddItemToObject(p, "load_N", cJSON_CreateDoubleArray(q->load, 3));
            cJSON_AddNumberToObject(p, "max_load_N_per_mm", q->max_q);
            if (n_mesh > 1) cJSON_AddNumberToObject(p, "gear_tooth", m + 1);
            cJSON_AddItemToArray(pos, p);
        }
    cJSON_AddItemToObject(root, "pattern", pattern_json(&r[0].pressure, 1));
    cJSON_AddItemToObject(root, "marking_pattern", pattern_json(&r[0].marking, 0));
    if (n_mesh > 1) {
        cJSON *pt = cJSON_AddArrayToObject(root, "per_tooth");
        for (int m = 0; m < n_mesh; m++) {
            cJSON *t = cJSON_CreateObject();
            cJSON_AddNumberToObject(t, "tooth", m + 1);
            cJSON_AddNumberToObject(t, "te_pp_arcsec", r[m].te_pp / BR_ARCSEC);
            cJSON_AddItemToArray(pt, t);
        }
    }
    /* mesh orders over the sampled meshes: the last sample of a cycle repeats the next one's first */
    double *x = br_malloc((size_t)n, sizeof(double), "loaded TE samples"), amp[3];
    int k = 0, bins[3] = {n_mesh, 2 * n_mesh, 3 * n_mesh};
    for (int m = 0; m < n_mesh; m++)
        for (int i = 0; i < r[m].n - 1; i++) x[k++] = r[m].pos[i].te;
    cJSON *h = cJSON_AddObjectToObject(root, "harmonics");
    if (br_orders(x, k - (k & 1), bins, 3, amp) == 0) {
        cJSON_AddNumberToObject(h, "h1_arcsec", amp[0] / BR_ARCSEC);
        cJSON_AddNumberToObject(h, "h2_arcsec", amp[1] / BR_ARCSEC);
        cJSON_AddNumberToObject(h, "h3_arcsec", amp[2] / BR_ARCSEC);
    }
    free(x);
    return root;
}

static int run(const ltca_args *a, const br_gearset *gs)
{
    int n_mesh = a->rev ? gs->a.z2 : 1, rc = 0;
    br_ltca_result *r = br_calloc((size_t)n_mesh, sizeof *r, "loaded meshes");
    br_cli_out cells = {0};
    if (a->cells && br_cli_out_open(&cells, a->cells)) { free(r); return BR_EXIT_INPUT; }
    for (int m = 0; m < n_mesh && !rc; m++) {
        br_ltca_opts o = a->o;
        o.base = m;
        o.cells_csv = a->cells ? cells.fp : NULL;
        if ((rc = br_ltca_run(gs, &o, &r[m])))
            fprintf(stderr, "bevelrig ltca: %s\n", r[m].warning[0] ? r[m].warning : "bad options");
    }
    if (!rc) {
        if (a->c.json) {
            cJSON *root = ltca_json(r, n_mesh, &a->o);
            char *txt = cJSON_Print(root);
            printf("%s\n", txt);
            free(txt);
            cJSON_Delete(root);
        } else {
            printf("loaded TE peak-to-peak %.4f arcsec at %.3f N m on the gear (unloaded %.4f)\n", r[0].te_pp / BR_ARCSEC,
                   a->o.torque_gear * 1e-3, r[0].te_pp_unloaded / BR_ARCSEC);
            printf("largest load per unit length %.2f N/mm; mesh stiffness %.2f N/(mm um); second pair's share up to %.2f\n",
                   r[0].max_q, r[0].stiffness, r[0].share_max);
        }
    }
    if (a->cells && br_cli_out_close(&cells, rc == 0) && !rc) rc = BR_EXIT_INPUT;
    for (int m = 0; m < n_mesh; m++) br_ltca_free(&r[m]);
    free(r);
    return rc == 2 ? BR_EXIT_INPUT : rc ? BR_EXIT_NUMERIC : 0;
}

int br_cmd_ltca(int argc, char **argv)
{
    ltca_args a = {.o = br_ltca_default_opts()};
    if (parse_ltca(&a, argc, argv)) { ltca_help(stderr); return BR_EXIT_INPUT; }
    if (a.rev && a.o.n_pos == br_ltca_default_opts().n_pos) a.o.n_pos = 15;
    br_design *d = br_malloc(1, sizeof *d, "the design");
    br_gearset *gs = br_malloc(1, sizeof *gs, "the gear set");
    int rc = br_cli_build_side(&a.c, a.o.side, d, gs);
    if (!rc) {
        rc = run(&a, gs);
        br_gearset_free(gs);
    }
    free(gs); free(d);
    return rc;
}
