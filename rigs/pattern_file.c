/* Contact-pattern maps from JSON (ltca output) or CSV. */
#define _POSIX_C_SOURCE 200809L
#include "rigs/pattern_file.h"

#include <cjson/cJSON.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "util/mem.h"

#define GRID_TOL 1e-4 /* CSV s1, s2 against the cell centres */

static int fail(br_pattern_map *m, char *err, size_t err_sz, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
    br_pattern_map_free(m);
    return 2;
}

void br_pattern_map_free(br_pattern_map *m)
{
    free(m->v);
    m->v = NULL;
    m->n1 = m->n2 = 0;
}

static int grid_size(const cJSON *x, int *n)
{
    if (!cJSON_IsNumber(x)) return -1;
    double v = x->valuedouble;
    if (!(v >= 2 && v <= BR_PATFILE_MAX_N) || v != floor(v)) return -1;
    *n = (int)v;
    return 0;
}

static int json_map(const char *path, const cJSON *o, br_pattern_map *m, char *err, size_t err_sz)
{
    const cJSON *v = cJSON_GetObjectItem(o, "values");
    if (grid_size(cJSON_GetObjectItem(o, "n_s1"), &m->n1) || grid_size(cJSON_GetObjectItem(o, "n_s2"), &m->n2))
        return fail(m, err, err_sz, "%s: pattern: expected integers n_s1, n_s2 in [2, %d]", path, BR_PATFILE_MAX_N);
    int n = m->n1 * m->n2;
    if (!cJSON_IsArray(v) || cJSON_GetArraySize(v) != n)
        return fail(m, err, err_sz, "%s: pattern: values: expected an array of n_s1 x n_s2 = %d numbers", path, n);
    m->v = br_malloc((size_t)n, sizeof(double), "a pattern map");
    int k = 0;
    const cJSON *e;
    cJSON_ArrayForEach(e, v) {
        if (!cJSON_IsNumber(e) || !isfinite(e->valuedouble) || e->valuedouble < 0)
            return fail(m, err, err_sz, "%s: pattern: value %d: expected a finite number >= 0", path, k + 1);
        m->v[k++] = e->valuedouble;
    }
    return 0;
}

static int parse_json(const char *path, const char *text, size_t len, br_pattern_map *m, char *err, size_t err_sz)
{
    const char *end = NULL;
    cJSON *root = cJSON_ParseWithLengthOpts(text, len, &end, 0);
    if (!root) {
        size_t at = end && end >= text ? (size_t)(end - text) : 0;
        return fail(m, err, err_sz, "%s: not valid JSON at byte %zu", path, at);
    }
    const cJSON *o = cJSON_GetObjectItem(root, "marking_pattern"), *t = cJSON_GetObjectItem(root, "torque_gear_Nm");
    if (!o && (o = cJSON_GetObjectItem(root, "pattern"))) {
        if (!cJSON_IsNumber(t) || !(t->valuedouble >= 0 && t->valuedouble <= 1e5)) {
            cJSON_Delete(root);
            return fail(m, err, err_sz, "%s: a pressure pattern needs torque_gear_Nm in [0, 1e5]", path);
        }
        m->torque = t->valuedouble * 1e3;
    }
    int rc = json_map(path, o && cJSON_IsObject(o) ? o : root, m, err, err_sz);
    cJSON_Delete(root);
    return rc;
}

/* one CSV data row "s1,s2,value" (no other text); line is NUL-terminated */
static int csv_row(const char *line, double x[3])
{
    const char *p = line;
    for (int k = 0; k < 3; k++) {
        char *e;
        errno = 0;
        x[k] = strtod(p, &e);
        if (e == p || errno == ERANGE || !isfinite(x[k])) return -1;
        p = e;
        if (k < 2 && *p++ != ',') return -1;
    }
    while (*p == ' ' || *p == '\t' || *p == '\r') p++;
    return *p ? -1 : 0;
}

typedef struct csv_ctx {
    const char *path;
    double (*row)[3];
    int n, cap;
} csv_ctx;

