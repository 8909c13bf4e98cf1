/* Measured deviations: a small CSV reader, the per-tooth grid check, the bicubic fields and
   their evaluation with the half-cell extrapolation and one-cell taper (GEOMETRY.md §7.1). */
#include "contact/deviation.h"
#include "util/mem.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define LINE_MAX_CHARS 1024  /* one physical line, its newline not counted, NUL included */
#define SAME_TOL 1e-6        /* s values this close are one profile line / one node */
#define S_LO (-0.5)          /* points must lie near the active flank [0, 1] */
#define S_HI 1.5

static const char *const k_cols[2][4] = {{"tooth", "s1", "s2", "dev_um"},
                                         {"tooth", "R_mm", "Z_mm", "dev_um"}};

typedef struct dev_row {
    double s1, s2, dev;  /* s after the R-Z conversion; um */
    int tooth, line;     /* 1-based tooth, line in the file */
} dev_row;

typedef struct csv_rd {
    FILE *fp;
    const char *path;
    const br_chart *chart;
    int n_teeth;
    int line;            /* lines read so far */
    int rz;              /* 1: the R_mm, Z_mm form */
    int header_line;
    dev_row *rows;
    size_t n, cap;
    char *err;
    int err_sz, rc;
} csv_rd;

/* ---- messages ------------------------------------------------------------------------------ */

static int fail(csv_rd *r, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
static int fail(csv_rd *r, const char *fmt, ...)
{
    if (r->rc == 0 && r->err && r->err_sz > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(r->err, (size_t)r->err_sz, fmt, ap);
        va_end(ap);
    }
    r->rc = 2;
    return 2;
}

/* a field or line quoted in a message: its first QUOTE_MAX characters, "..." when longer (a
   1000-character field quoted whole would push the reason out of the caller's buffer) */
#define QUOTE_MAX 64
typedef struct quote { char s[QUOTE_MAX + 4]; } quote;

static const char *q(quote *b, const char *text)
{
    snprintf(b->s, sizeof b->s, "%.*s%s", QUOTE_MAX, text, strlen(text) > QUOTE_MAX ? "..." : "");
    return b->s;
}

/* ---- lines --------------------------------------------------------------------------------- */

/* One physical line without its newline or a trailing CR. 1 a line, 0 the end, -1 too long,
   -2 a NUL byte. A too-long line is read to its end so that the line count stays right. */
static int read_line(FILE *fp, char *buf, int cap)
{
    int n = 0, c, nul = 0, lng = 0;
    while ((c = getc(fp)) != EOF && c != '\n') {
        nul |= c == '\0';
        if (n < cap - 1)
            buf[n++] = (char)c;
        else
            lng = 1;
    }
    if (c == EOF && n == 0 && !lng)
        return 0;
    if (n > 0 && buf[n - 1] == '\r')
        n--;
    buf[n] = '\0';
    return lng ? -1 : nul ? -2 : 1;
}

static char *trim(char *t)
{
    while (isspace((unsigned char)*t))
        t++;
    size_t n = strlen(t);
    while (n > 0 && isspace((unsigned char)t[n - 1]))
        t[--n] = '\0';
    return t;
}

/* the next line that is neither blank nor a '#' comment, trimmed; NULL at the end or on error */
static char *next_line(csv_rd *r, char *buf)
{
    for (;;) {
        int k = read_line(r->fp, buf, LINE_MAX_CHARS);
        if (k == 0) {
            if (ferror(r->fp))
                fail(r, "%s: read error: %s", r->path, strerror(errno));
            return NULL;
        }
        if (r->line == INT_MAX) {
            fail(r, "%s: too many lines", r->path);
            return NULL;
        }
        r->line++;
        if (k == -1 || k == -2) {
            fail(r, k == -1 ? "%s:%d: line too long, expected at most 1023 characters"
                            : "%s:%d: NUL byte in line", r->path, r->line);
            return NULL;
        }
        char *t = trim(buf);
        if (r->line == 1 && strncmp(t, "\xEF\xBB\xBF", 3) == 0)
            t = trim(t + 3); /* UTF-8 byte-order mark */
        if (*t != '\0' && *t != '#')
            return t;
    }
}

/* split at commas into at most 4 trimmed fields; returns the number of fields */
static int split(char *t, char *f[4])
{
    int n = 0;
    for (char *p = t;; n++) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        if (n < 4)
            f[n] = trim(p);
        if (!comma)
            return n + 1;
        p = comma + 1;
    }
}

