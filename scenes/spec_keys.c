/* The scene-file schema: every section and key with its type, range and place in br_spec, and the
   validation of one key = value. The table is the single source of docs/scene-keys.md's ranges;
   keep the two in step. Keys and values are case-sensitive. */
#include "scenes/spec_keys.h"
#include "util/mem.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef enum { KT_REAL, KT_INT, KT_ENUM, KT_PATH } key_type;

typedef struct key_enum {
    const char *name;
    int value;
} key_enum;

typedef struct key_def {
    const char *name;
    key_type type;
    double lo, hi;            /* range (KT_REAL, KT_INT) */
    char lo_open, hi_open;    /* 1 = the bound itself is excluded */
    size_t off;               /* into br_spec, br_flank_settings_spec (flank sections) or
                                 br_bump_spec (bump sections) */
    const key_enum *names;    /* KT_ENUM: terminated by a NULL name */
    int required;
    size_t twin;              /* KT_REAL: a second field that gets the same value; 0 = none */
} key_def;

typedef struct sec_def {
    const char *name;
    const key_def *keys;
    int n;
    int member, side;         /* flank sections: BR_PINION|BR_GEAR, BR_DRIVE|BR_COAST; else -1 */
} sec_def;

enum { IN = 0, EX = 1 };      /* a bound is included / excluded */
enum { OPT = 0, REQ = 1 };

#define REAL(nm, fld, lc, a, b, hc, req) \
    { nm, KT_REAL, a, b, lc, hc, offsetof(br_spec, fld), NULL, req, 0 }
#define INT(nm, fld, a, b, req) { nm, KT_INT, a, b, IN, IN, offsetof(br_spec, fld), NULL, req, 0 }
#define ENUM(nm, fld, tab, req) { nm, KT_ENUM, 0, 0, IN, IN, offsetof(br_spec, fld), tab, req, 0 }
#define FREAL(nm, fld, lc, a, b, hc) \
    { nm, KT_REAL, a, b, lc, hc, offsetof(br_flank_settings_spec, fld), NULL, OPT, 0 }
#define PATH(nm, m, k)                                                                     \
    { nm, KT_PATH, 0, BR_PATH_MAX - 1, IN, IN, offsetof(br_spec, deviation_path[m][k]), NULL,  \
      OPT, 0 }
#define BREAL(nm, fld, lc, a, b, hc) \
    { nm, KT_REAL, a, b, lc, hc, offsetof(br_bump_spec, fld), NULL, OPT, 0 }
#define BENUM(nm, fld, tab) { nm, KT_ENUM, 0, 0, IN, IN, offsetof(br_bump_spec, fld), tab, OPT, 0 }

static const key_enum k_method[] = {
    {"0", BR_METHOD_SPIRAL}, {"1", BR_METHOD_HYPOID}, {NULL, 0}};
static const key_enum k_hand[] = {{"left", BR_HAND_LEFT}, {"right", BR_HAND_RIGHT}, {NULL, 0}};
static const key_enum k_taper[] = {{"standard", BR_TAPER_STANDARD}, {"uniform", BR_TAPER_UNIFORM},
                                   {"duplex", BR_TAPER_DUPLEX}, {"trl", BR_TAPER_TRL}, {NULL, 0}};
static const key_enum k_bool[] = {{"false", 0}, {"true", 1}, {NULL, 0}};
static const key_enum k_member[] = {{"gear", BR_GEAR}, {"pinion", BR_PINION}, {NULL, 0}};
static const key_enum k_side[] = {{"drive", BR_DRIVE}, {"coast", BR_COAST}, {NULL, 0}};
static const key_enum k_shape[] = {{"cosine", BR_BUMP_COSINE}, {"gauss", BR_BUMP_GAUSS},
                                   {NULL, 0}};

