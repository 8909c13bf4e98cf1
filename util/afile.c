/* Temporary-then-rename output files. */
#define _POSIX_C_SOURCE 200809L
#include "util/afile.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* ---- temporaries removed on a fatal signal ------------------------------------------------- */

#define N_SLOTS 16
static char g_tmp[N_SLOTS][1040];
static volatile sig_atomic_t g_used[N_SLOTS];
static const int k_signals[] = {SIGINT, SIGTERM, SIGHUP, SIGPIPE};

static void on_signal(int sig)
{
    for (int i = 0; i < N_SLOTS; i++)
        if (g_used[i]) unlink(g_tmp[i]); /* async-signal-safe */
    signal(sig, SIG_DFL);
    raise(sig);
}

static void install_handlers(void)
{
    static int done;
    if (done) return;
    done = 1;
    for (size_t k = 0; k < sizeof k_signals / sizeof k_signals[0]; k++) {
        struct sigaction old, sa;
        if (sigaction(k_signals[k], NULL, &old) || old.sa_handler != SIG_DFL) continue; /* the program's own */
        memset(&sa, 0, sizeof sa);
        sa.sa_handler = on_signal;
        sigemptyset(&sa.sa_mask);
        sigaction(k_signals[k], &sa, NULL);
    }
}

static int slot_take(const char *tmp)
{
    install_handlers();
    for (int i = 0; i < N_SLOTS; i++)
        if (!g_used[i]) {
            memcpy(g_tmp[i], tmp, sizeof g_tmp[i]);
            g_used[i] = 1; /* after the name is complete */
            return i;
        }
    return -1;
}

static void slot_release(int i)
{
    if (i >= 0) g_used[i] = 0;
}

/* ---- paths ---------------------------------------------------------------------------------- */

/* the end of the symlink chain from `path` (which need not exist) */
static int resolve(const char *path, char *out, size_t n)
{
    if (strlen(path) >= n) { errno = ENAMETOOLONG; return -1; }
    strcpy(out, path);
    for (int hop = 0; hop < 40; hop++) {
        struct stat st;
        if (lstat(out, &st) != 0 || !S_ISLNK(st.st_mode)) return 0;
        char link[1024];
        ssize_t k = readlink(out, link, sizeof link - 1);
        if (k < 0) return -1;
        link[k] = 0;
        char *slash = strrchr(out, '/');
        size_t dir = link[0] == '/' || !slash ? 0 : (size_t)(slash - out) + 1; /* relative to the link's folder */
        if (dir + (size_t)k >= n) { errno = ENAMETOOLONG; return -1; }
        memmove(out + dir, link, (size_t)k + 1);
    }
    errno = ELOOP;
    return -1;
}

/* the folder of `path` ("." when it has none) */
static void folder_of(const char *path, char *dir, size_t n)
{
    const char *slash = strrchr(path, '/');
    if (!slash) { snprintf(dir, n, "."); return; }
    size_t len = slash == path ? 1 : (size_t)(slash - path);
    snprintf(dir, n, "%.*s", (int)len, path);
}

/* the process umask, read without changing it where /proc tells it (no window for other threads) */
static mode_t process_umask(void)
{
    FILE *fp = fopen("/proc/self/status", "r");
    char line[256];
    unsigned m;
    while (fp && fgets(line, sizeof line, fp))
        if (sscanf(line, "Umask: %o", &m) == 1) { fclose(fp); return (mode_t)m; }
    if (fp) fclose(fp);
    mode_t um = umask(022);
    umask(um);
    return um;
}

int br_afile_check(const char *path)
{
    char real[1024], dir[1024];
    struct stat st;
    if (!path || !*path) { errno = ENOENT; return -1; }
    if (resolve(path, real, sizeof real)) return -1;
    if (stat(real, &st) == 0) {
        if (S_ISDIR(st.st_mode)) { errno = EISDIR; return -1; }
        if (!S_ISREG(st.st_mode)) return access(real, W_OK); /* a device or FIFO is written in place */
    }
    folder_of(real, dir, sizeof dir);
    if (stat(dir, &st) != 0) return -1;
    if (!S_ISDIR(st.st_mode)) { errno = ENOTDIR; return -1; }
    return access(dir, W_OK) == 0 ? 0 : -1;
}

/* ---- the file ------------------------------------------------------------------------------- */

static int open_direct(br_afile *f)
{
    f->direct = 1;
    f->fp = fopen(f->path, "w");
    return f->fp ? 0 : -1;
}

int br_afile_open(br_afile *f, const char *path)
{
    memset(f, 0, sizeof *f);
    f->slot = -1;
    if (resolve(path, f->path, sizeof f->path)) return -1;
    struct stat st;
    int exists = stat(f->path, &st) == 0;
    if (exists && S_ISDIR(st.st_mode)) { errno = EISDIR; return -1; }
    if (exists && !S_ISREG(st.st_mode)) return open_direct(f); /* /dev/null, a FIFO, a terminal */
    snprintf(f->tmp, sizeof f->tmp, "%s.tmpXXXXXX", f->path);
    int fd = mkstemp(f->tmp);
    if (fd < 0) return -1;
    f->slot = slot_take(f->tmp);
    if (exists) {
        fchmod(fd, st.st_mode & 07777);
        if (geteuid() == 0 && fchown(fd, st.st_uid, st.st_gid)) { /* best effort: the mode is kept anyway */ }
    } else {
        fchmod(fd, 0666 & ~process_umask());
    }
    f->fp = fdopen(fd, "w");
    if (!f->fp) { int e = errno; close(fd); br_afile_abort(f); errno = e; return -1; }
    return 0;
}

static void sync_folder(const char *path)
{
    char dir[1024];
    folder_of(path, dir, sizeof dir);
    int fd = open(dir, O_RDONLY | O_DIRECTORY);
    if (fd >= 0) { fsync(fd); close(fd); } /* some file systems refuse: the rename itself stands */
}

int br_afile_commit(br_afile *f)
{
    if (!f->fp) return -1;
    if (f->direct) {
        int bad = ferror(f->fp) || fclose(f->fp) != 0;
        f->fp = NULL;
        return bad ? -1 : 0;
    }
    int bad = ferror(f->fp) || fflush(f->fp) != 0 || fsync(fileno(f->fp)) != 0;
    bad |= fclose(f->fp) != 0;
    f->fp = NULL;
    if (bad || rename(f->tmp, f->path) != 0) {
        int e = errno;
        br_afile_abort(f);
        errno = e;
        return -1;
    }
    slot_release(f->slot);
    f->slot = -1;
    f->tmp[0] = 0;
    sync_folder(f->path);
    return 0;
}

void br_afile_abort(br_afile *f)
{
    if (f->fp) fclose(f->fp);
    f->fp = NULL;
    if (!f->direct && f->tmp[0]) unlink(f->tmp);
    f->tmp[0] = 0;
    slot_release(f->slot);
    f->slot = -1;
}