/* ---- header and rows ----------------------------------------------------------------------- */

static int is_header(char *f[4], int n, int form)
{
    if (n != 4)
        return 0;
    for (int i = 0; i < 4; i++)
        if (strcmp(f[i], k_cols[form][i]) != 0)
            return 0;
    return 1;
}

static int read_header(csv_rd *r, char *buf)
{
    char *t = next_line(r, buf), *f[4], copy[LINE_MAX_CHARS];
    quote qc;
    if (!t)
        return r->rc ? r->rc
                     : fail(r, "%s: no header, expected tooth,s1,s2,dev_um or "
                               "tooth,R_mm,Z_mm,dev_um", r->path);
    snprintf(copy, sizeof copy, "%s", t);
    int n = split(t, f);
    r->header_line = r->line;
    r->rz = is_header(f, n, 1);
    if (!r->rz && !is_header(f, n, 0))
        return fail(r, "%s:%d: %s: expected the header tooth,s1,s2,dev_um or "
                       "tooth,R_mm,Z_mm,dev_um", r->path, r->line, q(&qc, copy));
    if (r->rz && !r->chart)
        return fail(r, "%s:%d: the R_mm,Z_mm form needs the member's chart (none given)",
                    r->path, r->line);
    return 0;
}

/* a finite number of column `col` */
static int get_real(csv_rd *r, const char *v, int col, double *x)
{
    char *end;
    quote qv;
    *x = strtod(v, &end);
    if (end == v || *end != '\0' || strpbrk(v, "xXpP"))
        return fail(r, "%s:%d: %s = %s: expected a number", r->path, r->line, k_cols[r->rz][col],
                    q(&qv, v));
    if (!isfinite(*x))
        return fail(r, "%s:%d: %s = %s: expected a finite number", r->path, r->line,
                    k_cols[r->rz][col], q(&qv, v));
    return 0;
}

static int get_tooth(csv_rd *r, const char *v, int *tooth)
{
    char *end;
    quote qv;
    errno = 0;
    long x = strtol(v, &end, 10);
    if (end == v || *end != '\0' || errno == ERANGE || x < 1 || x > r->n_teeth)
        return fail(r, "%s:%d: tooth = %s: expected an integer in [1, %d]", r->path, r->line,
                    q(&qv, v), r->n_teeth);
    *tooth = (int)x;
    return 0;
}

/* (s1, s2) of the row's point, near the active flank */
static int get_s(csv_rd *r, char *f[4], double a, double b, dev_row *row)
{
    row->s1 = a;
    row->s2 = b;
    if (r->rz)
        br_chart_rz_to_s(r->chart, a, b, &row->s1, &row->s2);
    int ok1 = row->s1 >= S_LO && row->s1 <= S_HI, ok2 = row->s2 >= S_LO && row->s2 <= S_HI;
    quote q1, q2;
    if (ok1 && ok2)
        return 0;
    if (r->rz)
        return fail(r, "%s:%d: R_mm = %s, Z_mm = %s: expected a point near the active flank "
                       "(it maps to s1 = %g, s2 = %g, both must be in [-0.5, 1.5])",
                    r->path, r->line, q(&q1, f[1]), q(&q2, f[2]), row->s1, row->s2);
    return fail(r, "%s:%d: %s = %s: expected a number in [-0.5, 1.5] (the active flank is "
                   "[0, 1])", r->path, r->line, ok1 ? "s2" : "s1", q(&q1, ok1 ? f[2] : f[1]));
}

static int parse_row(csv_rd *r, char *t, dev_row *row)
{
    char *f[4];
    double a, b;
    quote qd;
    int n = split(t, f);
    if (n != 4)
        return fail(r, "%s:%d: %d columns, expected 4 (%s,%s,%s,%s)", r->path, r->line, n,
                    k_cols[r->rz][0], k_cols[r->rz][1], k_cols[r->rz][2], k_cols[r->rz][3]);
    if (get_tooth(r, f[0], &row->tooth) || get_real(r, f[1], 1, &a) ||
        get_real(r, f[2], 2, &b) || get_real(r, f[3], 3, &row->dev) || get_s(r, f, a, b, row))
        return r->rc;
    if (fabs(row->dev) > BR_DEV_MAX_UM)
        return fail(r, "%s:%d: dev_um = %s: expected a number in [-1000, 1000]", r->path,
                    r->line, q(&qd, f[3]));
    row->line = r->line;
    return 0;
}

