/* Tar shards (util/shard.h): member names are always relative and sanitised; a shard round-trips;
   the same members give the same bytes; a failed or aborted shard leaves the target untouched and
   no temporary; a hostile tar (../, absolute, folders, symlinks, hard links, devices, duplicates,
   truncation) is refused naming the member, and reading writes nothing to disk. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp */
#include "util/shard.h"
#include "tests/test.h"

#include <archive.h>
#include <archive_entry.h>
#include <dirent.h>
#include <string.h>
#include <unistd.h>

static char g_dir[64], g_err[1024];

static const char *path_in(const char *name)
{
    static char p[2][256];
    static int k;
    k ^= 1;
    snprintf(p[k], sizeof p[k], "%s/%s", g_dir, name);
    return p[k];
}

static int count_files(void)
{
    DIR *d = opendir(g_dir);
    int n = 0;
    for (struct dirent *e; d && (e = readdir(d));) n += e->d_name[0] != '.';
    if (d) closedir(d);
    return n;
}

static unsigned char *slurp(const char *path, size_t *n)
{
    FILE *fp = fopen(path, "rb");
    static unsigned char buf[1 << 20];
    *n = fp ? fread(buf, 1, sizeof buf, fp) : 0;
    if (fp) fclose(fp);
    return buf;
}

static void test_names(void)
{
    const char *good[] = {"s000001.json", "a.te.npy", "k-1_x.pos3.png", "__index__.json", "A.B"};
    const char *bad[] = {"", ".json", "a", "a.", "a..b", "../x.json", "/etc/x.json", "a/b.json", "a b.json",
                         "a.j son", "\x01.json", "a.json/", "a\\b.json", "..", "a.json\n"};
    for (size_t i = 0; i < sizeof good / sizeof *good; i++) ENSURE(br_shard_name_ok(good[i]));
    for (size_t i = 0; i < sizeof bad / sizeof *bad; i++) {
        if (br_shard_name_ok(bad[i])) fprintf(stderr, "accepted bad name '%s'\n", bad[i]);
        ENSURE(!br_shard_name_ok(bad[i]));
    }
    char key[80], name[120];
    memset(key, 'k', 64); key[64] = 0;
    snprintf(name, sizeof name, "%s.json", key);
    ENSURE(br_shard_name_ok(name));      /* a 64-character key */
    memset(key, 'k', 65); key[65] = 0;
    snprintf(name, sizeof name, "%s.json", key);
    ENSURE(!br_shard_name_ok(name));     /* 65 */
    memset(name, 'e', 101); memcpy(name, "k.", 2); name[101] = 0;
    ENSURE(!br_shard_name_ok(name));     /* 101 bytes */
}

typedef struct seen { int n; char names[8][128]; size_t len[8]; unsigned char first[8]; } seen;

static int collect(const char *name, const unsigned char *data, size_t len, void *ctx)
{
    seen *s = ctx;
    if (s->n < 8) {
        snprintf(s->names[s->n], sizeof s->names[0], "%s", name);
        s->len[s->n] = len;
        s->first[s->n] = len ? data[0] : 0;
    }
    s->n++;
    return 0;
}

static int write_sample_shard(const char *path)
{
    br_shard_writer w;
    static unsigned char big[100000];
    for (size_t i = 0; i < sizeof big; i++) big[i] = (unsigned char)(i * 7);
    int rc = br_shard_open(&w, path, g_err, sizeof g_err);
    rc = rc ? rc : br_shard_add(&w, "s000001", "json", "{\"k\":1}", 7, g_err, sizeof g_err);
    rc = rc ? rc : br_shard_add(&w, "s000001", "te.npy", big, sizeof big, g_err, sizeof g_err);
    rc = rc ? rc : br_shard_add(&w, "s000002", "json", "", 0, g_err, sizeof g_err);
    return rc ? rc : br_shard_commit(&w, g_err, sizeof g_err);
}

static void test_round_trip_and_bytes(void)
{
    ENSURE(write_sample_shard(path_in("a.tar")) == 0);
    ENSURE(write_sample_shard(path_in("b.tar")) == 0);
    size_t na, nb;
    unsigned char *a = slurp(path_in("a.tar"), &na), ca[1 << 16];
    memcpy(ca, a, na < sizeof ca ? na : sizeof ca);
    unsigned char *b = slurp(path_in("b.tar"), &nb);
    ENSURE(na == nb && na > 100000 && memcmp(ca, b, na < sizeof ca ? na : sizeof ca) == 0); /* same bytes */
    seen s = {0};
    ENSURE(br_shard_read_file(path_in("a.tar"), collect, &s, g_err, sizeof g_err) == 0);
    ENSURE(s.n == 3 && !strcmp(s.names[0], "s000001.json") && !strcmp(s.names[1], "s000001.te.npy") &&
           !strcmp(s.names[2], "s000002.json"));
    ENSURE(s.len[0] == 7 && s.first[0] == '{' && s.len[1] == 100000 && s.first[1] == 0 && s.len[2] == 0);
    ENSURE(count_files() == 2);
    unlink(path_in("b.tar"));
}

