/* Checked allocation. Every heap block of the library comes from here, so that a size overflow or a
   failed allocation is reported with its size and purpose instead of crashing later on NULL
   (STYLE.md tier 3: a replaceable handler, like MuJoCo's mju_malloc/mju_error). The default handler
   prints "bevelrig: out of memory: cannot allocate 790 MB (790000000 bytes) for WHAT" to stderr
   and exits with status 2 (the input asked for more than this machine gives). An embedding
   program may install its own handler; it must not return (exit, or longjmp out): if it does,
   the process exits with 2. Every block is released with free(). */
#ifndef BR_UTIL_MEM_H
#define BR_UTIL_MEM_H

#include <stddef.h>

typedef void (*br_oom_handler)(size_t bytes, const char *what);

/* Install a handler (NULL restores the default); returns the previous one. */
br_oom_handler br_set_oom_handler(br_oom_handler h);

/* n elements of `size` bytes: malloc / calloc / realloc with the product checked for overflow.
   Never returns NULL. n == 0 gives a unique one-byte block, so that callers need not
   special-case empty arrays. */
void *br_malloc(size_t n, size_t size, const char *what);
void *br_calloc(size_t n, size_t size, const char *what);
void *br_realloc(void *p, size_t n, size_t size, const char *what);

/* Report an allocation that failed elsewhere (a library's own, e.g. libarchive's) through the
   handler: does not return. */
_Noreturn void br_out_of_memory(size_t bytes, const char *what);

/* Bytes of n elements of `size`, or SIZE_MAX on overflow: for limits checked before allocating. */
size_t br_mem_bytes(size_t n, size_t size);

/* Human-readable size ("3.21 GB") into buf; returns buf. */
const char *br_mem_str(double bytes, char *buf, size_t buf_sz);

#endif