static int push_row(csv_rd *r, const dev_row *row)
{
    if (r->n == BR_DEV_MAX_ROWS)
        return fail(r, "%s:%d: more than %d data rows, expected at most %d", r->path, r->line,
                    BR_DEV_MAX_ROWS, BR_DEV_MAX_ROWS);
    if (r->n == r->cap) {
        size_t cap = r->cap ? 2 * r->cap : 1024;
        r->rows = br_realloc(r->rows, cap, sizeof *r->rows, "deviation rows");
        r->cap = cap;
    }
    r->rows[r->n++] = *row;
    return 0;
}

static int read_rows(csv_rd *r)
{
    char buf[LINE_MAX_CHARS];
    if (read_header(r, buf))
        return r->rc;
    char *t;
    while ((t = next_line(r, buf)) != NULL) {
        dev_row row;
        if (parse_row(r, t, &row) || push_row(r, &row))
            return r->rc;
    }
    if (r->rc == 0 && r->n == 0)
        fail(r, "%s:%d: no data rows after the header", r->path, r->header_line);
    return r->rc;
}

/* ---- the grid of one tooth ----------------------------------------------------------------- */

static int cmp_tooth_s1(const void *pa, const void *pb)
{
    const dev_row *a = pa, *b = pb;
    if (a->tooth != b->tooth)
        return a->tooth < b->tooth ? -1 : 1;
    if (a->s1 != b->s1)
        return a->s1 < b->s1 ? -1 : 1;
    return (a->line > b->line) - (a->line < b->line);
}

static int cmp_s2(const void *pa, const void *pb)
{
    const dev_row *a = pa, *b = pb;
    if (a->s2 != b->s2)
        return a->s2 < b->s2 ? -1 : 1;
    return (a->line > b->line) - (a->line < b->line);
}

/* one tooth's rows p[0..n): profile lines start at p[start[i]], i < n_lines (start[n_lines] = n) */
typedef struct tooth_grid {
    dev_row *p;
    int n, n_lines, n_pts, first_line;
    int *start;
} tooth_grid;

/* cut into profile lines (s1 within SAME_TOL of the line's first), each sorted by s2 */
static void cut_lines(tooth_grid *g)
{
    g->n_lines = 0;
    g->first_line = INT_MAX;
    for (int k = 0; k < g->n; k++) {
        if (k == 0 || g->p[k].s1 - g->p[g->start[g->n_lines - 1]].s1 > SAME_TOL)
            g->start[g->n_lines++] = k;
        if (g->p[k].line < g->first_line)
            g->first_line = g->p[k].line;
    }
    g->start[g->n_lines] = g->n;
    for (int i = 0; i < g->n_lines; i++)
        qsort(g->p + g->start[i], (size_t)(g->start[i + 1] - g->start[i]), sizeof *g->p, cmp_s2);
}

static int line_first_row(const tooth_grid *g, int i)
{
    int best = INT_MAX;
    for (int k = g->start[i]; k < g->start[i + 1]; k++)
        if (g->p[k].line < best)
            best = g->p[k].line;
    return best;
}

static int check_duplicates(csv_rd *r, const tooth_grid *g)
{
    for (int i = 0; i < g->n_lines; i++)
        for (int k = g->start[i] + 1; k < g->start[i + 1]; k++) {
            const dev_row *a = &g->p[k - 1], *b = &g->p[k];
            if (b->s2 - a->s2 > SAME_TOL)
                continue;
            const dev_row *later = a->line > b->line ? a : b, *first = later == a ? b : a;
            return fail(r, "%s:%d: tooth %d, s1 = %g, s2 = %g: duplicate point, first given on "
                           "line %d", r->path, later->line, later->tooth, later->s1, later->s2,
                        first->line);
        }
    return 0;
}

/* every profile line with the first line's count and s2 values */
static int check_grid(csv_rd *r, tooth_grid *g)
{
    const dev_row *ref = g->p;
    g->n_pts = g->start[1];
    for (int i = 1; i < g->n_lines; i++) {
        const dev_row *q = g->p + g->start[i];
        int m = g->start[i + 1] - g->start[i];
        if (m != g->n_pts)
            return fail(r, "%s:%d: tooth %d: the points do not form a grid: profile line s1 = %g "
                           "has %d points, profile line s1 = %g has %d", r->path,
                        line_first_row(g, i), q->tooth, q->s1, m, ref->s1, g->n_pts);
        for (int j = 0; j < m; j++)
            if (fabs(q[j].s2 - ref[j].s2) > SAME_TOL)
                return fail(r, "%s:%d: tooth %d: the points do not form a grid: s2 = %g of "
                               "profile line s1 = %g is not an s2 of profile line s1 = %g",
                            r->path, q[j].line, q->tooth, q[j].s2, q->s1, ref->s1);
    }
    if (g->n_lines < 4 || g->n_pts < 4)
        return fail(r, "%s:%d: tooth %d: %d profile lines x %d points, expected at least 4 x 4",
                    r->path, g->first_line, ref->tooth, g->n_lines, g->n_pts);
    return 0;
}

