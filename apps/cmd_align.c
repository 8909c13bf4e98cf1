/* bevelrig align: the tester's alignment shift (dV, dH) from a measured or simulated contact pattern. */
#include <cjson/cJSON.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "rigs/align.h"
#include "rigs/pattern_file.h"
#include "util/mem.h"

static void align_help(FILE *fp)
{
    fprintf(fp,
            "usage: bevelrig align SCENE --pattern FILE [--torque NM] [--side drive|coast] [--json]\n"
            "FILE: JSON with a pattern object {n_s1, n_s2, values} (values s1-major), as `bevelrig ltca\n"
            "--json` writes it (its marking_pattern is used, else its pattern with its torque), or CSV\n"
            "with the header s1,s2,value on the cell centres s1 = (i + 0.5)/n_s1, s2 = (j + 0.5)/n_s2,\n"
            "s1-major (docs/patterns.md). Values are weights >= 0 (marking depth or pressure).\n"
            "--torque: fit loaded-contact pressure patterns at that gear torque (slower).\n");
}

int br_cmd_align(int argc, char **argv)
{
    br_cli_common c = {0};
    br_align_opts o = br_align_default_opts();
    const char *file = NULL;
    double torque = -1;
    for (int i = 1; i < argc; i++) {
        int t = br_cli_common_arg(&c, argc, argv, &i);
        if (!t) t = br_cli_side_arg(&o.side, argc, argv, &i);
        if (t < 0) { align_help(stderr); return BR_EXIT_INPUT; }
        if (t) continue;
        if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) { align_help(stdout); return 0; }
        if (br_cli_is(argv[i], "--pattern")) { if (!(file = br_cli_value(argc, argv, &i, "--pattern"))) return BR_EXIT_INPUT; }
        else if (br_cli_is(argv[i], "--torque")) {
            const char *v = br_cli_value(argc, argv, &i, "--torque");
            if (!v || br_cli_number("--torque", v, 0, 1e5, &torque)) return BR_EXIT_INPUT;
        } else if (argv[i][0] != '-' && !c.scene) c.scene = argv[i];
        else { fprintf(stderr, "bevelrig align: unexpected argument '%s'\n", argv[i]); align_help(stderr); return BR_EXIT_INPUT; }
    }
    if (!c.scene || !file) { fprintf(stderr, "bevelrig align: missing %s\n", !c.scene ? "SCENE" : "--pattern FILE"); return BR_EXIT_INPUT; }
    br_pattern_map p;
    char err[BR_ERR_MAX];
    if (br_pattern_map_read(file, &p, err, sizeof err)) { fprintf(stderr, "%s\n", err); return BR_EXIT_INPUT; }
    o.torque_gear = torque >= 0 ? torque * 1e3 : fmax(p.torque, 0);
    br_design *d = br_malloc(1, sizeof *d, "the design");
    br_gearset *gs = br_malloc(1, sizeof *gs, "the gear set");
    int rc = br_cli_build_side(&c, o.side, d, gs);
    if (!rc) {
        br_align_result r;
        int ar = br_align_pattern(gs, &o, p.v, p.n1, p.n2, &r);
        if (ar) { fprintf(stderr, "bevelrig align: %s\n", ar == 2 ? "the pattern is empty" : "no simulated pattern in the search box"); rc = ar; }
        else if (c.json) {
            cJSON *root = cJSON_CreateObject();
            cJSON_AddStringToObject(root, "bevelrig_version", BEVELRIG_VERSION);
            cJSON_AddNumberToObject(root, "dV_mm", r.dV);
            cJSON_AddNumberToObject(root, "dH_mm", r.dH);
            cJSON_AddNumberToObject(root, "residual", r.resid);
            cJSON_AddStringToObject(root, "model", o.torque_gear > 0 ? "loaded_pressure" : "marking_compound");
            cJSON_AddNumberToObject(root, "torque_gear_Nm", o.torque_gear * 1e-3);
            char *txt = cJSON_Print(root);
            printf("%s\n", txt);
            free(txt);
            cJSON_Delete(root);
        } else {
            printf("alignment shift dV %+.4f mm, dH %+.4f mm (pattern mismatch %.2e, %s model)\n", r.dV, r.dH, r.resid,
                   o.torque_gear > 0 ? "loaded" : "marking-compound");
        }
        br_gearset_free(gs);
    }
    br_pattern_map_free(&p); free(gs); free(d);
    return rc;
}
