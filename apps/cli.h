/* Shared pieces of the command-line program: option scanning, scene loading, output files. */
#ifndef BR_APPS_CLI_H
#define BR_APPS_CLI_H

#include <stdio.h>

#include "contact/gearset.h"
#include "scenes/design.h"
#include "scenes/spec.h"
#include "util/afile.h"

enum { BR_EXIT_OK = 0, BR_EXIT_DETECTED = 1, BR_EXIT_INPUT = 2, BR_EXIT_NUMERIC = 3 };

#define BR_MAX_SETS 256

/* Options every scene-reading subcommand shares. */
typedef struct br_cli_common {
    const char *scene;               /* positional SCENE */
    const char *sets[BR_MAX_SETS];   /* --set values */
    int n_sets;
    const char *bumps[BR_MAX_SETS];  /* --bump SPEC values */
    int n_bumps;
    const char *devs[8];             /* --deviations MEMBER.SIDE=CSV values */
    int n_devs;
    int json;                        /* --json */
} br_cli_common;

/* Take a shared option at argv[*i] (--set X, --set=X, --bump SPEC, --deviations M.S=CSV, --json); returns 1 if taken, 0 if not
   shared, -1 on error (message printed). */
int br_cli_common_arg(br_cli_common *c, int argc, char **argv, int *i);

/* The value of option argv[*i] ("--name V" or "--name=V"); NULL and a message if missing. */
const char *br_cli_value(int argc, char **argv, int *i, const char *name);

/* Does argv[i] name option `name` (exactly, or as "name=...")? */
int br_cli_is(const char *arg, const char *name);

/* Parse a finite number / an "NxM" grid; print "OPTION: expected ..." and return -1 when bad. */
int br_cli_number(const char *opt, const char *v, double lo, double hi, double *out);
int br_cli_grid(const char *opt, const char *v, int *n1, int *n2, int nmin);

/* Load and compile the scene: prints the loader's message and returns its exit status. */
int br_cli_load_design(const br_cli_common *c, br_design *d);

/* Check an output path given to option `opt` before any work (util/afile.h br_afile_check):
   prints "bevelrig: OPT PATH: cannot write: reason" and returns -1 when it cannot be written. */
int br_cli_out_check(const char *opt, const char *path);

/* Open the output (stdout when path is NULL or "-"); write; commit. */
typedef struct br_cli_out { FILE *fp; int is_file; br_afile f; } br_cli_out;
int br_cli_out_open(br_cli_out *o, const char *path);
int br_cli_out_close(br_cli_out *o, int ok);

/* --dV/--dH/--dJ/--dSigma and --side: 1 taken, 0 not this option, -1 error */
int br_cli_misalign_arg(br_misalign *m, int argc, char **argv, int *i);
int br_cli_side_arg(int *side, int argc, char **argv, int *i);
/* Load, compile and build one side of the scene on the TCA grid; prints messages. */
int br_cli_build_side(const br_cli_common *c, int side, br_design *d, br_gearset *gs);

/* Subcommands */
int br_cmd_design(int argc, char **argv);
int br_cmd_flank(int argc, char **argv);
int br_cmd_tca(int argc, char **argv);
int br_cmd_plan(int argc, char **argv);
int br_cmd_ltca(int argc, char **argv);
int br_cmd_align(int argc, char **argv);

#endif