/* a profile line's node: its smallest s1, where cut_lines started it. Why not the s1 of any one
   of its points (they were sorted by s2 since): a line's points may spread over SAME_TOL, so two
   such nodes could come as close as 1e-16, and the spline between them would reach 1e15 um. The
   starts of consecutive lines are more than SAME_TOL apart. */
static double line_s1(const tooth_grid *g, int i)
{
    double s1 = g->p[g->start[i]].s1;
    for (int k = g->start[i] + 1; k < g->start[i + 1]; k++)
        if (g->p[k].s1 < s1)
            s1 = g->p[k].s1;
    return s1;
}

/* sample coordinates along one direction: each cell at 8 steps, and the half-cell bands beyond the
   end nodes (where the spline extrapolates) at 4; returns the count (at most 8 (n - 1) + 9) */
static int lattice(const double *x, int n, double *u)
{
    int k = 0;
    double lo = x[1] - x[0], hi = x[n - 1] - x[n - 2];
    for (int m = 4; m > 0; m--) u[k++] = x[0] - 0.125 * m * lo;
    for (int i = 0; i < n - 1; i++)
        for (int m = 0; m < 8; m++) u[k++] = x[i] + (x[i + 1] - x[i]) * m / 8.0;
    for (int m = 0; m <= 4; m++) u[k++] = x[n - 1] + 0.125 * m * hi;
    return k;
}

/* The field must stay within BR_DEV_MAX_UM where it is not tapered (the measured box and half a
   cell beyond): profile lines very close together with different values make the not-a-knot
   spline overshoot (1e-6 apart: about 9e4 um), and that is a bad file, not a deviation. */
static int check_overshoot(csv_rd *r, const tooth_grid *g, const br_bicubic_nu *sp)
{
    double *u1 = br_malloc(8 * (size_t)sp->n1 + 9, sizeof(double), "a deviation check");
    double *u2 = br_malloc(8 * (size_t)sp->n2 + 9, sizeof(double), "a deviation check");
    int m1 = lattice(sp->x1, sp->n1, u1), m2 = lattice(sp->x2, sp->n2, u2), bad = 0;
    double worst = 0, at[2] = {0, 0};
    for (int i = 0; i < m1; i++)
        for (int j = 0; j < m2; j++) {
            double v = br_bicubic_nu_eval(sp, u1[i], u2[j], NULL, NULL);
            if (!(fabs(v) <= fabs(worst))) { worst = v; at[0] = u1[i]; at[1] = u2[j]; }
        }
    free(u1);
    free(u2);
    if (!(fabs(worst) <= BR_DEV_MAX_UM))
        bad = fail(r, "%s:%d: tooth %d: the interpolated deviation reaches %.4g um at s1 %.6g, s2 %.6g: expected "
                      "within +-%g um (nodes too close together for their values make the spline overshoot)",
                   r->path, g->first_line, g->p->tooth, worst, at[0], at[1], BR_DEV_MAX_UM);
    return bad;
}

/* nodes: each line's first s1, the first line's s2 */
static int build_tooth(csv_rd *r, const tooth_grid *g, br_bicubic_nu *sp)
{
    int n1 = g->n_lines, n2 = g->n_pts;
    double *x = br_malloc((size_t)n1 + n2 + (size_t)n1 * n2, sizeof(double), "a deviation grid");
    double *x2 = x + n1, *f = x2 + n2;
    for (int i = 0; i < n1; i++) {
        x[i] = line_s1(g, i);
        for (int j = 0; j < n2; j++)
            f[i * n2 + j] = g->p[g->start[i] + j].dev;
    }
    for (int j = 0; j < n2; j++)
        x2[j] = g->p[j].s2;
    int bad = br_bicubic_nu_build(sp, n1, n2, x, x2, f);
    free(x);
    if (bad)
        return fail(r, "%s:%d: tooth %d: cannot build the spline (nodes too close, or out of "
                       "memory)", r->path, g->first_line, g->p->tooth);
    if (check_overshoot(r, g, sp)) {
        br_bicubic_nu_free(sp);
        return r->rc;
    }
    return 0;
}

