/* Shared command-line helpers. */
#include "apps/cli.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "util/afile.h"
#include "util/mem.h"

int br_cli_is(const char *arg, const char *name)
{
    size_t n = strlen(name);
    return strncmp(arg, name, n) == 0 && (arg[n] == '\0' || arg[n] == '=');
}

const char *br_cli_value(int argc, char **argv, int *i, const char *name)
{
    const char *eq = strchr(argv[*i], '=');
    if (eq) return eq + 1;
    if (*i + 1 >= argc) {
        fprintf(stderr, "bevelrig: %s: missing value\n", name);
        return NULL;
    }
    return argv[++*i];
}

int br_cli_common_arg(br_cli_common *c, int argc, char **argv, int *i)
{
    if (strcmp(argv[*i], "--json") == 0) { c->json = 1; return 1; }
    if (br_cli_is(argv[*i], "--bump") || br_cli_is(argv[*i], "--deviations")) {
        int bump = br_cli_is(argv[*i], "--bump");
        const char *v = br_cli_value(argc, argv, i, bump ? "--bump" : "--deviations");
        if (!v) return -1;
        if ((bump && c->n_bumps >= BR_MAX_SETS) || (!bump && c->n_devs >= 8)) {
            fprintf(stderr, "bevelrig: too many %s options\n", bump ? "--bump" : "--deviations");
            return -1;
        }
        if (bump) c->bumps[c->n_bumps++] = v; else c->devs[c->n_devs++] = v;
        return 1;
    }
    if (!br_cli_is(argv[*i], "--set")) return 0;
    const char *v = br_cli_value(argc, argv, i, "--set");
    if (!v) return -1;
    if (c->n_sets >= BR_MAX_SETS) {
        fprintf(stderr, "bevelrig: --set: at most %d overrides\n", BR_MAX_SETS);
        return -1;
    }
    c->sets[c->n_sets++] = v;
    return 1;
}

int br_cli_number(const char *opt, const char *v, double lo, double hi, double *out)
{
    char *end;
    errno = 0;
    double x = strtod(v, &end);
    if (end == v || *end != '\0' || errno == ERANGE || !isfinite(x) || x < lo || x > hi) {
        fprintf(stderr, "bevelrig: %s %s: expected a number in [%g, %g]\n", opt, v, lo, hi);
        return -1;
    }
    *out = x;
    return 0;
}

int br_cli_grid(const char *opt, const char *v, int *n1, int *n2, int nmin)
{
    char *end;
    long a = strtol(v, &end, 10), b = 0;
    int ok = end != v && (*end == 'x' || *end == 'X');
    if (ok) {
        const char *p = end + 1;
        b = strtol(p, &end, 10);
        ok = end != p && *end == '\0';
    }
    if (!ok || a < nmin || b < nmin || a > 2001 || b > 2001) {
        fprintf(stderr, "bevelrig: %s %s: expected NxM with N (lengthwise) and M (profile) in [%d, 2001]\n",
                opt, v, nmin);
        return -1;
    }
    *n1 = (int)a;
    *n2 = (int)b;
    return 0;
}

int br_cli_load_design(const br_cli_common *c, br_design *d)
{
    char err[BR_ERR_MAX];
    br_spec *s = br_malloc(1, sizeof *s, "the scene");
    int rc = br_spec_load(c->scene, c->sets, c->n_sets, s, err, sizeof err);
    for (int i = 0; rc == 0 && i < c->n_bumps; i++) rc = br_spec_add_bump(s, c->bumps[i], err, sizeof err);
    for (int i = 0; rc == 0 && i < c->n_devs; i++) rc = br_spec_set_deviation(s, c->devs[i], err, sizeof err);
    if (rc == 0) rc = br_design_compile(s, d, err, sizeof err);
    if (rc) fprintf(stderr, "%s\n", err);
    free(s);
    return rc;
}

int br_cli_out_check(const char *opt, const char *path)
{
    if (!strcmp(path, "-") || br_afile_check(path) == 0) return 0;
    if (!*path) fprintf(stderr, "bevelrig: %s '': expected a file path (or - for standard output)\n", opt);
    else fprintf(stderr, "bevelrig: %s %s: cannot write: %s\n", opt, path, strerror(errno));
    return -1;
}

int br_cli_out_open(br_cli_out *o, const char *path)
{
    memset(o, 0, sizeof *o);
    if (!path || strcmp(path, "-") == 0) { o->fp = stdout; return 0; }
    br_afile *f = &o->f;
    if (br_afile_open(f, path)) {
        fprintf(stderr, "bevelrig: %s: cannot write: %s\n", path, strerror(errno));
        return -1;
    }
    o->fp = f->fp;
    o->is_file = 1;
    return 0;
}

int br_cli_out_close(br_cli_out *o, int ok)
{
    if (!o->is_file) return fflush(stdout) == 0 ? 0 : -1;
    br_afile *f = &o->f;
    if (!ok) { br_afile_abort(f); return 0; }
    if (br_afile_commit(f)) {
        fprintf(stderr, "bevelrig: %s: write failed: %s\n", f->path, strerror(errno));
        return -1;
    }
    return 0;
}