static const key_def k_pair[] = {
    ENUM("method", pair.method, k_method, REQ),
    REAL("shaft_angle_deg", pair.shaft_angle_deg, EX, 0, 180, EX, OPT),
    REAL("offset_mm", pair.offset_mm, IN, 0, 1000, IN, OPT),
    REAL("backlash_mm", pair.backlash_mm, IN, 0, 10, IN, OPT),
    REAL("backlash_normal_mm", pair.backlash_mm, IN, 0, 10, IN, OPT),
};
static const key_def k_pinion[] = {
    INT("teeth", pinion.teeth, 3, 200, REQ),
    ENUM("hand", pinion.hand, k_hand, REQ),
    REAL("spiral_angle_deg", pinion.spiral_angle_deg, IN, 0, 70, EX, REQ),
    REAL("face_width_mm", pinion.face_width_mm, EX, 0, 1000, IN, OPT),
};
static const key_def k_gear[] = {
    INT("teeth", gear.teeth, 3, 400, REQ),
    REAL("outer_pitch_diameter_mm", gear.outer_pitch_diameter_mm, EX, 0, 5000, IN, OPT),
    REAL("module_mm", gear.module_mm, EX, 0, 100, IN, OPT),
    REAL("face_width_mm", gear.face_width_mm, EX, 0, 1000, IN, REQ),
    REAL("addendum_angle_deg", gear.addendum_angle_deg, IN, 0, 20, IN, OPT),
    REAL("dedendum_angle_deg", gear.dedendum_angle_deg, IN, 0, 20, IN, OPT),
    ENUM("taper", gear.taper, k_taper, OPT),
};
static const key_def k_cutter[] = {
    REAL("radius_mm", cutter.radius_mm, EX, 0, 1000, IN, OPT),
};
static const key_def k_tooth[] = {
    REAL("pressure_angle_drive_deg", tooth.pressure_angle_drive_deg, EX, 0, 45, EX, OPT),
    REAL("pressure_angle_coast_deg", tooth.pressure_angle_coast_deg, EX, 0, 45, EX, OPT),
    REAL("limit_pressure_angle_factor", tooth.limit_pressure_angle_factor, IN, 0, 1, IN, OPT),
    REAL("addendum_factor", tooth.addendum_factor, EX, 0, 2, IN, OPT),
    REAL("dedendum_factor", tooth.dedendum_factor, EX, 0, 2.5, IN, OPT),
    REAL("profile_shift", tooth.profile_shift, IN, -1, 1, IN, OPT),
    REAL("thickness_factor", tooth.thickness_factor, IN, -0.5, 0.5, IN, OPT),
};
static const key_def k_easeoff[] = {
    REAL("profile_crowning_um", easeoff.profile_crowning_um, IN, 0, 1000, IN, OPT),
    REAL("lengthwise_crowning_um", easeoff.lengthwise_crowning_um, IN, 0, 1000, IN, OPT),
    REAL("bias_um", easeoff.bias_um, IN, -1000, 1000, IN, OPT),
};
static const key_def k_material[] = {
    REAL("youngs_modulus_GPa", material.youngs_modulus_GPa, EX, 0, 2000, IN, OPT),
    REAL("poisson_ratio", material.poisson_ratio, IN, 0, 0.5, EX, OPT),
};
/* in BR_SET_* bit order: key i sets bit 1 << i */
static const key_def k_flank[] = {
    FREAL("blade_point_radius_mm", blade_point_radius_mm, EX, 0, 1000, IN),
    FREAL("blade_angle_deg", blade_angle_deg, IN, 0, 45, IN),
    FREAL("edge_radius_mm", edge_radius_mm, IN, 0, 100, IN),
    FREAL("radial_setting_mm", radial_setting_mm, IN, 0, 1000, IN),
    FREAL("cradle_angle_deg", cradle_angle_deg, EX, -360, 360, EX),
    FREAL("swivel_deg", swivel_deg, EX, -360, 360, EX),
    FREAL("tilt_deg", tilt_deg, EX, -360, 360, EX),
    FREAL("machine_root_angle_deg", machine_root_angle_deg, EX, -360, 360, EX),
    FREAL("blank_offset_mm", blank_offset_mm, IN, -1000, 1000, IN),
    FREAL("sliding_base_mm", sliding_base_mm, IN, -1000, 1000, IN),
    FREAL("work_crossing_point_mm", work_crossing_point_mm, IN, -1000, 1000, IN),
    FREAL("ratio_of_roll", ratio_of_roll, EX, 0, 100, IN),
    FREAL("modified_roll_c2", modified_roll_c2, IN, -1000, 1000, IN),
    FREAL("modified_roll_c3", modified_roll_c3, IN, -1000, 1000, IN),
    {"formate", KT_ENUM, 0, 0, IN, IN, offsetof(br_flank_settings_spec, formate), k_bool, OPT, 0},
};

/* [deviations]: CSV paths, read later (contact/deviation.c) */
static const key_def k_deviations[] = {
    PATH("gear_drive", BR_GEAR, BR_DRIVE),
    PATH("gear_coast", BR_GEAR, BR_COAST),
    PATH("pinion_drive", BR_PINION, BR_DRIVE),
    PATH("pinion_coast", BR_PINION, BR_COAST),
};
/* [bump.N] and the --bump SPEC; the tooth's upper bound is the member's z (br_spec_finish) */
static const key_def k_bump[] = {
    BENUM("member", member, k_member),
    BENUM("side", side, k_side),
    {"tooth", KT_INT, 1, 400, IN, IN, offsetof(br_bump_spec, tooth), NULL, OPT, 0},
    BREAL("s1", s1, IN, 0, 1, IN),
    BREAL("s2", s2, IN, 0, 1, IN),
    BREAL("height_um", height_um, IN, -1000, 1000, IN),
    {"radius_mm", KT_REAL, 0, 100, EX, IN, offsetof(br_bump_spec, radius_l_mm), NULL, OPT,
     offsetof(br_bump_spec, radius_p_mm)},
    BREAL("radius_l_mm", radius_l_mm, EX, 0, 100, IN),
    BREAL("radius_p_mm", radius_p_mm, EX, 0, 100, IN),
    BENUM("shape", shape, k_shape),
};

