/* bevelrig flank: points, outward unit normals and (s1, s2) of a tooth flank in the member frame. */
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "util/vec.h"
#include "util/jsonstream.h"
#include "util/mem.h"

typedef struct flank_opts {
    br_cli_common c;
    int member, side, n1, n2, tooth, json_fmt;
    const char *out;
} flank_opts;

static void flank_help(FILE *fp)
{
    fprintf(fp,
            "usage: bevelrig flank SCENE --member gear|pinion [--side drive|coast] [--grid NxM]\n"
            "                      [--tooth K] [--format csv|json] [--out FILE] [--set section.key=value]...\n"
            "Writes the active flank on an N (lengthwise, toe->heel) x M (profile, root->tip) grid,\n"
            "s1-major, in the member frame (mm): CSV columns s1,s2,x_mm,y_mm,z_mm,nx,ny,nz; the normal\n"
            "points out of the tooth material. Default --side drive --grid 29x9 --tooth 1 --format csv.\n");
}

static int parse_choice(const char *opt, const char *v, const char *a, const char *b, int *out)
{
    if (v && !strcmp(v, a)) { *out = 0; return 0; }
    if (v && !strcmp(v, b)) { *out = 1; return 0; }
    fprintf(stderr, "bevelrig flank: %s %s: expected %s or %s\n", opt, v ? v : "", a, b);
    return -1;
}

/* one option at argv[*i]: 0 taken, -1 error */
static int flank_arg(flank_opts *o, int argc, char **argv, int *i)
{
    const char *a = argv[*i];
    double t;
    if (br_cli_is(a, "--member")) {
        if (parse_choice("--member", br_cli_value(argc, argv, i, a), "pinion", "gear", &o->member)) return -1;
    } else if (br_cli_is(a, "--side")) {
        if (parse_choice("--side", br_cli_value(argc, argv, i, a), "drive", "coast", &o->side)) return -1;
    } else if (br_cli_is(a, "--format")) {
        if (parse_choice("--format", br_cli_value(argc, argv, i, a), "csv", "json", &o->json_fmt)) return -1;
    } else if (br_cli_is(a, "--grid")) {
        const char *v = br_cli_value(argc, argv, i, a);
        if (!v || br_cli_grid("--grid", v, &o->n1, &o->n2, 2)) return -1;
    } else if (br_cli_is(a, "--tooth")) {
        const char *v = br_cli_value(argc, argv, i, a);
        if (!v || br_cli_number("--tooth", v, 1, 1000, &t) || t != (int)t) return -1;
        o->tooth = (int)t;
    } else if (br_cli_is(a, "--out")) {
        if (!(o->out = br_cli_value(argc, argv, i, a)) || br_cli_out_check("--out", o->out)) return -1;
    } else {
        fprintf(stderr, "bevelrig flank: unexpected argument '%s'\n", a);
        return -1;
    }
    return 0;
}

static int parse_flank(flank_opts *o, int argc, char **argv)
{
    int have_member = 0;
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&o->c, argc, argv, &i);
        if (t < 0) return -1;
        if (t) continue;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { flank_help(stdout); exit(0); }
        if (argv[i][0] != '-' && !o->c.scene) { o->c.scene = argv[i]; continue; }
        have_member |= br_cli_is(argv[i], "--member");
        if (flank_arg(o, argc, argv, &i)) return -1;
    }
    if (!o->c.scene || !have_member) {
        fprintf(stderr, "bevelrig flank: %s\n", !o->c.scene ? "missing SCENE" : "missing --member gear|pinion");
        return -1;
    }
    if (o->c.json) o->json_fmt = 1;
    return 0;
}

/* point and normal of output node (i, j): exact on generated members, spline on the conjugate
   pinion (the surface the TCA uses); then turned to tooth K */
static int node_point(const br_gearset *gs, const flank_opts *o, int i, int j, br_v3 *r, br_v3 *n)
{
    const br_side_model *sm = &gs->side[o->side];
    double s1 = (double)i / (o->n1 - 1), s2 = (double)j / (o->n2 - 1), x[3];
    int ok;
    if (o->member == BR_GEAR || gs->d.pinion_generated[o->side])
        ok = br_gearset_exact(gs, o->side, o->member, s1, s2, x, r, n) == BR_NODE_OK;
    else
        ok = br_flank_eval(&sm->flank[o->member], s1, s2, r, n);
    /* tooth K: the reference tooth turned back by K-1 pitches in the member's sense */
    int z = o->member == BR_GEAR ? gs->a.z2 : gs->a.z1;
    int sg = o->member == BR_GEAR ? sm->mp.sigma2 : sm->mp.sigma1;
    double rot = -sg * (o->tooth - 1) * 2.0 * BR_PI / z;
    *r = v3_rotz(*r, rot);
    *n = v3_rotz(*n, rot);
    return ok;
}