static int csv_rows(csv_ctx *c, const char *text, size_t len, br_pattern_map *m, char *err, size_t err_sz)
{
    char line[256];
    int lineno = 0;
    for (size_t i = 0; i < len;) {
        size_t j = i;
        while (j < len && text[j] != '\n') j++;
        size_t l = j - i;
        lineno++;
        if (l >= sizeof line)
            return fail(m, err, err_sz, "%s:%d: line longer than %zu characters", c->path, lineno, sizeof line - 1);
        memcpy(line, text + i, l);
        line[l] = 0;
        i = j + 1;
        if (lineno == 1) {
            if (strncmp(line, "s1,s2,value", 11) || line[11 + strspn(line + 11, " \t\r")])
                return fail(m, err, err_sz, "%s:1: expected the header s1,s2,value", c->path);
            continue;
        }
        if (line[strspn(line, " \t\r")] == 0) continue; /* blank line */
        if (c->n == c->cap) {
            c->cap = c->cap ? 2 * c->cap : 1024;
            c->row = br_realloc(c->row, (size_t)c->cap, sizeof *c->row, "pattern rows");
        }
        if (c->n >= BR_PATFILE_MAX_N * BR_PATFILE_MAX_N || csv_row(line, c->row[c->n]) || c->row[c->n][2] < 0)
            return fail(m, err, err_sz, "%s:%d: expected s1,s2,value with finite numbers and value >= 0 (at most %d rows)",
                        c->path, lineno, BR_PATFILE_MAX_N * BR_PATFILE_MAX_N);
        c->n++;
    }
    if (lineno == 0) return fail(m, err, err_sz, "%s:1: expected the header s1,s2,value", c->path);
    return 0;
}

/* the rows must be the cell centres, s1-major */
static int csv_grid(const csv_ctx *c, br_pattern_map *m, char *err, size_t err_sz)
{
    int n2 = 0;
    while (n2 < c->n && c->row[n2][0] == c->row[0][0]) n2++;
    if (c->n < 4 || n2 < 2 || c->n % n2 || c->n / n2 < 2 || n2 > BR_PATFILE_MAX_N || c->n / n2 > BR_PATFILE_MAX_N)
        return fail(m, err, err_sz, "%s: %d rows: expected an s1-major grid of n_s1 x n_s2 rows, both in [2, %d]", c->path,
                    c->n, BR_PATFILE_MAX_N);
    m->n1 = c->n / n2;
    m->n2 = n2;
    for (int k = 0; k < c->n; k++) {
        int i = k / n2, j = k % n2;
        double e1 = (i + 0.5) / m->n1, e2 = (j + 0.5) / n2;
        if (fabs(c->row[k][0] - e1) > GRID_TOL || fabs(c->row[k][1] - e2) > GRID_TOL)
            return fail(m, err, err_sz, "%s: data row %d: s1 %.6g, s2 %.6g: expected the cell centre %.6g, %.6g of a %d x %d grid",
                        c->path, k + 1, c->row[k][0], c->row[k][1], e1, e2, m->n1, n2);
    }
    m->v = br_malloc((size_t)c->n, sizeof(double), "a pattern map");
    for (int k = 0; k < c->n; k++) m->v[k] = c->row[k][2];
    return 0;
}

static int parse_csv(const char *path, const char *text, size_t len, br_pattern_map *m, char *err, size_t err_sz)
{
    csv_ctx c = {path, NULL, 0, 0};
    int rc = csv_rows(&c, text, len, m, err, err_sz);
    if (!rc) rc = csv_grid(&c, m, err, err_sz);
    free(c.row);
    return rc;
}

int br_pattern_map_parse(const char *path, const char *text, size_t len, br_pattern_map *m, char *err, size_t err_sz)
{
    memset(m, 0, sizeof *m);
    m->torque = -1;
    if (memchr(text, 0, len)) return fail(m, err, err_sz, "%s: a NUL byte: expected a JSON or CSV text file", path);
    size_t i = 0;
    while (i < len && (text[i] == ' ' || text[i] == '\n' || text[i] == '\t' || text[i] == '\r')) i++;
    return i < len && text[i] == '{' ? parse_json(path, text, len, m, err, err_sz) : parse_csv(path, text, len, m, err, err_sz);
}

int br_pattern_map_read(const char *path, br_pattern_map *m, char *err, size_t err_sz)
{
    memset(m, 0, sizeof *m);
    FILE *fp = fopen(path, "rb");
    if (!fp) return fail(m, err, err_sz, "%s: cannot open: %s", path, strerror(errno));
    char *buf = br_malloc(BR_PATFILE_MAX_BYTES + 1, 1, "a pattern file");
    size_t n = fread(buf, 1, BR_PATFILE_MAX_BYTES + 1, fp);
    int bad = ferror(fp);
    fclose(fp);
    int rc = bad ? fail(m, err, err_sz, "%s: cannot read: %s", path, strerror(errno))
             : n > BR_PATFILE_MAX_BYTES ? fail(m, err, err_sz, "%s: larger than %u bytes: expected a pattern file", path, BR_PATFILE_MAX_BYTES)
                                        : br_pattern_map_parse(path, buf, n, m, err, err_sz);
    free(buf);
    return rc;
}