#define N_OF(a) ((int)(sizeof(a) / sizeof((a)[0])))
static const sec_def k_bump_section = {"bump", k_bump, N_OF(k_bump), -1, -1};
static const sec_def k_sections[BR_SEC_BUMP] = {
    [BR_SEC_PAIR] = {"pair", k_pair, N_OF(k_pair), -1, -1},
    [BR_SEC_PINION] = {"pinion", k_pinion, N_OF(k_pinion), -1, -1},
    [BR_SEC_GEAR] = {"gear", k_gear, N_OF(k_gear), -1, -1},
    [BR_SEC_CUTTER] = {"cutter", k_cutter, N_OF(k_cutter), -1, -1},
    [BR_SEC_TOOTH] = {"tooth", k_tooth, N_OF(k_tooth), -1, -1},
    [BR_SEC_EASEOFF] = {"easeoff", k_easeoff, N_OF(k_easeoff), -1, -1},
    [BR_SEC_MATERIAL] = {"material", k_material, N_OF(k_material), -1, -1},
    [BR_SEC_GEAR_DRIVE] = {"gear.drive", k_flank, N_OF(k_flank), BR_GEAR, BR_DRIVE},
    [BR_SEC_GEAR_COAST] = {"gear.coast", k_flank, N_OF(k_flank), BR_GEAR, BR_COAST},
    [BR_SEC_PINION_DRIVE] = {"pinion.drive", k_flank, N_OF(k_flank), BR_PINION, BR_DRIVE},
    [BR_SEC_PINION_COAST] = {"pinion.coast", k_flank, N_OF(k_flank), BR_PINION, BR_COAST},
    [BR_SEC_DEVIATIONS] = {"deviations", k_deviations, N_OF(k_deviations), -1, -1},
};
_Static_assert(N_OF(k_flank) <= BR_SEC_KEYS_MAX, "raise BR_SEC_KEYS_MAX");
_Static_assert(N_OF(k_tooth) <= BR_SEC_KEYS_MAX, "raise BR_SEC_KEYS_MAX");
_Static_assert(N_OF(k_bump) <= BR_SEC_KEYS_MAX, "raise BR_SEC_KEYS_MAX");
_Static_assert(1u << (N_OF(k_flank) - 1) == BR_SET_FORMATE, "k_flank must follow BR_SET_* order");
_Static_assert(offsetof(br_bump_spec, radius_p_mm) != 0, "twin 0 means none");

static int is_bump(int sec) { return sec >= BR_SEC_BUMP && sec < BR_SEC_COUNT; }

/* the schema of a section index (every [bump.N] shares one) */
static const sec_def *sec_get(int sec)
{
    return is_bump(sec) ? &k_bump_section : &k_sections[sec];
}

/* "gear.drive", "bump.7" */
static const char *sec_name(int sec, char *buf, size_t n)
{
    if (!is_bump(sec))
        return k_sections[sec].name;
    snprintf(buf, n, "bump.%d", sec - BR_SEC_BUMP + 1);
    return buf;
}

/* keys that exclude each other; the second one given is the error (BR_SEC_BUMP: every bump) */
static const struct {
    int sec;
    const char *a, *b, *why;
} k_conflicts[] = {
    {BR_SEC_PAIR, "backlash_mm", "backlash_normal_mm",
     "only one of backlash_mm and backlash_normal_mm"},
    {BR_SEC_GEAR, "outer_pitch_diameter_mm", "module_mm",
     "only one of outer_pitch_diameter_mm and module_mm"},
    {BR_SEC_GEAR, "taper", "addendum_angle_deg",
     "either taper or addendum_angle_deg and dedendum_angle_deg, not both"},
    {BR_SEC_GEAR, "taper", "dedendum_angle_deg",
     "either taper or addendum_angle_deg and dedendum_angle_deg, not both"},
    {BR_SEC_BUMP, "radius_mm", "radius_l_mm", "only one of radius_mm and radius_l_mm"},
    {BR_SEC_BUMP, "radius_mm", "radius_p_mm", "only one of radius_mm and radius_p_mm"},
};

/* ---- messages ------------------------------------------------------------------------------ */

