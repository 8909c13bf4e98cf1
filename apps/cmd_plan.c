/* bevelrig plan: the probe path (seven-point or grid) or one target, by inverse TCA at constant
   backlash, with the reachable set and the coverage of the flank. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "rigs/plan.h"
#include "util/vec.h"
#include "util/mem.h"

static void plan_help(FILE *fp)
{
    fprintf(fp,
            "usage: bevelrig plan SCENE [--path seven|grid:NxM | --target S1,S2] [--margin 0.05]\n"
            "                     [--side drive|coast] [--coverage] [--json] [--set section.key=value]...\n"
            "Moves the contact centre over the gear flank by dV, dH with dJ keeping the backlash\n"
            "constant (linearized, GEOMETRY.md 5.2). Each position: target (s1 toe->heel, s2 root->tip),\n"
            "the setting, the backlash there, the nominal TE amplitude and any edge contact; the plan\n"
            "reports the coverage of the flank inside the margins by the positions' contact patterns.\n"
            "Exit 3 when a single --target cannot be reached.\n");
}

typedef struct plan_args { br_cli_common c; br_plan_opts o; int target_given; } plan_args;

static int parse_path(br_plan_opts *o, const char *v)
{
    int n1, n2;
    if (!strcmp(v, "seven")) { o->path = BR_PATH_SEVEN; return 0; }
    if (!strncmp(v, "grid:", 5) && br_cli_grid("--path grid:", v + 5, &n1, &n2, 1) == 0 && n1 * n2 <= BR_PLAN_MAX_POS) {
        o->path = BR_PATH_GRID; o->grid_n1 = n1; o->grid_n2 = n2;
        return 0;
    }
    fprintf(stderr, "bevelrig plan: --path %s: expected seven or grid:NxM with N*M <= %d\n", v, BR_PLAN_MAX_POS);
    return -1;
}

static int parse_target(br_plan_opts *o, const char *v)
{
    char *end;
    double a = strtod(v, &end), b = NAN;
    if (*end == ',') b = strtod(end + 1, &end);
    if (*end || !(a >= 0 && a <= 1 && b >= 0 && b <= 1)) {
        fprintf(stderr, "bevelrig plan: --target %s: expected S1,S2 with both in [0, 1]\n", v);
        return -1;
    }
    o->path = BR_PATH_TARGET; o->target[0] = a; o->target[1] = b; o->coverage = 0;
    return 0;
}

static int parse_plan(plan_args *a, int argc, char **argv)
{
    int cov = 0;
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&a->c, argc, argv, &i);
        if (!t) t = br_cli_side_arg(&a->o.side, argc, argv, &i);
        if (t < 0) return -1;
        if (t) continue;
        const char *arg = argv[i], *v = NULL;
        if (!strcmp(arg, "--help") || !strcmp(arg, "-h")) { plan_help(stdout); exit(0); }
        if (!strcmp(arg, "--coverage")) { cov = 1; continue; }
        if (arg[0] != '-' && !a->c.scene) { a->c.scene = arg; continue; }
        if (br_cli_is(arg, "--path") || br_cli_is(arg, "--target") || br_cli_is(arg, "--margin"))
            if (!(v = br_cli_value(argc, argv, &i, arg))) return -1;
        if (br_cli_is(arg, "--path")) { if (parse_path(&a->o, v)) return -1; }
        else if (br_cli_is(arg, "--target")) { if (parse_target(&a->o, v)) return -1; a->target_given = 1; }
        else if (br_cli_is(arg, "--margin")) { if (br_cli_number("--margin", v, 0, 0.3, &a->o.margin)) return -1; }
        else { fprintf(stderr, "bevelrig plan: unexpected argument '%s'\n", arg); return -1; }
    }
    if (cov) a->o.coverage = 1;
    if (!a->c.scene) { fprintf(stderr, "bevelrig plan: missing SCENE\n"); return -1; }
    return 0;
}

/* circumferential backlash at the gear mean pitch radius: the scene's plus the linear change */
static double backlash_at(const br_gearset *gs, const br_plan *p, const br_inverse_result *v)
{
    const br_blank *b = &gs->d.blank;
    double nominal = b->j_mn / (cos(b->beta_m2) * cos(b->alpha_n));
    return nominal + br_backlash_change_mm(&p->bl, v->dV, v->dH, v->dJ);
}