static int make_tooth(csv_rd *r, dev_row *p, int n, int *start, br_bicubic_nu *sp)
{
    tooth_grid g = {.p = p, .n = n, .start = start};
    cut_lines(&g);
    if (check_duplicates(r, &g) || check_grid(r, &g))
        return r->rc;
    return build_tooth(r, &g, sp);
}

static int make_teeth(csv_rd *r, br_devfield *out)
{
    int *start = br_malloc((size_t)r->n + 1, sizeof(int), "deviation teeth");
    qsort(r->rows, r->n, sizeof *r->rows, cmp_tooth_s1);
    for (size_t a = 0, b; a < r->n && r->rc == 0; a = b) {
        for (b = a; b < r->n && r->rows[b].tooth == r->rows[a].tooth; b++)
            ;
        if (make_tooth(r, r->rows + a, (int)(b - a), start, &out->tooth[r->rows[a].tooth - 1]) ==
            0)
            out->n_measured++;
    }
    free(start);
    return r->rc;
}

/* ---- entry points -------------------------------------------------------------------------- */

static int check_args(csv_rd *r, const char *path, int n_teeth, br_devfield *out)
{
    if (!out)
        return fail(r, "%s: no field to fill (out is NULL)", path ? path : "(null)");
    if (!path || !*path)
        return fail(r, "(deviations): no CSV file given");
    if (n_teeth < 1 || n_teeth > BR_DEV_MAX_TEETH)
        return fail(r, "%s: %d teeth, expected 1..%d", path, n_teeth, BR_DEV_MAX_TEETH);
    return 0;
}

int br_dev_load_csv(const char *path, const br_chart *chart, int n_teeth, br_devfield *out,
                    char *err, int err_sz)
{
    csv_rd r = {.path = path, .chart = chart, .n_teeth = n_teeth, .err = err, .err_sz = err_sz};
    if (err && err_sz > 0)
        err[0] = '\0';
    if (out)
        memset(out, 0, sizeof *out);
    if (check_args(&r, path, n_teeth, out))
        return r.rc;
    r.fp = fopen(path, "r");
    if (!r.fp)
        return fail(&r, "%s: cannot open: %s", path, strerror(errno));
    out->tooth = br_calloc((size_t)n_teeth, sizeof *out->tooth, "deviation teeth");
    out->n_teeth = n_teeth;
    if (r.rc == 0 && read_rows(&r) == 0)
        make_teeth(&r, out);
    fclose(r.fp);
    free(r.rows);
    if (r.rc)
        br_dev_free(out);
    return r.rc;
}

void br_dev_free(br_devfield *f)
{
    if (!f)
        return;
    for (int k = 0; f->tooth && k < f->n_teeth; k++)
        br_bicubic_nu_free(&f->tooth[k]);
    free(f->tooth);
    memset(f, 0, sizeof *f);
}

int br_dev_has_tooth(const br_devfield *f, int tooth)
{
    return f && f->tooth && tooth >= 1 && tooth <= f->n_teeth && f->tooth[tooth - 1].n1 > 0;
}

/* taper factor along one direction, and the coordinate clamped to the half-cell-widened box */
static double taper(const double *x, int n, double s, double *sc)
{
    double d = 0.0, lo_cell = x[1] - x[0], hi_cell = x[n - 1] - x[n - 2];
    *sc = s;
    if (s < x[0]) {
        d = (x[0] - s) / lo_cell;
        if (d > 0.5)
            *sc = x[0] - 0.5 * lo_cell;
    } else if (s > x[n - 1]) {
        d = (s - x[n - 1]) / hi_cell;
        if (d > 0.5)
            *sc = x[n - 1] + 0.5 * hi_cell;
    }
    return d <= 0.5 ? 1.0 : d >= 1.5 ? 0.0 : 1.5 - d;
}

double br_dev_eval_um(const br_devfield *f, int tooth, double s1, double s2)
{
    if (!br_dev_has_tooth(f, tooth))
        return 0.0;
    const br_bicubic_nu *sp = &f->tooth[tooth - 1];
    double c1, c2;
    double w = taper(sp->x1, sp->n1, s1, &c1) * taper(sp->x2, sp->n2, s2, &c2);
    if (w == 0.0)
        return 0.0;
    return w * br_bicubic_nu_eval(sp, c1, c2, NULL, NULL);
}