int br_spec_fail(br_spec_loader *ld, const char *fmt, ...)
{
    if (ld->rc == 0 && ld->err && ld->err_sz > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(ld->err, (size_t)ld->err_sz, fmt, ap);
        va_end(ap);
    }
    ld->rc = 2;
    return 2;
}

/* "a number in [0, 1)", "an integer in [3, 200]", "one of left, right", "a non-empty path ..." */
static void describe(const key_def *k, int finite, char *buf, size_t n)
{
    if (k->type == KT_ENUM) {
        size_t used = (size_t)snprintf(buf, n, "one of");
        for (int i = 0; k->names[i].name && used < n; i++)
            used += (size_t)snprintf(buf + used, n - used, "%s %s", i ? "," : "",
                                     k->names[i].name);
        return;
    }
    if (k->type == KT_PATH) {
        snprintf(buf, n, "a non-empty path of at most %g characters (with the scene's folder)",
                 k->hi);
        return;
    }
    snprintf(buf, n, "%s in %c%g, %g%c",
             k->type == KT_INT ? "an integer" : finite ? "a finite number" : "a number",
             k->lo_open ? '(' : '[', k->lo, k->hi, k->hi_open ? ')' : ']');
}

/* a bump's tooth beyond its member's count z */
static void describe_tooth(int member, int z, char *buf, size_t n)
{
    snprintf(buf, n, "an integer in [1, %d] (the %s has %d teeth)", z,
             member == BR_GEAR ? "gear" : "pinion", z);
}

static void key_list(const sec_def *s, char *buf, size_t n)
{
    size_t used = 0;
    buf[0] = '\0';
    for (int i = 0; i < s->n && used < n; i++)
        used += (size_t)snprintf(buf + used, n - used, "%s%s", i ? ", " : "", s->keys[i].name);
}

/* "on line 6", "by --set", or in a --bump SPEC "as item 2" */
static const char *where_text(const br_spec_loader *ld, int where, char *buf, size_t n)
{
    if (ld->items)
        snprintf(buf, n, "as item %d", where);
    else if (where > 0)
        snprintf(buf, n, "on line %d", where);
    else
        snprintf(buf, n, "by --set");
    return buf;
}

/* the message prefix of a key given earlier, with its value formatted from the spec */
static const char *where_prefix(const br_spec_loader *ld, const char *key, int where,
                                const char *value, char *buf, size_t n)
{
    char q[BR_QUOTE_BUF];
    if (where > 0)
        snprintf(buf, n, "%s:%d: %s = %s", ld->name, where, key, value);
    else if (where < 0)
        snprintf(buf, n, "--set %s", br_spec_quote(ld->sets[-where - 1], q));
    else
        snprintf(buf, n, "%s: %s = %s", ld->name, key, value);
    return buf;
}

const char *br_spec_quote(const char *text, char *buf)
{
    if (!text)
        text = "(null)";
    size_t n = strlen(text);
    snprintf(buf, BR_QUOTE_BUF, "%.*s%s", BR_QUOTE_MAX, text, n > BR_QUOTE_MAX ? "..." : "");
    return buf;
}

/* in the order of k_sections */
const char *br_spec_section_list(void)
{
    return "pair, pinion, gear, cutter, tooth, easeoff, material, "
           "gear.drive, gear.coast, pinion.drive, pinion.coast, deviations, bump.N (N = 1..64)";
}
_Static_assert(BR_MAX_BUMPS == 64, "update br_spec_section_list and docs/scene-keys.md");

/* "bump.N", N = 1..BR_MAX_BUMPS written without sign or leading zero; -1 otherwise */
static int bump_section(const char *name)
{
    if (strncmp(name, "bump.", 5) != 0)
        return -1;
    const char *d = name + 5;
    int n = 0, len = 0;
    while (isdigit((unsigned char)d[len]) && len < 3)
        n = n * 10 + (d[len++] - '0');
    if (len == 0 || d[len] != '\0' || d[0] == '0' || n < 1 || n > BR_MAX_BUMPS)
        return -1;
    return BR_SEC_BUMP + n - 1;
}

int br_spec_section_find(const char *name)
{
    if (!name)
        return -1;
    for (int i = 0; i < BR_SEC_BUMP; i++)
        if (strcmp(k_sections[i].name, name) == 0)
            return i;
    return bump_section(name);
}

void br_spec_section_mark(br_spec_loader *ld, int sec, int where)
{
    if (sec == BR_SEC_EASEOFF)
        ld->spec.easeoff.given = 1;
    if (is_bump(sec) && ld->bump_where[sec - BR_SEC_BUMP] == 0)
        ld->bump_where[sec - BR_SEC_BUMP] = where;
}

static int key_find(const sec_def *s, const char *key)
{
    for (int i = 0; i < s->n; i++)
        if (strcmp(s->keys[i].name, key) == 0)
            return i;
    return -1;
}

