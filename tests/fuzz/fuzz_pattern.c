/* libFuzzer harness: the contact-pattern reader of `align` (JSON or CSV, rigs/pattern_file.h).
   The input is parsed as a buffer (not NUL-terminated). A map that loads must have its sizes in
   range and finite weights >= 0; an error must leave the map empty and carry a whole message. */
#include <math.h>

#include "rigs/pattern_file.h"
#include "tests/fuzz/fuzz_util.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char err[BR_ERR_MAX] = "";
    br_pattern_map m;
    int rc = br_pattern_map_parse("fuzz.pattern", (const char *)data, size, &m, err, sizeof err);
    br_fuzz_check_rc("br_pattern_map_parse", rc, 2, 2, err);
    if (rc == 0) {
        if (m.n1 < 2 || m.n2 < 2 || m.n1 > BR_PATFILE_MAX_N || m.n2 > BR_PATFILE_MAX_N || !m.v)
            br_fuzz_die("br_pattern_map_parse", "loaded a map of size out of range");
        for (long k = 0; k < (long)m.n1 * m.n2; k++)
            if (!isfinite(m.v[k]) || m.v[k] < 0)
                br_fuzz_die("br_pattern_map_parse", "loaded a weight that is not finite and >= 0");
        if (!(m.torque == -1 || (m.torque >= 0 && m.torque <= 1e8)))
            br_fuzz_die("br_pattern_map_parse", "torque out of range");
    } else if (m.v || m.n1 || m.n2) {
        br_fuzz_die("br_pattern_map_parse", "data left in the map after an error");
    }
    br_pattern_map_free(&m);
    br_pattern_map_free(&m); /* safe twice */
    return 0;
}
