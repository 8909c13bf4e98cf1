/* JSON output whose one large array is written item by item, so that memory stays that of one item
   however long the array (a 2001 x 2001 flank grid, a hunting cycle): cJSON formats everything, but
   the whole tree never exists at once. */
#ifndef BR_UTIL_JSONSTREAM_H
#define BR_UTIL_JSONSTREAM_H

#include <cjson/cJSON.h>
#include <stdio.h>

/* The item i of the array (a new cJSON the writer deletes), or NULL to stop with an error. */
typedef cJSON *(*br_json_item_fn)(long i, void *ctx);

/* Write `root` (formatted as cJSON_Print does) followed by the array `key` of n items, as the last
   member of root. `root` must not hold `key`. Returns 0, or -1 on an item or write error. */
int br_json_stream(FILE *fp, const cJSON *root, const char *key, long n, br_json_item_fn item, void *ctx);

#endif