/* ---- values -------------------------------------------------------------------------------- */

/* 0 a finite number, 1 not a number, 2 not finite; decimal only (no hex) */
static int parse_real(const char *v, double *x)
{
    char *end;
    errno = 0;
    *x = strtod(v, &end);
    if (end == v || *end != '\0')
        return 1;
    if (!isfinite(*x))
        return 2;
    return strpbrk(v, "xXpP") ? 1 : 0;
}

static int in_range(const key_def *k, double x)
{
    int lo_ok = k->lo_open ? x > k->lo : x >= k->lo;
    int hi_ok = k->hi_open ? x < k->hi : x <= k->hi;
    return lo_ok && hi_ok;
}

/* the struct a key of section `sec` lives in */
static char *section_base(br_spec_loader *ld, int sec)
{
    const sec_def *s = sec_get(sec);
    if (is_bump(sec))
        return (char *)&ld->spec.bumps[sec - BR_SEC_BUMP];
    if (s->member >= 0)
        return (char *)&ld->spec.flank[s->member][s->side];
    return (char *)&ld->spec;
}

static int store_real(br_spec_loader *ld, char *base, const key_def *k, const char *v,
                      const char *prefix)
{
    char want[256];
    double x;
    int r = parse_real(v, &x);
    if (r != 0 || !in_range(k, x)) {
        describe(k, r == 2, want, sizeof want);
        return br_spec_fail(ld, "%s: expected %s", prefix, want);
    }
    if (x == 0.0)
        x = 0.0; /* -0 is 0 */
    memcpy(base + k->off, &x, sizeof x);
    if (k->twin)
        memcpy(base + k->twin, &x, sizeof x);
    return 0;
}

static int store_int(br_spec_loader *ld, char *base, const key_def *k, const char *v,
                     const char *prefix)
{
    char want[256], *end;
    errno = 0;
    long x = strtol(v, &end, 10);
    if (end == v || *end != '\0' || errno == ERANGE || !in_range(k, (double)x)) {
        describe(k, 0, want, sizeof want);
        return br_spec_fail(ld, "%s: expected %s", prefix, want);
    }
    int xi = (int)x;
    memcpy(base + k->off, &xi, sizeof xi);
    return 0;
}

static int store_enum(br_spec_loader *ld, char *base, const key_def *k, const char *v,
                      const char *prefix)
{
    char want[256];
    for (int i = 0; k->names[i].name; i++) {
        if (strcmp(k->names[i].name, v) == 0) {
            memcpy(base + k->off, &k->names[i].value, sizeof(int));
            return 0;
        }
    }
    describe(k, 0, want, sizeof want);
    return br_spec_fail(ld, "%s: expected %s", prefix, want);
}

/* a path of the file relative to the scene's folder; a --set value (or a scene read from a
   string) as given. Only its length is checked here: the file is read later. */
static int store_path(br_spec_loader *ld, char *base, const key_def *k, const char *v, int where,
                      const char *prefix)
{
    char want[256];
    const char *slash = strrchr(ld->spec.path, '/');
    size_t dir = where > 0 && v[0] != '/' && slash ? (size_t)(slash - ld->spec.path) + 1 : 0;
    size_t len = strlen(v);
    if (len == 0 || dir + len > (size_t)k->hi) {
        describe(k, 0, want, sizeof want);
        return br_spec_fail(ld, "%s: expected %s", prefix, want);
    }
    memmove(base + k->off, ld->spec.path, dir);
    memcpy(base + k->off + dir, v, len + 1);
    return 0;
}

static int store(br_spec_loader *ld, int sec, const key_def *k, const char *v, int where,
                 const char *prefix)
{
    char *base = section_base(ld, sec);
    switch (k->type) {
    case KT_REAL: return store_real(ld, base, k, v, prefix);
    case KT_INT: return store_int(ld, base, k, v, prefix);
    case KT_ENUM: return store_enum(ld, base, k, v, prefix);
    case KT_PATH: return store_path(ld, base, k, v, where, prefix);
    }
    return br_spec_fail(ld, "%s: internal error (key type)", prefix);
}

/* ---- one key ------------------------------------------------------------------------------- */

static int conflict_applies(int csec, int sec)
{
    return csec == sec || (csec == BR_SEC_BUMP && is_bump(sec));
}

