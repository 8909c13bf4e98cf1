/* Tar shards of a dataset (DESIGN.md, output formats: WebDataset-style, libarchive). A member is
   named KEY.EXT: KEY 1..64 characters of [A-Za-z0-9_-] (the sample), EXT one or more
   dot-separated parts of [A-Za-z0-9_-] (json, te.npy, pos3.png), the whole name at most 100
   bytes. Such a name is always relative, has no folder, no "..", no control character: a shard
   can hold nothing that lands outside the folder it is unpacked into.

   Writing: the shard goes through util/afile (temporary name, renamed when complete, removed on a
   signal), members in the order added, with fixed metadata (mode 0644, mtime 0, uid/gid 0, no
   user names): the same members give the same bytes.

   Reading: only regular-file members with valid names, each at most BR_SHARD_MAX_MEMBER bytes,
   at most BR_SHARD_MAX_MEMBERS of them, no name twice; anything else (a symlink, a folder, a
   hard link, "../x", "/etc/x", "a/b.json", a device) is an error naming the member. Nothing is
   written to disk by the reader. */
#ifndef BR_UTIL_SHARD_H
#define BR_UTIL_SHARD_H

#include <stddef.h>

#include "util/afile.h"

#define BR_SHARD_MAX_KEY 64
#define BR_SHARD_MAX_NAME 100
#define BR_SHARD_MAX_MEMBER (256u << 20) /* bytes of one member */
#define BR_SHARD_MAX_MEMBERS 1000000

/* 1 when `name` is a valid member name KEY.EXT (rules above), else 0 */
int br_shard_name_ok(const char *name);

typedef struct br_shard_writer {
    br_afile f;
    struct archive *a;
    long n;                /* members written */
} br_shard_writer;

/* Returns 0, or 2 with "PATH: reason" in err. */
int br_shard_open(br_shard_writer *w, const char *path, char *err, size_t err_sz);
/* Add member KEY.EXT with len bytes. Returns 0, or 2 (a bad name: nothing written; a write error). */
int br_shard_add(br_shard_writer *w, const char *key, const char *ext, const void *data, size_t len, char *err,
                 size_t err_sz);
/* Finish and rename into place. Returns 0, or 2 (the temporary is removed, the target untouched). */
int br_shard_commit(br_shard_writer *w, char *err, size_t err_sz);
/* Drop the shard: the target is untouched. */
void br_shard_abort(br_shard_writer *w);

/* Called for each member in order; return 0 to go on, nonzero to stop (returned by the reader). */
typedef int (*br_shard_member_fn)(const char *name, const unsigned char *data, size_t len, void *ctx);

/* Read a shard from memory (`label` names it in messages) or a file. Returns 0, 2 with
   "LABEL: member N (NAME): reason" in err, or the callback's nonzero value. */
int br_shard_read_memory(const char *label, const void *buf, size_t len, br_shard_member_fn fn, void *ctx, char *err,
                         size_t err_sz);
int br_shard_read_file(const char *path, br_shard_member_fn fn, void *ctx, char *err, size_t err_sz);

#endif
