/* Reading a contact-pattern map for `align` (docs/patterns.md): JSON with a pattern object
   {n_s1, n_s2, values} (values s1-major; the `marking_pattern` of `ltca --json` is preferred, else
   its `pattern` with `torque_gear_Nm`), or CSV with the header s1,s2,value on the cell-centre grid
   s1 = (i + 0.5)/n_s1, s2 = (j + 0.5)/n_s2, s1-major. Values are weights >= 0. */
#ifndef BR_RIGS_PATTERN_FILE_H
#define BR_RIGS_PATTERN_FILE_H

#include <stddef.h>

#define BR_PATFILE_MAX_BYTES (64u << 20) /* a pattern file is at most 64 MiB */
#define BR_PATFILE_MAX_N 1000            /* n_s1, n_s2 in [2, 1000] */

typedef struct br_pattern_map {
    int n1, n2;        /* cells lengthwise x profile */
    double *v;         /* n1 x n2 weights, s1-major (owned; br_pattern_map_free) */
    double torque;     /* N mm: the torque of an ltca `pattern`, else -1 */
} br_pattern_map;

/* Parse `len` bytes of `text` (need not be NUL-terminated) named `path` in messages. Returns 0,
   or 2 with "PATH[:LINE]: ...: expected ..." in err; the map is empty after a failure. */
int br_pattern_map_parse(const char *path, const char *text, size_t len, br_pattern_map *m, char *err, size_t err_sz);

/* Read and parse a file. Returns 0 or 2 (message in err). */
int br_pattern_map_read(const char *path, br_pattern_map *m, char *err, size_t err_sz);

void br_pattern_map_free(br_pattern_map *m);

#endif