static int check_conflicts(br_spec_loader *ld, int sec, const char *key, const char *prefix)
{
    char at[64];
    for (int c = 0; c < N_OF(k_conflicts); c++) {
        if (!conflict_applies(k_conflicts[c].sec, sec))
            continue;
        const char *other = strcmp(key, k_conflicts[c].a) == 0   ? k_conflicts[c].b
                            : strcmp(key, k_conflicts[c].b) == 0 ? k_conflicts[c].a
                                                                 : NULL;
        int j = other ? key_find(sec_get(sec), other) : -1;
        if (j >= 0 && ld->where[sec][j] != 0)
            return br_spec_fail(ld, "%s: expected %s, %s given %s", prefix, k_conflicts[c].why,
                                other, where_text(ld, ld->where[sec][j], at, sizeof at));
    }
    return 0;
}

static int unknown_key(br_spec_loader *ld, int sec, const char *prefix)
{
    char list[512], name[32];
    key_list(sec_get(sec), list, sizeof list);
    if (ld->items)
        return br_spec_fail(ld, "%s: unknown key, expected one of %s", prefix, list);
    return br_spec_fail(ld, "%s: unknown key in [%s], expected one of %s", prefix,
                        sec_name(sec, name, sizeof name), list);
}

int br_spec_key_apply(br_spec_loader *ld, int sec, const char *key, const char *value, int where,
                      const char *prefix)
{
    char at[64];
    if (sec < 0 || sec >= BR_SEC_COUNT)
        return br_spec_fail(ld, "%s: internal error (section)", prefix);
    const sec_def *s = sec_get(sec);
    int i = key_find(s, key);
    if (i < 0)
        return unknown_key(ld, sec, prefix);
    /* a --set may override a key of the file; the file itself may not repeat a key */
    if (where > 0 && ld->where[sec][i] > 0)
        return br_spec_fail(ld, "%s: duplicate, first given %s", prefix,
                            where_text(ld, ld->where[sec][i], at, sizeof at));
    if (store(ld, sec, &s->keys[i], value, where, prefix) ||
        check_conflicts(ld, sec, key, prefix))
        return ld->rc;
    ld->where[sec][i] = where;
    br_spec_section_mark(ld, sec, where);
    return 0;
}

/* ---- after all keys ------------------------------------------------------------------------ */

static int given(const br_spec_loader *ld, int sec, const char *key)
{
    int i = key_find(sec_get(sec), key);
    return i >= 0 ? ld->where[sec][i] : 0;
}

static int check_required(br_spec_loader *ld)
{
    char want[256];
    for (int sec = 0; sec < BR_SEC_BUMP; sec++) { /* no bump key is required */
        const sec_def *s = &k_sections[sec];
        for (int i = 0; i < s->n; i++) {
            if (!s->keys[i].required || ld->where[sec][i])
                continue;
            describe(&s->keys[i], 0, want, sizeof want);
            return br_spec_fail(ld, "%s: [%s] %s: missing, expected %s", ld->name, s->name,
                                s->keys[i].name, want);
        }
    }
    return 0;
}

static int check_gear_size(br_spec_loader *ld)
{
    if (given(ld, BR_SEC_GEAR, "outer_pitch_diameter_mm") || given(ld, BR_SEC_GEAR, "module_mm"))
        return 0;
    return br_spec_fail(ld, "%s: [gear] outer_pitch_diameter_mm or module_mm: missing, expected "
                            "exactly one of them", ld->name);
}

static int check_angles(br_spec_loader *ld)
{
    char at[64];
    int wa = given(ld, BR_SEC_GEAR, "addendum_angle_deg");
    int wd = given(ld, BR_SEC_GEAR, "dedendum_angle_deg");
    if ((wa != 0) == (wd != 0))
        return 0;
    return br_spec_fail(ld, "%s: [gear] %s: missing, expected together with %s (given %s)",
                        ld->name, wa ? "dedendum_angle_deg" : "addendum_angle_deg",
                        wa ? "addendum_angle_deg" : "dedendum_angle_deg",
                        where_text(ld, wa ? wa : wd, at, sizeof at));
}

static int check_teeth(br_spec_loader *ld)
{
    char pre[BR_ERR_MAX], val[32];
    int z1 = ld->spec.pinion.teeth, z2 = ld->spec.gear.teeth;
    if (z2 >= z1)
        return 0;
    snprintf(val, sizeof val, "%d", z2);
    where_prefix(ld, "teeth", given(ld, BR_SEC_GEAR, "teeth"), val, pre, sizeof pre);
    return br_spec_fail(ld, "%s: expected an integer in [%d, 400] (no fewer than the pinion's %d "
                            "teeth)", pre, z1, z1);
}

