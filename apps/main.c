/* bevelrig: the command-line program (thin: parse arguments, call the library). */
#include <cjson/cJSON.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "apps/cli.h"
#include "util/mem.h"

static void usage(FILE *fp)
{
    fprintf(fp,
            "bevelrig %s - virtual rolling tester for spiral bevel and hypoid gears\n"
            "usage: bevelrig COMMAND [options]   (bevelrig COMMAND --help for each)\n"
            "commands:\n"
            "  design SCENE [--json]                   blank design (ISO 23509) and machine settings\n"
            "  flank  SCENE --member gear|pinion ...   tooth-flank points and normals\n"
            "  tca    SCENE [--dV --dH --dJ --dSigma]   unloaded tooth contact analysis\n"
            "  plan   SCENE [--path seven|grid:NxM | --target S1,S2]  probe path by inverse TCA\n"
            "  ltca   SCENE --torque NM [--revolution]   loaded TCA at light load\n"
            "  align  SCENE --pattern FILE [--torque NM] alignment shift from a contact pattern\n"
            "scene keys: docs/scene-keys.md; every command that reads a scene takes\n"
            "--set section.key=value (repeatable).\n",
            BEVELRIG_VERSION);
}

/* cJSON's blocks come from the checked allocator too: a JSON output too large for memory is reported */
static void *json_alloc(size_t n) { return br_malloc(n, 1, "JSON output"); }

int main(int argc, char **argv)
{
    cJSON_Hooks hooks = {json_alloc, free};
    cJSON_InitHooks(&hooks);
    if (argc < 2) { usage(stderr); return BR_EXIT_INPUT; }
    const char *cmd = argv[1];
    if (!strcmp(cmd, "--help") || !strcmp(cmd, "-h") || !strcmp(cmd, "help")) { usage(stdout); return 0; }
    if (!strcmp(cmd, "--version")) { printf("bevelrig %s\n", BEVELRIG_VERSION); return 0; }
    if (!strcmp(cmd, "design")) return br_cmd_design(argc - 1, argv + 1);
    if (!strcmp(cmd, "flank")) return br_cmd_flank(argc - 1, argv + 1);
    if (!strcmp(cmd, "tca")) return br_cmd_tca(argc - 1, argv + 1);
    if (!strcmp(cmd, "plan")) return br_cmd_plan(argc - 1, argv + 1);
    if (!strcmp(cmd, "ltca")) return br_cmd_ltca(argc - 1, argv + 1);
    if (!strcmp(cmd, "align")) return br_cmd_align(argc - 1, argv + 1);
    fprintf(stderr, "bevelrig: unknown command '%s'\n", cmd);
    usage(stderr);
    return BR_EXIT_INPUT;
}
