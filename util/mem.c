/* Checked allocation with a replaceable out-of-memory handler. */
#include "util/mem.h"

#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

static void default_oom(size_t bytes, const char *what)
{
    char b[32];
    fprintf(stderr, "bevelrig: out of memory: cannot allocate %s (%zu bytes) for %s\n",
            br_mem_str((double)bytes, b, sizeof b), bytes, what ? what : "?");
    exit(2);
}

static br_oom_handler oom = default_oom;

br_oom_handler br_set_oom_handler(br_oom_handler h)
{
    br_oom_handler old = oom;
    oom = h ? h : default_oom;
    return old;
}

size_t br_mem_bytes(size_t n, size_t size)
{
    if (size && n > SIZE_MAX / size) return SIZE_MAX;
    return n * size;
}

_Noreturn void br_out_of_memory(size_t bytes, const char *what)
{
    oom(bytes, what);
    exit(2); /* a handler that returned */
}

static void *failed(size_t bytes, const char *what)
{
    br_out_of_memory(bytes, what);
}

void *br_malloc(size_t n, size_t size, const char *what)
{
    size_t b = br_mem_bytes(n, size);
    if (b == SIZE_MAX) return failed(b, what);
    void *p = malloc(b ? b : 1);
    return p ? p : failed(b, what);
}

void *br_calloc(size_t n, size_t size, const char *what)
{
    size_t b = br_mem_bytes(n, size);
    if (b == SIZE_MAX) return failed(b, what);
    void *p = calloc(b ? b : 1, 1);
    return p ? p : failed(b, what);
}

void *br_realloc(void *p, size_t n, size_t size, const char *what)
{
    size_t b = br_mem_bytes(n, size);
    if (b == SIZE_MAX) return failed(b, what);
    void *q = realloc(p, b ? b : 1);
    return q ? q : failed(b, what);
}

const char *br_mem_str(double bytes, char *buf, size_t buf_sz)
{
    static const char *unit[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
    int u = 0;
    while (bytes >= 1000.0 && u < 6) { bytes /= 1000.0; u++; }
    snprintf(buf, buf_sz, u ? "%.3g %s" : "%.0f %s", bytes, unit[u]);
    return buf;
}