/* module_mm x gear teeth is the outer pitch diameter: the same (0, 5000] mm as that key */
static int check_module_diameter(br_spec_loader *ld)
{
    char pre[BR_ERR_MAX], val[32];
    const br_spec *s = &ld->spec;
    int w = given(ld, BR_SEC_GEAR, "module_mm");
    double de2 = s->gear.module_mm * s->gear.teeth;
    if (!w || de2 <= 5000.0)
        return 0;
    snprintf(val, sizeof val, "%g", s->gear.module_mm);
    where_prefix(ld, "module_mm", w, val, pre, sizeof pre);
    return br_spec_fail(ld, "%s: expected module_mm x teeth (the outer pitch diameter, here %g x %d = %.10g mm) "
                            "in (0, 5000] mm", pre, s->gear.module_mm, s->gear.teeth, de2);
}

static int check_offset(br_spec_loader *ld)
{
    char pre[BR_ERR_MAX], val[32];
    if (ld->spec.pair.method != BR_METHOD_SPIRAL || ld->spec.pair.offset_mm == 0.0)
        return 0;
    snprintf(val, sizeof val, "%g", ld->spec.pair.offset_mm);
    where_prefix(ld, "offset_mm", given(ld, BR_SEC_PAIR, "offset_mm"), val, pre,
                 sizeof pre);
    return br_spec_fail(ld, "%s: expected 0 with method 0 (spiral bevel); use method 1 for a "
                            "hypoid", pre);
}

/* every bump's tooth within its member's tooth count (known only now) */
static int check_bumps(br_spec_loader *ld)
{
    char pre[BR_ERR_MAX], val[32], want[128];
    for (int n = 0; n < BR_MAX_BUMPS; n++) {
        const br_bump_spec *b = &ld->spec.bumps[n];
        int z = b->member == BR_GEAR ? ld->spec.gear.teeth : ld->spec.pinion.teeth;
        if (!ld->bump_where[n] || b->tooth <= z)
            continue;
        snprintf(val, sizeof val, "%d", b->tooth);
        where_prefix(ld, "tooth", given(ld, BR_SEC_BUMP + n, "tooth"), val, pre, sizeof pre);
        describe_tooth(b->member, z, want, sizeof want);
        return br_spec_fail(ld, "%s: expected %s", pre, want);
    }
    return 0;
}

/* [bump.N] in N order to bumps[0 .. n_bumps - 1]; the rest back to the default */
static void compact_bumps(br_spec_loader *ld)
{
    br_spec *s = &ld->spec;
    int k = 0;
    for (int n = 0; n < BR_MAX_BUMPS; n++)
        if (ld->bump_where[n])
            s->bumps[k++] = s->bumps[n];
    s->n_bumps = k;
    for (; k < BR_MAX_BUMPS; k++)
        s->bumps[k] = br_bump_spec_default();
}

static void derive_flags(br_spec_loader *ld)
{
    br_spec *s = &ld->spec;
    s->pinion.have_face_width = given(ld, BR_SEC_PINION, "face_width_mm") != 0;
    s->gear.have_de2 = given(ld, BR_SEC_GEAR, "outer_pitch_diameter_mm") != 0;
    s->gear.have_module = given(ld, BR_SEC_GEAR, "module_mm") != 0;
    s->gear.have_angles = given(ld, BR_SEC_GEAR, "addendum_angle_deg") != 0;
    if (s->gear.have_angles)
        s->gear.taper = BR_TAPER_NONE;
    s->cutter.have_radius = given(ld, BR_SEC_CUTTER, "radius_mm") != 0;
    s->pair.backlash_kind = given(ld, BR_SEC_PAIR, "backlash_mm")          ? BR_BACKLASH_TRANSVERSE
                            : given(ld, BR_SEC_PAIR, "backlash_normal_mm") ? BR_BACKLASH_NORMAL
                                                                           : BR_BACKLASH_NONE;
    for (int sec = BR_SEC_GEAR_DRIVE; sec <= BR_SEC_PINION_COAST; sec++) {
        const sec_def *d = &k_sections[sec];
        br_flank_settings_spec *f = &s->flank[d->member][d->side];
        f->have = 0;
        for (int i = 0; i < d->n; i++)
            if (ld->where[sec][i])
                f->have |= 1u << i;
    }
}

int br_spec_finish(br_spec_loader *ld)
{
    if (ld->rc || check_required(ld) || check_gear_size(ld) || check_angles(ld) ||
        check_teeth(ld) || check_module_diameter(ld) || check_offset(ld) || check_bumps(ld))
        return ld->rc;
    derive_flags(ld);
    compact_bumps(ld);
    return 0;
}

/* ---- a --bump SPEC ------------------------------------------------------------------------- */

#define BR_BUMP_TEXT_MAX 512 /* a SPEC, its terminating NUL included */

int br_spec_errf(char *err, int err_sz, const char *fmt, ...)
{
    if (err && err_sz > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, (size_t)err_sz, fmt, ap);
        va_end(ap);
    }
    return 2;
}