static cJSON *positions_json(const br_gearset *gs, const br_plan *p)
{
    cJSON *arr = cJSON_CreateArray();
    for (int i = 0; i < p->n; i++) {
        const br_plan_pos *q = &p->pos[i];
        cJSON *o = cJSON_CreateObject();
        cJSON_AddNumberToObject(o, "id", q->id);
        cJSON_AddStringToObject(o, "name", q->name);
        cJSON_AddNumberToObject(o, "s1", q->s1);
        cJSON_AddNumberToObject(o, "s2", q->s2);
        cJSON_AddBoolToObject(o, "target_moved", q->target_moved);
        cJSON_AddNumberToObject(o, "planned_s1", q->want_s1);
        cJSON_AddNumberToObject(o, "planned_s2", q->want_s2);
        cJSON_AddNumberToObject(o, "reached_s1", q->inv.s1);
        cJSON_AddNumberToObject(o, "reached_s2", q->inv.s2);
        cJSON_AddNumberToObject(o, "dV_mm", q->inv.dV);
        cJSON_AddNumberToObject(o, "dH_mm", q->inv.dH);
        cJSON_AddNumberToObject(o, "dJ_mm", q->inv.dJ);
        cJSON_AddNumberToObject(o, "backlash_mm", backlash_at(gs, p, &q->inv));
        double ex;
        br_misalign m = {q->inv.dV, q->inv.dH, q->inv.dJ, 0};
        if (br_backlash_exact_change(gs, &m, &ex) == 0)
            cJSON_AddNumberToObject(o, "backlash_exact_change_mm", ex * p->bl.lever2);
        cJSON_AddNumberToObject(o, "te_pp_arcsec", q->inv.te_pp / BR_ARCSEC);
        cJSON_AddStringToObject(o, "edge", br_edge_names[q->inv.edge]);
        cJSON_AddNumberToObject(o, "residual", q->inv.resid);
        if (q->inv.msg[0]) cJSON_AddStringToObject(o, "note", q->inv.msg);
        cJSON_AddItemToArray(arr, o);
    }
    return arr;
}

static void add_coverage(cJSON *root, const br_plan *p, double margin)
{
    if (!p->have_coverage) { cJSON_AddNullToObject(root, "coverage"); cJSON_AddNullToObject(root, "uncovered"); return; }
    cJSON_AddNumberToObject(root, "coverage", p->coverage);
    cJSON *un = cJSON_AddArrayToObject(root, "uncovered");
    for (int a = 0; a < p->cover.n1; a++)
        for (int b = 0; b < p->cover.n2; b++) {
            double s1 = br_pattern_s1(&p->cover, a), s2 = br_pattern_s2(&p->cover, b);
            if (s1 < margin || s1 > 1 - margin || s2 < margin || s2 > 1 - margin || p->cover.mark[a * p->cover.n2 + b]) continue;
            cJSON *c = cJSON_CreateObject();
            cJSON_AddNumberToObject(c, "s1", s1);
            cJSON_AddNumberToObject(c, "s2", s2);
            cJSON_AddItemToArray(un, c);
        }
}

static cJSON *map_json(const br_plan *p)
{
    cJSON *arr = cJSON_CreateArray();
    for (int a = 0; a < BR_PLAN_MAP; a++)
        for (int b = 0; b < BR_PLAN_MAP; b++) {
            const br_plan_map_node *m = &p->map[a][b];
            cJSON *o = cJSON_CreateObject();
            cJSON_AddNumberToObject(o, "dV_mm", m->dV);
            cJSON_AddNumberToObject(o, "dH_mm", m->dH);
            cJSON_AddNumberToObject(o, "dJ_mm", m->dJ);
            if (m->ok) {
                cJSON_AddNumberToObject(o, "s1", m->s1);
                cJSON_AddNumberToObject(o, "s2", m->s2);
                cJSON_AddNumberToObject(o, "te_pp_arcsec", m->te_pp / BR_ARCSEC);
                cJSON_AddStringToObject(o, "edge", br_edge_names[m->edge]);
            } else {
                cJSON_AddNullToObject(o, "s1");
                cJSON_AddNullToObject(o, "s2");
            }
            cJSON_AddItemToArray(arr, o);
        }
    return arr;
}