static void test_writer_refusals(void)
{
    FILE *fp = fopen(path_in("old.tar"), "w");
    if (fp) { fputs("old", fp); fclose(fp); }
    br_shard_writer w;
    ENSURE(br_shard_open(&w, path_in("old.tar"), g_err, sizeof g_err) == 0);
    const char *keys[] = {"../evil", "/abs", "a/b", "a.b", "", "x y"};
    for (size_t i = 0; i < sizeof keys / sizeof *keys; i++) {
        ENSURE(br_shard_add(&w, keys[i], "json", "{}", 2, g_err, sizeof g_err) == 2);
        ENSURE(strstr(g_err, "expected a key of 1 to 64 characters") != NULL);
    }
    ENSURE(br_shard_add(&w, "ok", "../json", "{}", 2, g_err, sizeof g_err) == 2);
    ENSURE(w.n == 0);
    br_shard_abort(&w);
    size_t n;
    unsigned char *t = slurp(path_in("old.tar"), &n);
    ENSURE(n == 3 && !memcmp(t, "old", 3)); /* untouched */
    ENSURE(count_files() == 2);             /* a.tar, old.tar: no temporary */
    ENSURE(br_shard_open(&w, path_in("nowhere/x.tar"), g_err, sizeof g_err) == 2);
    ENSURE(strstr(g_err, "nowhere/x.tar: cannot write") != NULL);
}

/* a tar with one member made directly with libarchive (what a hostile or broken tool could write) */
static size_t hostile(unsigned char *buf, size_t cap, const char *name, int type, const char *link, int twice)
{
    struct archive *a = archive_write_new();
    size_t used = 0;
    archive_write_set_format_pax_restricted(a);
    archive_write_open_memory(a, buf, cap, &used);
    for (int k = 0; k <= twice; k++) {
        struct archive_entry *e = archive_entry_new();
        archive_entry_set_pathname(e, name);
        archive_entry_set_filetype(e, (unsigned)type);
        archive_entry_set_perm(e, 0644);
        if (link && type == AE_IFLNK) archive_entry_set_symlink(e, link);
        if (link && type == AE_IFREG) archive_entry_set_hardlink(e, link);
        archive_entry_set_size(e, type == AE_IFREG && !link ? 2 : 0);
        archive_write_header(a, e);
        if (type == AE_IFREG && !link) archive_write_data(a, "{}", 2);
        archive_entry_free(e);
    }
    archive_write_close(a);
    archive_write_free(a);
    return used;
}

static void expect_refused(const unsigned char *buf, size_t n, const char *says)
{
    seen s = {0};
    g_err[0] = 0;
    int rc = br_shard_read_memory("h.tar", buf, n, collect, &s, g_err, sizeof g_err);
    if (rc != 2 || !strstr(g_err, says)) fprintf(stderr, "rc %d, message '%s', want '%s'\n", rc, g_err, says);
    ENSURE(rc == 2 && strstr(g_err, says));
}

static void test_hostile_tars(void)
{
    static unsigned char buf[1 << 16];
    int before = count_files();
    expect_refused(buf, hostile(buf, sizeof buf, "../evil.json", AE_IFREG, NULL, 0), "member 1 (../evil.json): expected a name KEY.EXT");
    expect_refused(buf, hostile(buf, sizeof buf, "/etc/evil.json", AE_IFREG, NULL, 0), "member 1 (/etc/evil.json): expected a name");
    expect_refused(buf, hostile(buf, sizeof buf, "d/x.json", AE_IFREG, NULL, 0), "member 1 (d/x.json): expected a name");
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFLNK, "/etc/passwd", 0), "member 1 (x.json): a symlink, expected a regular file");
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFDIR, NULL, 0), "member 1 (x.json/): expected a name"); /* a folder */
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFIFO, NULL, 0), "member 1 (x.json): a FIFO, expected a regular file");
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFREG, "y.json", 0), "a hard link, expected a regular file");
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFCHR, NULL, 0), "a device, expected a regular file");
    expect_refused(buf, hostile(buf, sizeof buf, "x.json", AE_IFREG, NULL, 1), "member x.json: appears twice");
    char longname[300];
    memset(longname, 'a', 250); strcpy(longname + 250, ".json"); /* a pax long name */
    expect_refused(buf, hostile(buf, sizeof buf, longname, AE_IFREG, NULL, 0), "aaaa...): expected a name");
    size_t n = hostile(buf, sizeof buf, "x.json", AE_IFREG, NULL, 0);
    seen s = {0};
    ENSURE(br_shard_read_memory("h.tar", buf, n, collect, &s, g_err, sizeof g_err) == 0 && s.n == 1);
    expect_refused(buf, 513, "member 1 (x.json): truncated"); /* the header and 1 of the 2 data bytes */
    expect_refused(buf, 600, "member 2: expected a tar header: Truncated input"); /* no end-of-archive blocks */
    expect_refused((const unsigned char *)"not a tar at all, just text", 27, "h.tar:");
    /* an empty shard (only the end-of-archive blocks) is valid: found by fuzz_shard, where it made
       the duplicate check qsort a NULL array */
    static const unsigned char zeros[1024];
    s.n = 0;
    ENSURE(br_shard_read_memory("empty.tar", zeros, sizeof zeros, collect, &s, g_err, sizeof g_err) == 0 && s.n == 0);
    ENSURE(count_files() == before); /* reading wrote nothing */
}

int main(void)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/bevelrig-shard-XXXXXX");
    if (!mkdtemp(g_dir)) return 1;
    RUN(test_names);
    RUN(test_round_trip_and_bytes);
    RUN(test_writer_refusals);
    RUN(test_hostile_tars);
    unlink(path_in("a.tar"));
    unlink(path_in("old.tar"));
    rmdir(g_dir);
    return TEST_EXIT();
}
