/* One gear set through every analysis step (tests only): loader, blank design, flanks, TCA at a
   misalignment, backlash coefficients, inverse TCA (optional), loaded TCA at light load. Each step
   must give a finite result or a named error (a message, never "nan"); the first error stops the
   set. Shared by test_random_gearsets and test_extremes. */
#ifndef BR_TESTS_PIPELINE_H
#define BR_TESTS_PIPELINE_H

#include <math.h>
#include <string.h>

#include "contact/inverse.h"
#include "contact/ltca.h"
#include "scenes/design.h"
#include "tests/test.h"

enum { BR_PIPE_LOAD, BR_PIPE_BLANK, BR_PIPE_FLANKS, BR_PIPE_TCA, BR_PIPE_LTCA, BR_PIPE_STEPS, BR_PIPE_OK = -1 };

typedef struct br_pipe_opts {
    br_misalign mis;
    int n1, n2;            /* flank grid (default 41 x 21) */
    int inverse;           /* also the inverse TCA to the mean point */
    double torque_gear;    /* N mm for the loaded TCA (default 1e3) */
} br_pipe_opts;

static inline br_pipe_opts br_pipe_default_opts(void)
{
    br_pipe_opts o = {{0, 0, 0, 0}, 41, 21, 0, 1e3};
    return o;
}

typedef struct br_pipe {
    int failed;            /* BR_PIPE_* step that gave a named error, or BR_PIPE_OK */
    char err[BR_ERR_MAX];
    double te_pp;          /* unloaded TE p-p, rad */
    int line_contact;
    int n_edge;            /* TCA samples in edge contact */
    int n_extrap;          /* TCA samples in contact on an extrapolated flank zone (a warning) */
    int inv_status;        /* BR_INV_* when the inverse ran, else -1 */
    double ltca_te_pp;     /* rad, NAN when the loaded TCA failed */
} br_pipe;

static int br_pipe_finite_tca(const br_tca_result *r)
{
    int ok = isfinite(r->te_pp);
    for (int k = 0; k < r->n; k++)
        if (r->s[k].pair != -2) ok &= isfinite(r->s[k].te) && isfinite(r->s[k].c.s1) && isfinite(r->s[k].c.s2);
    return ok;
}

/* a named error: a message without NaN in it */
static inline void br_pipe_named(const char *err)
{
    ENSURE(strlen(err) > 0 && !strstr(err, "nan"));
}

static void br_pipe_analyse(const br_gearset *gs, const br_pipe_opts *po, br_pipe *p)
{
    static br_tca_result tr;
    static br_ltca_result lr;
    br_tca_opts o = br_tca_default_opts();
    o.n_pos = 21;
    o.mis = po->mis;
    if (br_tca_run(gs, &o, &tr)) { p->failed = BR_PIPE_TCA; snprintf(p->err, sizeof p->err, "no contact"); return; }
    ENSURE(br_pipe_finite_tca(&tr));
    p->te_pp = tr.te_pp;
    p->line_contact = tr.line_contact;
    p->n_extrap = tr.n_extrap;
    p->n_edge = tr.n_edge;
    if (tr.n_extrap) ENSURE(tr.warnings > 0 && strstr(tr.warning, "extrapolated"));
    br_backlash_lin bl;
    ENSURE(br_backlash_linear(gs, &bl) == 0 && isfinite(bl.cV) && isfinite(bl.cH) && isfinite(bl.cJ));
    if (po->inverse) {
        br_inverse_opts io = br_inverse_default_opts();
        io.max_iter = 8;
        br_inverse_result v;
        int st = br_inverse_solve(gs, &bl, &io, 0.5, 0.5, NULL, &v);
        ENSURE(st == 0 || strlen(v.msg) > 0);
        if (v.status != BR_INV_NO_CONTACT) ENSURE(isfinite(v.dV) && isfinite(v.dH) && isfinite(v.dJ));
        p->inv_status = v.status;
    }
    br_ltca_opts lo = br_ltca_default_opts();
    lo.n_pos = 5; lo.n_strips = 11; lo.n_cells = 7; lo.torque_gear = po->torque_gear; lo.mis = po->mis;
    if (br_ltca_run(gs, &lo, &lr) == 0) {
        ENSURE(isfinite(lr.te_pp) && isfinite(lr.max_q));
        p->ltca_te_pp = lr.te_pp;
    } else {
        p->failed = BR_PIPE_LTCA;
        snprintf(p->err, sizeof p->err, "%s", lr.warning);
        br_pipe_named(p->err);
    }
    br_ltca_free(&lr);
}

/* run scene text `text` (with --set overrides) through every step */
static void br_pipe_run(const char *text, const char *const *sets, int n_sets, const br_pipe_opts *po, br_pipe *p)
{
    static br_spec s;
    static br_design d;
    static br_gearset gs;
    memset(p, 0, sizeof *p);
    p->failed = BR_PIPE_OK;
    p->inv_status = -1;
    p->ltca_te_pp = NAN;
    p->failed = br_spec_load_string(text, "pipe.ini", sets, n_sets, &s, p->err, sizeof p->err) ? BR_PIPE_LOAD
                : br_design_compile(&s, &d, p->err, sizeof p->err)                           ? BR_PIPE_BLANK
                : br_gearset_build(&gs, &d, po->n1, po->n2, 3, p->err, sizeof p->err)        ? BR_PIPE_FLANKS
                                                                                             : BR_PIPE_OK;
    if (p->failed != BR_PIPE_OK) {
        br_pipe_named(p->err);
        if (p->failed == BR_PIPE_FLANKS) br_gearset_free(&gs);
        return;
    }
    br_pipe_analyse(&gs, po, p);
    br_gearset_free(&gs);
}

#endif