static void print_json(const br_gearset *gs, const br_plan *p, const br_plan_opts *o)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
    cJSON_AddStringToObject(root, "side", o->side == BR_DRIVE ? "drive" : "coast");
    cJSON_AddNumberToObject(root, "margin", o->margin);
    cJSON *bl = cJSON_AddObjectToObject(root, "backlash_coefficients_rad_per_mm");
    cJSON_AddNumberToObject(bl, "cV", p->bl.cV);
    cJSON_AddNumberToObject(bl, "cH", p->bl.cH);
    cJSON_AddNumberToObject(bl, "cJ", p->bl.cJ);
    cJSON_AddItemToObject(root, "ellipse_half_extent", cJSON_CreateDoubleArray(p->e_s, 2));
    cJSON_AddItemToObject(root, "positions", positions_json(gs, p));
    add_coverage(root, p, o->margin);
    cJSON_AddItemToObject(root, "reachable", map_json(p));
    char *txt = cJSON_Print(root);
    printf("%s\n", txt);
    free(txt);
    cJSON_Delete(root);
}

static void print_table(const br_gearset *gs, const br_plan *p, const br_plan_opts *o)
{
    printf("pos description              target (s1, s2)   reached (s1, s2)      dV mm    dH mm    dJ mm  backlash mm  exact d mm  TE p-p\"  edge\n");
    for (int i = 0; i < p->n; i++) {
        const br_plan_pos *q = &p->pos[i];
        double ex = NAN;
        br_misalign m = {q->inv.dV, q->inv.dH, q->inv.dJ, 0};
        if (br_backlash_exact_change(gs, &m, &ex) == 0) ex *= p->bl.lever2;
        printf("%3d %-24s (%.3f, %.3f)%s (%.3f, %.3f) %8.4f %8.4f %8.4f %10.4f %+11.5f %8.2f  %s\n", q->id, q->name, q->s1,
               q->s2, q->target_moved ? "*" : " ", q->inv.s1, q->inv.s2, q->inv.dV, q->inv.dH, q->inv.dJ,
               backlash_at(gs, p, &q->inv), ex, q->inv.te_pp / BR_ARCSEC, br_edge_names[q->inv.edge]);
    }
    printf("* target moved (ellipse over the %.0f %% margin, edge contact in the mesh, or outside the reachable set)\n",
           100 * o->margin);
    printf("backlash: circumferential at the gear mean pitch radius, held by the linearized constraint;\n"
           "exact d: the change of the exact two-flank backlash at that setting (GEOMETRY.md 5.2)\n");
    if (p->have_coverage) printf("coverage of the flank inside the margins: %.1f %%\n", 100 * p->coverage);
}

int br_cmd_plan(int argc, char **argv)
{
    plan_args a = {.o = br_plan_default_opts()};
    if (parse_plan(&a, argc, argv)) { plan_help(stderr); return BR_EXIT_INPUT; }
    br_design *d = br_malloc(1, sizeof *d, "the design");
    br_gearset *gs = br_malloc(1, sizeof *gs, "the gear set");
    br_plan *p = br_malloc(1, sizeof *p, "the plan");
    char err[BR_ERR_MAX];
    int rc = br_cli_load_design(&a.c, d);
    if (!rc && (rc = br_gearset_build(gs, d, BR_TCA_N1, BR_TCA_N2, 3, err, sizeof err))) {
        fprintf(stderr, "bevelrig plan: %s\n", err);
        br_gearset_free(gs);
    } else if (!rc) {
        rc = br_plan_run(gs, &a.o, p) ? BR_EXIT_NUMERIC : 0;
        if (!rc && a.target_given && p->pos[0].inv.status != BR_INV_OK) {
            fprintf(stderr, "bevelrig plan: %s\n", p->pos[0].inv.msg);
            rc = BR_EXIT_NUMERIC;
        }
        if (p->n) { if (a.c.json) print_json(gs, p, &a.o); else print_table(gs, p, &a.o); }
        br_plan_free(p);
        br_gearset_free(gs);
    }
    free(p); free(gs); free(d);
    return rc;
}