static int write_csv(FILE *fp, const br_gearset *gs, const flank_opts *o, int *n_bad)
{
    fprintf(fp, "s1,s2,x_mm,y_mm,z_mm,nx,ny,nz\n");
    for (int i = 0; i < o->n1; i++)
        for (int j = 0; j < o->n2; j++) {
            br_v3 r, n;
            *n_bad += !node_point(gs, o, i, j, &r, &n);
            fprintf(fp, "%.10g,%.10g,%.12g,%.12g,%.12g,%.15g,%.15g,%.15g\n", (double)i / (o->n1 - 1),
                    (double)j / (o->n2 - 1), r.x, r.y, r.z, n.x, n.y, n.z);
        }
    return ferror(fp) ? -1 : 0;
}

typedef struct flank_ctx { const br_gearset *gs; const flank_opts *o; int n_bad; } flank_ctx;

static cJSON *point_json(long k, void *ctx)
{
    flank_ctx *c = ctx;
    int i = (int)(k / c->o->n2), j = (int)(k % c->o->n2);
    br_v3 r, n;
    int ok = node_point(c->gs, c->o, i, j, &r, &n);
    c->n_bad += !ok;
    cJSON *p = cJSON_CreateObject();
    cJSON_AddNumberToObject(p, "s1", (double)i / (c->o->n1 - 1));
    cJSON_AddNumberToObject(p, "s2", (double)j / (c->o->n2 - 1));
    cJSON_AddNumberToObject(p, "x_mm", r.x); cJSON_AddNumberToObject(p, "y_mm", r.y);
    cJSON_AddNumberToObject(p, "z_mm", r.z); cJSON_AddNumberToObject(p, "nx", n.x);
    cJSON_AddNumberToObject(p, "ny", n.y); cJSON_AddNumberToObject(p, "nz", n.z);
    cJSON_AddBoolToObject(p, "valid", ok);
    return p;
}

/* the points stream one at a time: a 2001 x 2001 grid as a cJSON tree would take about 6 GB */
static int write_json(FILE *fp, const br_gearset *gs, const flank_opts *o, int *n_bad)
{
    cJSON *root = cJSON_CreateObject();
    cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
    cJSON_AddStringToObject(root, "member", o->member == BR_GEAR ? "gear" : "pinion");
    cJSON_AddStringToObject(root, "side", o->side == BR_DRIVE ? "drive" : "coast");
    cJSON_AddNumberToObject(root, "tooth", o->tooth);
    cJSON_AddNumberToObject(root, "n_s1", o->n1);
    cJSON_AddNumberToObject(root, "n_s2", o->n2);
    flank_ctx c = {gs, o, 0};
    int rc = br_json_stream(fp, root, "points", (long)o->n1 * o->n2, point_json, &c);
    cJSON_Delete(root);
    *n_bad += c.n_bad;
    return rc;
}

int br_cmd_flank(int argc, char **argv)
{
    flank_opts o = {.side = BR_DRIVE, .n1 = 29, .n2 = 9, .tooth = 1};
    if (parse_flank(&o, argc, argv)) { flank_help(stderr); return BR_EXIT_INPUT; }
    br_design *d = br_malloc(1, sizeof *d, "the design");
    br_gearset *gs = br_malloc(1, sizeof *gs, "the gear set");
    int rc = br_cli_load_design(&o.c, d);
    int zt = rc ? 0 : (o.member == BR_GEAR ? d->in.z2 : d->in.z1);
    if (!rc && o.tooth > zt) {
        fprintf(stderr, "bevelrig flank: --tooth %d: expected a tooth number in [1, %d]\n", o.tooth, zt);
        rc = BR_EXIT_INPUT;
    }
    char err[BR_ERR_MAX];
    int built = !rc;
    if (built && (rc = br_gearset_build(gs, d, BR_TCA_N1, BR_TCA_N2, 1u << o.side, err, sizeof err)))
        fprintf(stderr, "bevelrig flank: %s\n", err);
    br_cli_out out;
    if (!rc && br_cli_out_open(&out, o.out)) rc = BR_EXIT_INPUT;
    else if (!rc) {
        int n_bad = 0, w = o.json_fmt ? write_json(out.fp, gs, &o, &n_bad) : write_csv(out.fp, gs, &o, &n_bad);
        if (br_cli_out_close(&out, w == 0) || w) rc = BR_EXIT_NUMERIC;
        if (n_bad)
            fprintf(stderr, "bevelrig flank: warning: %d of %d nodes lie outside the valid flank "
                            "(fillet zone or undercut; extrapolated values)\n", n_bad, o.n1 * o.n2);
    }
    if (built) br_gearset_free(gs);
    free(gs);
    free(d);
    return rc;
}