/* item number `item` (1-based) of a SPEC, trimmed: "key=value" */
static int bump_item(br_spec_loader *ld, const char *text, char *item, int n)
{
    char prefix[BR_ERR_MAX], qt[BR_QUOTE_BUF], qk[BR_QUOTE_BUF], qv[BR_QUOTE_BUF];
    char *eq = strchr(item, '=');
    char *t = item;
    while (isspace((unsigned char)*t))
        t++;
    br_spec_quote(text, qt);
    if (*t == '\0')
        return br_spec_fail(ld, "--bump %s: empty item %d, expected key=value", qt, n);
    if (!eq || eq == t)
        return br_spec_fail(ld, "--bump %s: %s: expected key=value", qt, br_spec_quote(t, qk));
    *eq = '\0';
    char *key = t, *value = eq + 1;
    for (char *e = eq; e > key && isspace((unsigned char)e[-1]); e--)
        e[-1] = '\0';
    while (isspace((unsigned char)*value))
        value++;
    for (size_t m = strlen(value); m > 0 && isspace((unsigned char)value[m - 1]); m--)
        value[m - 1] = '\0';
    snprintf(prefix, sizeof prefix, "--bump %s: %s = %s", qt, br_spec_quote(key, qk),
             br_spec_quote(value, qv));
    return br_spec_key_apply(ld, BR_SEC_BUMP, key, value, n, prefix);
}

/* split at the commas; the loader's [bump.1] slot receives the values */
static int bump_items(br_spec_loader *ld, const char *text)
{
    char buf[BR_BUMP_TEXT_MAX];
    memcpy(buf, text, strlen(text) + 1);
    char *p = buf;
    for (int n = 1; ld->rc == 0; n++) {
        char *comma = strchr(p, ',');
        if (comma)
            *comma = '\0';
        bump_item(ld, text, p, n);
        if (!comma)
            break;
        p = comma + 1;
    }
    return ld->rc;
}

int br_bump_spec_parse(const char *text, br_bump_spec *out, char *err, int err_sz)
{
    br_bump_spec def = br_bump_spec_default();
    if (out)
        *out = def;
    if (err && err_sz > 0)
        err[0] = '\0';
    if (!out)
        return br_spec_errf(err, err_sz, "--bump: no bump to fill (out is NULL)");
    if (!text)
        return br_spec_errf(err, err_sz, "--bump (null): expected key=value[,key=value...]");
    if (strlen(text) >= BR_BUMP_TEXT_MAX)
        return br_spec_errf(err, err_sz, "--bump %.64s...: too long, expected at most %d characters",
                         text, BR_BUMP_TEXT_MAX - 1);
    br_spec_loader *ld = br_calloc(1, sizeof *ld, "the bump parser");
    ld->name = "--bump";
    ld->err = err;
    ld->err_sz = err_sz;
    ld->items = 1;
    ld->spec.bumps[0] = def;
    int rc = bump_items(ld, text);
    if (rc == 0)
        *out = ld->spec.bumps[0];
    free(ld);
    return rc;
}

/* one field of a bump against its key: 0, or 2 with "key = value: expected ..." */
static int check_bump_field(const br_bump_spec *b, const key_def *k, int z, char *err, int sz)
{
    char want[256];
    const char *base = (const char *)b;
    if (k->type == KT_REAL) {
        double x;
        memcpy(&x, base + k->off, sizeof x);
        if (isfinite(x) && in_range(k, x))
            return 0;
        describe(k, !isfinite(x), want, sizeof want);
        return br_spec_errf(err, sz, "%s = %g: expected %s", k->name, x, want);
    }
    int v;
    memcpy(&v, base + k->off, sizeof v);
    if (k->type == KT_INT) {
        int hi = z > 0 && z < k->hi ? z : (int)k->hi;
        if (v >= k->lo && v <= hi)
            return 0;
        if (z > 0 && z < k->hi)
            describe_tooth(b->member, z, want, sizeof want);
        else
            describe(k, 0, want, sizeof want);
        return br_spec_errf(err, sz, "%s = %d: expected %s", k->name, v, want);
    }
    for (int i = 0; k->names[i].name; i++)
        if (k->names[i].value == v)
            return 0;
    describe(k, 0, want, sizeof want);
    return br_spec_errf(err, sz, "%s = %d: expected %s", k->name, v, want);
}

int br_bump_spec_check(const br_bump_spec *b, int z_member, char *err, int err_sz)
{
    if (err && err_sz > 0)
        err[0] = '\0';
    if (!b)
        return br_spec_errf(err, err_sz, "no bump given (NULL)");
    /* member first: the tooth message names it */
    for (int i = 0; i < N_OF(k_bump); i++)
        if (!k_bump[i].twin && check_bump_field(b, &k_bump[i], z_member, err, err_sz))
            return 2;
    return 0;
}
