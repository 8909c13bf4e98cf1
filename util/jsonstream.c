/* Streaming one array of a JSON object. */
#include "util/jsonstream.h"

#include <stdlib.h>
#include <string.h>

/* root (small: the big array is not in it) printed with an empty array `key` added as its last
   member; *cut is the offset just after that array's "[" */
static char *print_with_placeholder(const cJSON *root, const char *key, size_t *cut)
{
    cJSON *tmp = cJSON_Duplicate(root, 1);
    if (!tmp || !cJSON_AddArrayToObject(tmp, key)) { cJSON_Delete(tmp); return NULL; }
    char *txt = cJSON_Print(tmp);
    cJSON_Delete(tmp);
    if (!txt) return NULL;
    char *p = strstr(txt, "[]"), *q;
    while (p && (q = strstr(p + 2, "[]"))) p = q; /* the last one: our array */
    if (!p || p[2 + strspn(p + 2, " \t\r\n")] != '}') { free(txt); return NULL; }
    *cut = (size_t)(p - txt) + 1;
    return txt;
}

int br_json_stream(FILE *fp, const cJSON *root, const char *key, long n, br_json_item_fn item, void *ctx)
{
    if (cJSON_GetObjectItemCaseSensitive(root, key)) return -1;
    size_t cut;
    char *txt = print_with_placeholder(root, key, &cut);
    if (!txt) return -1;
    int bad = fwrite(txt, 1, cut, fp) != cut;
    for (long i = 0; i < n && !bad; i++) {
        cJSON *it = item(i, ctx);
        char *s = it ? cJSON_PrintUnformatted(it) : NULL;
        cJSON_Delete(it);
        bad = !s || fprintf(fp, "%s\n%s", i ? "," : "", s) < 0;
        free(s);
    }
    bad |= fputs(txt + cut, fp) < 0 || fputc('\n', fp) == EOF;
    free(txt);
    return bad || ferror(fp) ? -1 : 0;
}
