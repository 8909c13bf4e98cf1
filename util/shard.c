/* Tar shards through libarchive: sanitised member names, fixed metadata, strict reading. */
#define _POSIX_C_SOURCE 200809L
#include "util/shard.h"

#include <archive.h>
#include <archive_entry.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "util/mem.h"

static int failf(char *err, size_t err_sz, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
    return 2;
}

/* ---- names ---------------------------------------------------------------------------------- */

static int word_char(char c)
{
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

/* a run of word characters of length in [1, max], ending at '\0' or '.'; returns its length or 0 */
static size_t word(const char *s, size_t max)
{
    size_t n = 0;
    while (word_char(s[n])) n++;
    return n >= 1 && n <= max && (s[n] == '\0' || s[n] == '.') ? n : 0;
}

static int ext_ok(const char *ext)
{
    if (!*ext) return 0;
    for (;;) {
        size_t n = word(ext, BR_SHARD_MAX_NAME);
        if (!n) return 0;
        if (!ext[n]) return 1;
        ext += n + 1; /* past the dot: an empty part (a trailing or double dot) fails above */
    }
}

int br_shard_name_ok(const char *name)
{
    if (!name || strlen(name) > BR_SHARD_MAX_NAME) return 0;
    size_t k = word(name, BR_SHARD_MAX_KEY);
    return k && name[k] == '.' && ext_ok(name + k + 1);
}

/* ---- writing -------------------------------------------------------------------------------- */

int br_shard_open(br_shard_writer *w, const char *path, char *err, size_t err_sz)
{
    memset(w, 0, sizeof *w);
    if (br_afile_open(&w->f, path)) return failf(err, err_sz, "%s: cannot write: %s", path, strerror(errno));
    if (!(w->a = archive_write_new())) br_out_of_memory(sizeof(void *), "a tar writer");
    if (archive_write_set_format_ustar(w->a) != ARCHIVE_OK || archive_write_open_FILE(w->a, w->f.fp) != ARCHIVE_OK) {
        int rc = failf(err, err_sz, "%s: cannot start the tar shard: %s", path, archive_error_string(w->a));
        br_shard_abort(w);
        return rc;
    }
    return 0;
}

int br_shard_add(br_shard_writer *w, const char *key, const char *ext, const void *data, size_t len, char *err,
                 size_t err_sz)
{
    char name[BR_SHARD_MAX_NAME + 2];
    int n = snprintf(name, sizeof name, "%s.%s", key, ext);
    if (n < 0 || (size_t)n >= sizeof name || word(key, BR_SHARD_MAX_KEY) != strlen(key) || !br_shard_name_ok(name))
        return failf(err, err_sz, "%s: member key '%.64s', extension '%.32s': expected a key of 1 to %d characters of "
                     "A-Z a-z 0-9 _ - and dot-separated extension parts of the same, at most %d bytes in all",
                     w->f.path, key, ext, BR_SHARD_MAX_KEY, BR_SHARD_MAX_NAME);
    if (len > BR_SHARD_MAX_MEMBER)
        return failf(err, err_sz, "%s: member %s: %zu bytes, expected at most %u", w->f.path, name, len, BR_SHARD_MAX_MEMBER);
    struct archive_entry *e = archive_entry_new();
    archive_entry_set_pathname(e, name);
    archive_entry_set_size(e, (la_int64_t)len);
    archive_entry_set_filetype(e, AE_IFREG);
    archive_entry_set_perm(e, 0644);
    archive_entry_set_mtime(e, 0, 0);
    archive_entry_set_uid(e, 0);
    archive_entry_set_gid(e, 0);
    int bad = archive_write_header(w->a, e) != ARCHIVE_OK ||
              (len && archive_write_data(w->a, data, len) != (la_ssize_t)len);
    archive_entry_free(e);
    if (bad) return failf(err, err_sz, "%s: member %s: write failed: %s", w->f.path, name, archive_error_string(w->a));
    w->n++;
    return 0;
}

int br_shard_commit(br_shard_writer *w, char *err, size_t err_sz)
{
    int bad = archive_write_close(w->a) != ARCHIVE_OK;
    if (bad) failf(err, err_sz, "%s: cannot finish the tar shard: %s", w->f.path, archive_error_string(w->a));
    archive_write_free(w->a);
    w->a = NULL;
    if (bad) { br_afile_abort(&w->f); return 2; }
    if (br_afile_commit(&w->f)) return failf(err, err_sz, "%s: write failed: %s", w->f.path, strerror(errno));
    return 0;
}

void br_shard_abort(br_shard_writer *w)
{
    if (w->a) archive_write_free(w->a); /* closes the archive onto the temporary, which is removed next */
    w->a = NULL;
    br_afile_abort(&w->f);
}

/* ---- reading -------------------------------------------------------------------------------- */

typedef struct rd {
    const char *label;
    char *err;
    size_t err_sz;
    char (*names)[BR_SHARD_MAX_NAME + 1];
    long n, cap;
} rd;

static const char *kind(mode_t t)
{
    return t == AE_IFLNK ? "a symlink" : t == AE_IFDIR ? "a folder" : t == AE_IFCHR || t == AE_IFBLK ? "a device"
           : t == AE_IFIFO ? "a FIFO" : t == AE_IFSOCK ? "a socket" : "not a regular file";
}

/* the checks on one header; 0 or 2 */
static int check_entry(rd *r, struct archive_entry *e, size_t limit)
{
    const char *name = archive_entry_pathname(e);
    char q[80];
    snprintf(q, sizeof q, "%.64s%s", name ? name : "", name && strlen(name) > 64 ? "..." : "");
    if (r->n >= BR_SHARD_MAX_MEMBERS)
        return failf(r->err, r->err_sz, "%s: member %ld (%s): expected at most %d members", r->label, r->n + 1, q,
                     BR_SHARD_MAX_MEMBERS);
    if (!name || !br_shard_name_ok(name))
        return failf(r->err, r->err_sz, "%s: member %ld (%s): expected a name KEY.EXT of A-Z a-z 0-9 _ - (no folder, "
                     "no '..', at most %d bytes)", r->label, r->n + 1, q, BR_SHARD_MAX_NAME);
    if (archive_entry_hardlink(e) || archive_entry_filetype(e) != AE_IFREG)
        return failf(r->err, r->err_sz, "%s: member %ld (%s): %s, expected a regular file", r->label, r->n + 1, q,
                     archive_entry_hardlink(e) ? "a hard link" : kind(archive_entry_filetype(e)));
    la_int64_t size = archive_entry_size(e);
    if (!archive_entry_size_is_set(e) || size < 0 || (uint64_t)size > limit)
        return failf(r->err, r->err_sz, "%s: member %ld (%s): size %lld, expected at most %zu bytes", r->label, r->n + 1,
                     q, (long long)size, limit);
    if (r->n == r->cap) {
        r->cap = r->cap ? 2 * r->cap : 256;
        r->names = br_realloc(r->names, (size_t)r->cap, sizeof *r->names, "shard member names");
    }
    strcpy(r->names[r->n], name);
    return 0;
}

static int cmp_name(const void *a, const void *b) { return strcmp(a, b); }

static int check_unique(rd *r)
{
    if (r->n < 2) return 0; /* also: no names array at all (qsort of NULL is undefined) */
    qsort(r->names, (size_t)r->n, sizeof *r->names, cmp_name);
    for (long i = 1; i < r->n; i++)
        if (!strcmp(r->names[i], r->names[i - 1]))
            return failf(r->err, r->err_sz, "%s: member %s: appears twice, expected each name once", r->label, r->names[i]);
    return 0;
}

static int read_members(struct archive *a, rd *r, size_t limit, br_shard_member_fn fn, void *ctx)
{
    struct archive_entry *e;
    int st, rc = 0;
    while (!rc && (st = archive_read_next_header(a, &e)) == ARCHIVE_OK) {
        if ((rc = check_entry(r, e, limit))) break;
        size_t size = (size_t)archive_entry_size(e);
        unsigned char *buf = br_malloc(size, 1, "a shard member");
        la_ssize_t got = size ? archive_read_data(a, buf, size) : 0;
        if (got != (la_ssize_t)size)
            rc = failf(r->err, r->err_sz, "%s: member %ld (%s): truncated: %s", r->label, r->n + 1, r->names[r->n],
                       got < 0 ? archive_error_string(a) : "fewer bytes than its header says");
        else if (fn && (rc = fn(r->names[r->n], buf, size, ctx)))
            failf(r->err, r->err_sz, "%s: member %ld (%s): refused by the reader", r->label, r->n + 1, r->names[r->n]);
        free(buf);
        r->n++;
    }
    if (!rc && st != ARCHIVE_EOF)
        rc = failf(r->err, r->err_sz, "%s: member %ld: expected a tar header: %s", r->label, r->n + 1,
                   archive_error_string(a) ? archive_error_string(a) : "unreadable");
    return rc ? rc : check_unique(r);
}

static int read_with(struct archive *a, int opened, const char *label, size_t limit, br_shard_member_fn fn, void *ctx,
                     char *err, size_t err_sz)
{
    rd r = {label, err, err_sz, NULL, 0, 0};
    int rc = opened != ARCHIVE_OK ? failf(err, err_sz, "%s: not a tar shard: %s", label, archive_error_string(a))
                                  : read_members(a, &r, limit, fn, ctx);
    archive_read_free(a);
    free(r.names);
    return rc;
}

static struct archive *tar_reader(void)
{
    struct archive *a = archive_read_new();
    if (!a) br_out_of_memory(sizeof(void *), "a tar reader");
    archive_read_support_format_tar(a); /* tar only: no compression, no other format */
    return a;
}

int br_shard_read_memory(const char *label, const void *buf, size_t len, br_shard_member_fn fn, void *ctx, char *err,
                         size_t err_sz)
{
    struct archive *a = tar_reader();
    size_t limit = len < BR_SHARD_MAX_MEMBER ? len : BR_SHARD_MAX_MEMBER; /* a member cannot exceed its source */
    return read_with(a, archive_read_open_memory(a, buf, len), label, limit, fn, ctx, err, err_sz);
}

int br_shard_read_file(const char *path, br_shard_member_fn fn, void *ctx, char *err, size_t err_sz)
{
    struct stat st;
    if (stat(path, &st) != 0) return failf(err, err_sz, "%s: cannot open: %s", path, strerror(errno));
    if (!S_ISREG(st.st_mode)) return failf(err, err_sz, "%s: expected a tar shard file", path);
    struct archive *a = tar_reader();
    size_t limit = (uint64_t)st.st_size < BR_SHARD_MAX_MEMBER ? (size_t)st.st_size : BR_SHARD_MAX_MEMBER;
    return read_with(a, archive_read_open_filename(a, path, 65536), path, limit, fn, ctx, err, err_sz);
}
