/* Output files written under a temporary name in the target's folder and renamed when complete,
   so an existing good file is never replaced by a half-written one.
   - A symlink is followed: its target is replaced, the link stays.
   - An existing file keeps its permission bits (and, as root, its owner); a new file gets
     0666 & ~umask, like fopen's.
   - The folder is fsynced after the rename, so the new name survives a crash.
   - SIGINT, SIGTERM, SIGHUP and SIGPIPE remove the temporaries of open outputs before the process
     dies of the signal (installed only where the signal's action is still the default; SIGKILL
     cannot be caught, and leaves NAME.tmpXXXXXX behind).
   - A device or a FIFO (/dev/null, a pipe) is written in place: renaming over it would replace
     the node itself. */
#ifndef BR_UTIL_AFILE_H
#define BR_UTIL_AFILE_H

#include <stdio.h>

typedef struct br_afile {
    FILE *fp;
    char path[1024];  /* the file written: the path given, or the end of its symlink chain */
    char tmp[1040];
    int direct;       /* the target is not a regular file (a device, a FIFO): written in place */
    int slot;         /* the temporary's entry in the signal-cleanup table, or -1 */
} br_afile;

/* Open `path` for writing through a temporary file. Returns 0, or -1 with errno set. */
int br_afile_open(br_afile *f, const char *path);
/* Flush, close and rename onto the target. Returns 0, or -1 (the temporary is removed). */
int br_afile_commit(br_afile *f);
/* Close and remove the temporary; the target is untouched. */
void br_afile_abort(br_afile *f);

/* Can `path` be an output (before any work is done)? 0, or -1 with errno set: ENOENT for an
   empty path or a missing folder, EISDIR for a folder, EACCES for a folder not writable (or a
   device or FIFO not writable: those are written in place, so their folder does not matter). */
int br_afile_check(const char *path);

#endif
