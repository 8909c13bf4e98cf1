/* libFuzzer harness: the tar-shard reader (util/shard.h), from memory. Every member handed to the
   callback must have a valid relative name (no folder, no "..") and fit in the input; the reader
   returns 0 or 2 with a whole message. */
#include "util/shard.h"
#include "tests/fuzz/fuzz_util.h"

static int check_member(const char *name, const unsigned char *data, size_t len, void *ctx)
{
    size_t size = *(const size_t *)ctx;
    if (!br_shard_name_ok(name) || strchr(name, '/') || strstr(name, ".."))
        br_fuzz_die("br_shard_read_memory", "handed a member with an unsafe name");
    if (len > size || (len && !data))
        br_fuzz_die("br_shard_read_memory", "handed a member larger than the input");
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[BR_ERR_MAX] = "";
    int rc = br_shard_read_memory("fuzz.tar", data, size, check_member, &size, err, sizeof err);
    br_fuzz_check_rc("br_shard_read_memory", rc, 2, 2, err);
    return 0;
}
