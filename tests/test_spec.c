/* Scene loader (scenes/spec_load.c): the embedded scenes, defaults, --set, and one test per kind
   of bad input, each comparing the exact message; [deviations], [bump.N], --bump and
   --deviations. */
#define _POSIX_C_SOURCE 200809L /* mkdtemp, mkdir */
#include "scenes/spec.h"
#include "tests/test.h"

#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

/* a valid minimal scene; its lines are numbered 1..11, extra text starts on line 12 */
static const char k_base[] = "[pair]\n"                 /* 1 */
                             "method = 1\n"             /* 2 */
                             "offset_mm = 25.4\n"       /* 3 */
                             "[pinion]\n"               /* 4 */
                             "teeth = 8\n"              /* 5 */
                             "hand = left\n"            /* 6 */
                             "spiral_angle_deg = 45.04\n" /* 7 */
                             "[gear]\n"                 /* 8 */
                             "teeth = 39\n"             /* 9 */
                             "module_mm = 7.564\n"      /* 10 */
                             "face_width_mm = 48.76\n"; /* 11 */

static char g_text[8192];
static char g_err[BR_ERR_MAX];

static const char *with_base(const char *extra)
{
    snprintf(g_text, sizeof g_text, "%s%s", k_base, extra);
    return g_text;
}

/* load `text` as "t.ini" and compare rc 2 and the exact message */
static void expect_err(int line, const char *text, const char *const *sets, int n,
                       const char *want)
{
    br_spec s;
    int rc = br_spec_load_string(text, "t.ini", sets, n, &s, g_err, sizeof g_err);
    if (rc != 2 || strcmp(g_err, want) != 0) {
        fprintf(stderr, "%s:%d: rc %d, message\n  got  \"%s\"\n  want \"%s\"\n", __FILE__, line,
                rc, g_err, want);
        br_test_failures++;
    }
}
#define EXPECT_ERR(text, sets, n, want) expect_err(__LINE__, text, sets, n, want)

static int load_ok(const char *text, const char *const *sets, int n, br_spec *s)
{
    int rc = br_spec_load_string(text, "t.ini", sets, n, s, g_err, sizeof g_err);
    if (rc != 0)
        fprintf(stderr, "unexpected error: %s\n", g_err);
    return rc;
}

/* ---- the embedded scenes ------------------------------------------------------------------- */

static void test_scene_hypoid(void)
{
    br_spec s;
    int rc = br_spec_load(BR_SCENE_DIR "/hypoid-8x39.ini", NULL, 0, &s, g_err, sizeof g_err);
    ENSURE(rc == 0);
    if (rc)
        fprintf(stderr, "%s\n", g_err);
    ENSURE(strcmp(s.path, BR_SCENE_DIR "/hypoid-8x39.ini") == 0);
    ENSURE(s.pair.method == BR_METHOD_HYPOID);
    ENSURE_NEAR(s.pair.shaft_angle_deg, 90.0, 0.0);
    ENSURE_NEAR(s.pair.offset_mm, 25.4, 0.0);
    ENSURE(s.pair.backlash_kind == BR_BACKLASH_TRANSVERSE);
    ENSURE_NEAR(s.pair.backlash_mm, 0.15, 0.0);
    ENSURE(s.pinion.teeth == 8 && s.pinion.hand == BR_HAND_LEFT);
    ENSURE_NEAR(s.pinion.spiral_angle_deg, 45.04, 0.0);
    ENSURE(!s.pinion.have_face_width);
    ENSURE(s.gear.teeth == 39 && s.gear.have_module && !s.gear.have_de2);
    ENSURE_NEAR(s.gear.module_mm, 7.564, 0.0);
    ENSURE_NEAR(s.gear.face_width_mm, 48.76, 0.0);
    ENSURE(s.gear.have_angles && s.gear.taper == BR_TAPER_NONE);
    ENSURE_NEAR(s.gear.addendum_angle_deg, 1.327621337, 0.0);
    ENSURE_NEAR(s.gear.dedendum_angle_deg, 4.572917938, 0.0);
    ENSURE(s.cutter.have_radius);
    ENSURE_NEAR(s.cutter.radius_mm, 95.25, 0.0);
    ENSURE_NEAR(s.tooth.pressure_angle_drive_deg, 20.0, 0.0);
    ENSURE_NEAR(s.tooth.pressure_angle_coast_deg, 20.0, 0.0);
    ENSURE_NEAR(s.tooth.limit_pressure_angle_factor, 1.0, 0.0);
    ENSURE_NEAR(s.tooth.addendum_factor, 1.0, 0.0);
    ENSURE_NEAR(s.tooth.dedendum_factor, 1.25, 0.0);
    ENSURE_NEAR(s.tooth.profile_shift, 0.55, 0.0);
    ENSURE_NEAR(s.tooth.thickness_factor, 0.0, 0.0);
    ENSURE(s.easeoff.given && s.easeoff.profile_crowning_um == 3 && s.easeoff.lengthwise_crowning_um == 12 && s.easeoff.bias_um == 0);
    ENSURE_NEAR(s.material.youngs_modulus_GPa, 206.0, 0.0);
    ENSURE_NEAR(s.material.poisson_ratio, 0.3, 0.0);
    for (int m = 0; m < 2; m++)
        for (int k = 0; k < 2; k++)
            ENSURE(s.flank[m][k].have == 0 && s.deviation_path[m][k][0] == '\0');
    ENSURE(s.n_bumps == 0);
}

static void test_scene_takeda(void)
{
    br_spec s;
    int rc = br_spec_load(BR_SCENE_DIR "/takeda-19x24.ini", NULL, 0, &s, g_err, sizeof g_err);
    ENSURE(rc == 0);
    if (rc)
        fprintf(stderr, "%s\n", g_err);
    ENSURE(s.pair.method == BR_METHOD_HYPOID);
    ENSURE_NEAR(s.pair.offset_mm, 5.0, 0.0);
    ENSURE(s.pair.backlash_kind == BR_BACKLASH_NONE);
    ENSURE(s.pinion.teeth == 19 && s.pinion.hand == BR_HAND_LEFT);
    ENSURE_NEAR(s.pinion.spiral_angle_deg, 43.46, 0.0);
    ENSURE(s.gear.teeth == 24 && s.gear.have_module);
    ENSURE_NEAR(s.gear.module_mm, 4.0, 0.0);
    ENSURE_NEAR(s.gear.face_width_mm, 24.0, 0.0);
    ENSURE(s.gear.taper == BR_TAPER_TRL);
    ENSURE(s.cutter.have_radius);
    ENSURE_NEAR(s.cutter.radius_mm, 63.5, 0.0);
    ENSURE_NEAR(s.tooth.profile_shift, 0.0, 0.0);
    ENSURE_NEAR(s.tooth.dedendum_factor, 1.25, 0.0);
}

static void test_scene_spiral(void)
{
    br_spec s;
    int rc = br_spec_load(BR_SCENE_DIR "/spiral-bevel.ini", NULL, 0, &s, g_err, sizeof g_err);
    ENSURE(rc == 0);
    if (rc)
        fprintf(stderr, "%s\n", g_err);
    ENSURE(s.pair.method == BR_METHOD_SPIRAL);
    ENSURE_NEAR(s.pair.offset_mm, 0.0, 0.0);
    ENSURE(s.pinion.teeth == 13 && s.pinion.hand == BR_HAND_LEFT);
    ENSURE_NEAR(s.pinion.spiral_angle_deg, 35.0, 0.0);
    ENSURE(s.gear.teeth == 41);
    ENSURE_NEAR(s.gear.module_mm, 5.0, 0.0);
    ENSURE_NEAR(s.gear.face_width_mm, 30.0, 0.0);
    ENSURE_NEAR(s.cutter.radius_mm, 76.2, 0.0);
    ENSURE(s.gear.taper == BR_TAPER_TRL);
}

/* ---- defaults and good input --------------------------------------------------------------- */

static void test_defaults(void)
{
    br_spec s = br_spec_default();
    ENSURE(s.path[0] == '\0');
    ENSURE_NEAR(s.pair.shaft_angle_deg, 90.0, 0.0);
    ENSURE(s.pair.backlash_kind == BR_BACKLASH_NONE && s.pair.backlash_mm == 0.0);
    ENSURE(s.pinion.teeth == 0 && s.gear.teeth == 0); /* required: not given */
    ENSURE(s.gear.taper == BR_TAPER_TRL && !s.gear.have_angles);
    ENSURE(!s.cutter.have_radius && !s.easeoff.given);
    ENSURE_NEAR(s.tooth.dedendum_factor, 1.25, 0.0);
    ENSURE_NEAR(s.tooth.limit_pressure_angle_factor, 1.0, 0.0);
    ENSURE_NEAR(s.material.youngs_modulus_GPa, 206.0, 0.0);
    ENSURE_NEAR(s.material.poisson_ratio, 0.3, 0.0);
    ENSURE(s.n_bumps == 0 && s.deviation_path[BR_GEAR][BR_DRIVE][0] == '\0');
    ENSURE(s.bumps[0].member == BR_GEAR && s.bumps[63].tooth == 1 && s.bumps[63].s1 == 0.5);
}

static void test_good_input(void)
{
    br_spec s;
    /* comments, blank lines, indentation, CRLF, key: value, explicit angles, easeoff, flank */
    const char *extra = "\r\n"
                        "  ; a comment\n"
                        "addendum_angle_deg = 1.328   # inline comment\n"
                        "dedendum_angle_deg = 4.573 ; another\n"
                        "[easeoff]\n"
                        "[pair]\n"
                        "backlash_normal_mm: 0.1\r\n"
                        "[pinion.coast]\n"
                        "formate = true\n"
                        "   tilt_deg = -2.5\n"; /* indented: not a continuation */
    ENSURE(load_ok(with_base(extra), NULL, 0, &s) == 0);
    ENSURE(s.path[0] == '\0');
    ENSURE(s.gear.have_angles && s.gear.taper == BR_TAPER_NONE);
    ENSURE_NEAR(s.gear.addendum_angle_deg, 1.328, 0.0);
    ENSURE_NEAR(s.gear.dedendum_angle_deg, 4.573, 0.0);
    ENSURE(s.easeoff.given);
    ENSURE(s.easeoff.profile_crowning_um == 0.0 && s.easeoff.bias_um == 0.0);
    ENSURE(s.pair.backlash_kind == BR_BACKLASH_NORMAL);
    ENSURE_NEAR(s.pair.backlash_mm, 0.1, 0.0);
    const br_flank_settings_spec *f = &s.flank[BR_PINION][BR_COAST];
    ENSURE(f->have == (BR_SET_FORMATE | BR_SET_I));
    ENSURE(f->formate == 1);
    ENSURE_NEAR(f->tilt_deg, -2.5, 0.0);
    ENSURE(s.flank[BR_PINION][BR_DRIVE].have == 0 && s.flank[BR_GEAR][BR_COAST].have == 0);
    /* method 1 with offset 0, a gear as many teeth as the pinion, hypoid with de2 */
    ENSURE(load_ok("[pair]\nmethod=1\n[pinion]\nteeth=9\nhand=right\nspiral_angle_deg=0\n"
                   "[gear]\nteeth=9\nouter_pitch_diameter_mm=100\nface_width_mm=10\n",
                   NULL, 0, &s) == 0);
    ENSURE(s.gear.have_de2 && !s.gear.have_module && s.pinion.hand == BR_HAND_RIGHT);
    ENSURE(s.pair.offset_mm == 0.0 && s.pair.backlash_kind == BR_BACKLASH_NONE);
}

static void test_flank_all_keys(void)
{
    br_spec s;
    const char *extra = "[gear.coast]\n"
                        "blade_point_radius_mm = 94.302\nblade_angle_deg = 18.672\n"
                        "edge_radius_mm = 1\nradial_setting_mm = 109.373\n"
                        "cradle_angle_deg = -46.535\nswivel_deg = 2\ntilt_deg = 3\n"
                        "machine_root_angle_deg = 70.266\nblank_offset_mm = -4\n"
                        "sliding_base_mm = 0.733\nwork_crossing_point_mm = 3.635\n"
                        "ratio_of_roll = 1.03276\nmodified_roll_c2 = 0.01\n"
                        "modified_roll_c3 = -0.02\nformate = false\n";
    ENSURE(load_ok(with_base(extra), NULL, 0, &s) == 0);
    const br_flank_settings_spec *f = &s.flank[BR_GEAR][BR_COAST];
    ENSURE(f->have == (BR_SET_RP | BR_SET_ALPHA | BR_SET_EDGE | BR_SET_SR | BR_SET_Q | BR_SET_J |
                       BR_SET_I | BR_SET_GM | BR_SET_EM | BR_SET_XB | BR_SET_XG | BR_SET_RA |
                       BR_SET_C2 | BR_SET_C3 | BR_SET_FORMATE));
    ENSURE_NEAR(f->blade_point_radius_mm, 94.302, 0.0);
    ENSURE_NEAR(f->blade_angle_deg, 18.672, 0.0);
    ENSURE_NEAR(f->edge_radius_mm, 1.0, 0.0);
    ENSURE_NEAR(f->radial_setting_mm, 109.373, 0.0);
    ENSURE_NEAR(f->cradle_angle_deg, -46.535, 0.0);
    ENSURE_NEAR(f->swivel_deg, 2.0, 0.0);
    ENSURE_NEAR(f->tilt_deg, 3.0, 0.0);
    ENSURE_NEAR(f->machine_root_angle_deg, 70.266, 0.0);
    ENSURE_NEAR(f->blank_offset_mm, -4.0, 0.0);
    ENSURE_NEAR(f->sliding_base_mm, 0.733, 0.0);
    ENSURE_NEAR(f->work_crossing_point_mm, 3.635, 0.0);
    ENSURE_NEAR(f->ratio_of_roll, 1.03276, 0.0);
    ENSURE_NEAR(f->modified_roll_c2, 0.01, 0.0);
    ENSURE_NEAR(f->modified_roll_c3, -0.02, 0.0);
    ENSURE(f->formate == 0);
    for (int m = 0; m < 2; m++) /* the other three flanks untouched */
        for (int k = 0; k < 2; k++)
            ENSURE((m == BR_GEAR && k == BR_COAST) || s.flank[m][k].have == 0);
}

/* ---- bad input, one kind per test ---------------------------------------------------------- */

static void test_unknown_section(void)
{
    EXPECT_ERR(with_base("[gears]\n"), NULL, 0,
               "t.ini:12: [gears]: unknown section, expected one of pair, pinion, gear, cutter, "
               "tooth, easeoff, material, gear.drive, gear.coast, pinion.drive, pinion.coast, "
               "deviations, bump.N (N = 1..64)");
    EXPECT_ERR(with_base("[gear\n"), NULL, 0,
               "t.ini:12: [gear: expected a section header [name]");
    const char *set[] = {"gearr.teeth=3"};
    EXPECT_ERR(k_base, set, 1,
               "--set gearr.teeth=3: [gearr]: unknown section, expected one of pair, pinion, "
               "gear, cutter, tooth, easeoff, material, gear.drive, gear.coast, pinion.drive, "
               "pinion.coast, deviations, bump.N (N = 1..64)");
}

static void test_unknown_key(void)
{
    EXPECT_ERR(with_base("[cutter]\nradius = 95\n"), NULL, 0,
               "t.ini:13: radius = 95: unknown key in [cutter], expected one of radius_mm");
    EXPECT_ERR("x = 1\n" /* before any section */, NULL, 0,
               "t.ini:1: x = 1: expected a [section] line before the first key");
    EXPECT_ERR(with_base("teeth 40\n"), NULL, 0,
               "t.ini:12: teeth 40: expected key = value, a [section] or a comment");
}

static void test_duplicate_key(void)
{
    EXPECT_ERR(with_base("[pinion]\nteeth = 9\n"), NULL, 0,
               "t.ini:13: teeth = 9: duplicate, first given on line 5");
}

static void test_missing_key(void)
{
    EXPECT_ERR("[pair]\nmethod = 1\n[gear]\nteeth = 39\n", NULL, 0,
               "t.ini: [pinion] teeth: missing, expected an integer in [3, 200]");
    EXPECT_ERR("[pair]\nmethod = 1\n[pinion]\nteeth=8\nspiral_angle_deg=45\n", NULL, 0,
               "t.ini: [pinion] hand: missing, expected one of left, right");
    EXPECT_ERR("[pair]\nmethod=1\n[pinion]\nteeth=8\nhand=left\nspiral_angle_deg=45\n"
               "[gear]\nteeth=39\nface_width_mm=40\n",
               NULL, 0,
               "t.ini: [gear] outer_pitch_diameter_mm or module_mm: missing, expected exactly "
               "one of them");
    EXPECT_ERR(with_base("dedendum_angle_deg = 4\n"), NULL, 0,
               "t.ini: [gear] addendum_angle_deg: missing, expected together with "
               "dedendum_angle_deg (given on line 12)");
}

static void test_not_a_number(void)
{
    EXPECT_ERR(with_base("[tooth]\nprofile_shift = 0.5x\n"), NULL, 0,
               "t.ini:13: profile_shift = 0.5x: expected a number in [-1, 1]");
    EXPECT_ERR(with_base("[tooth]\nprofile_shift =\n"), NULL, 0,
               "t.ini:13: profile_shift = : expected a number in [-1, 1]");
    EXPECT_ERR(with_base("[tooth]\nprofile_shift = 0x0.1p0\n"), NULL, 0,
               "t.ini:13: profile_shift = 0x0.1p0: expected a number in [-1, 1]");
    EXPECT_ERR(with_base("[pinion.drive]\nformate = yes\n"), NULL, 0,
               "t.ini:13: formate = yes: expected one of false, true");
    EXPECT_ERR(with_base("[gear]\ntaper = TRL\n"), NULL, 0, /* case-sensitive */
               "t.ini:13: taper = TRL: expected one of standard, uniform, duplex, trl");
    /* integers must be integers */
    const char *set[] = {"pinion.teeth=8.0"};
    EXPECT_ERR(k_base, set, 1, "--set pinion.teeth=8.0: expected an integer in [3, 200]");
}

static void test_not_finite(void)
{
    EXPECT_ERR(with_base("[material]\npoisson_ratio = nan\n"), NULL, 0,
               "t.ini:13: poisson_ratio = nan: expected a finite number in [0, 0.5)");
    EXPECT_ERR(with_base("[material]\nyoungs_modulus_GPa = inf\n"), NULL, 0,
               "t.ini:13: youngs_modulus_GPa = inf: expected a finite number in (0, 2000]");
    EXPECT_ERR(with_base("[material]\nyoungs_modulus_GPa = 1e999\n"), NULL, 0,
               "t.ini:13: youngs_modulus_GPa = 1e999: expected a finite number in (0, 2000]");
}

static void test_out_of_range(void)
{
    EXPECT_ERR(with_base("[tooth]\nlimit_pressure_angle_factor = 1.5\n"), NULL, 0,
               "t.ini:13: limit_pressure_angle_factor = 1.5: expected a number in [0, 1]");
    EXPECT_ERR(with_base("[pair]\nshaft_angle_deg = 180\n"), NULL, 0,
               "t.ini:13: shaft_angle_deg = 180: expected a number in (0, 180)");
    EXPECT_ERR(with_base("[gear.drive]\nratio_of_roll = 0\n"), NULL, 0,
               "t.ini:13: ratio_of_roll = 0: expected a number in (0, 100]");
    const char *set[] = {"pair.method=2"};
    EXPECT_ERR(k_base, set, 1, "--set pair.method=2: expected one of 0, 1");
    const char *big[] = {"pinion.teeth=99999999999999999999"};
    EXPECT_ERR(k_base, big, 1,
               "--set pinion.teeth=99999999999999999999: expected an integer in [3, 200]");
    const char *few[] = {"gear.teeth=7"};
    EXPECT_ERR(k_base, few, 1,
               "--set gear.teeth=7: expected an integer in [8, 400] (no fewer than the "
               "pinion's 8 teeth)");
}

static void test_negative_offset(void)
{
    EXPECT_ERR("[pair]\nmethod = 1\noffset_mm = -25.4\n", NULL, 0,
               "t.ini:3: offset_mm = -25.4: expected a number in [0, 1000]");
    /* an offset with method 0 (spiral bevel) */
    const char *set[] = {"pair.method=0"};
    EXPECT_ERR(k_base, set, 1,
               "t.ini:3: offset_mm = 25.4: expected 0 with method 0 (spiral bevel); use method "
               "1 for a hypoid");
}

/* module_mm x teeth is the outer pitch diameter: bounded as outer_pitch_diameter_mm is */
static void test_module_diameter(void)
{
    const char *set[] = {"gear.teeth=400", "gear.module_mm=20"};
    EXPECT_ERR(k_base, set, 2,
               "--set gear.module_mm=20: expected module_mm x teeth (the outer pitch diameter, here "
               "20 x 400 = 8000 mm) in (0, 5000] mm");
    char text[sizeof k_base + 16];
    snprintf(text, sizeof text, "%s", k_base);
    memcpy(strstr(text, "module_mm = 7.564"), "module_mm = 15.00", 17);
    const char *z2[] = {"gear.teeth=400"};
    EXPECT_ERR(text, z2, 1,
               "t.ini:10: module_mm = 15: expected module_mm x teeth (the outer pitch diameter, "
               "here 15 x 400 = 6000 mm) in (0, 5000] mm");
    br_spec sp;
    const char *ok[] = {"gear.teeth=400", "gear.module_mm=12.5"}; /* exactly 5000 mm */
    ENSURE(load_ok(k_base, ok, 2, &sp) == 0);
}

static void test_conflicts(void)
{
    EXPECT_ERR(with_base("outer_pitch_diameter_mm = 295\n"), NULL, 0,
               "t.ini:12: outer_pitch_diameter_mm = 295: expected only one of "
               "outer_pitch_diameter_mm and module_mm, module_mm given on line 10");
    EXPECT_ERR(with_base("[pair]\nbacklash_mm = 0.1\nbacklash_normal_mm = 0.1\n"), NULL, 0,
               "t.ini:14: backlash_normal_mm = 0.1: expected only one of backlash_mm and "
               "backlash_normal_mm, backlash_mm given on line 13");
    EXPECT_ERR(with_base("addendum_angle_deg = 1\ndedendum_angle_deg = 4\ntaper = trl\n"), NULL, 0,
               "t.ini:14: taper = trl: expected either taper or addendum_angle_deg and "
               "dedendum_angle_deg, not both, addendum_angle_deg given on line 12");
    const char *set[] = {"gear.outer_pitch_diameter_mm=295"};
    EXPECT_ERR(k_base, set, 1,
               "--set gear.outer_pitch_diameter_mm=295: expected only one of "
               "outer_pitch_diameter_mm and module_mm, module_mm given on line 10");
}

static void test_bad_set_syntax(void)
{
    const char *no_eq[] = {"gear.teeth"};
    EXPECT_ERR(k_base, no_eq, 1, "--set gear.teeth: expected section.key=value");
    const char *no_dot[] = {"teeth=40"};
    EXPECT_ERR(k_base, no_dot, 1, "--set teeth=40: expected section.key=value");
    const char *empty_key[] = {"gear.=40"};
    EXPECT_ERR(k_base, empty_key, 1, "--set gear.=40: expected section.key=value");
    const char *dot_in_value[] = {"gear=4.0"}; /* the dot must come before '=' */
    EXPECT_ERR(k_base, dot_in_value, 1, "--set gear=4.0: expected section.key=value");
    const char *null_set[] = {NULL};
    EXPECT_ERR(k_base, null_set, 1, "--set (null): expected section.key=value");
    const char *bad_key[] = {"gear.drive.tilt=1"};
    EXPECT_ERR(k_base, bad_key, 1,
               "--set gear.drive.tilt=1: unknown key in [gear.drive], expected one of "
               "blade_point_radius_mm, blade_angle_deg, edge_radius_mm, radial_setting_mm, "
               "cradle_angle_deg, swivel_deg, tilt_deg, machine_root_angle_deg, blank_offset_mm, "
               "sliding_base_mm, work_crossing_point_mm, ratio_of_roll, modified_roll_c2, "
               "modified_roll_c3, formate");
}

static void test_set_override(void)
{
    br_spec s;
    const char *sets[] = {"gear.drive.tilt_deg=1", "pinion.teeth = 9", "easeoff.bias_um=-5",
                          "pinion.teeth=10"};
    ENSURE(load_ok(k_base, sets, 4, &s) == 0);
    const br_flank_settings_spec *f = &s.flank[BR_GEAR][BR_DRIVE];
    ENSURE(f->have == BR_SET_I);
    ENSURE_NEAR(f->tilt_deg, 1.0, 0.0);
    ENSURE(s.flank[BR_GEAR][BR_COAST].have == 0);
    ENSURE(s.pinion.teeth == 10); /* overrides of the file's key, applied in order */
    ENSURE(s.easeoff.given);
    ENSURE_NEAR(s.easeoff.bias_um, -5.0, 0.0);
    /* the overrides complete a file that misses a required key */
    const char *hand[] = {"pinion.hand=right"};
    ENSURE(load_ok("[pair]\nmethod=0\n[pinion]\nteeth=13\nspiral_angle_deg=35\n[gear]\n"
                   "teeth=41\nmodule_mm=5\nface_width_mm=30\n",
                   hand, 1, &s) == 0);
    ENSURE(s.pinion.hand == BR_HAND_RIGHT);
}

static void test_line_too_long(void)
{
    /* a comment line longer than the reader's buffer */
    static char text[4096];
    snprintf(text, sizeof text, "%s; ", k_base);
    size_t n = strlen(text);
    memset(text + n, 'x', 1100);
    text[n + 1100] = '\n';
    text[n + 1101] = '\0';
    EXPECT_ERR(text, NULL, 0, "t.ini:12: line too long");
    /* a key line too long for inih's buffer, not split into two lines */
    snprintf(text, sizeof text, "%s[tooth]\nprofile_shift = 0%0300d\n", k_base, 0);
    EXPECT_ERR(text, NULL, 0, "t.ini:13: line too long");
}

/* ---- robustness ---------------------------------------------------------------------------- */

static void test_null_and_files(void)
{
    br_spec s;
    char small[8];
    ENSURE(br_spec_load_string(NULL, "t.ini", NULL, 0, &s, g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "t.ini: no scene text given") == 0);
    ENSURE(br_spec_load_string(k_base, "t.ini", NULL, 0, NULL, g_err, sizeof g_err) == 2);
    ENSURE(br_spec_load_string(k_base, NULL, NULL, 0, &s, NULL, 0) == 0);
    ENSURE(br_spec_load_string("[x]\n", NULL, NULL, 0, &s, small, sizeof small) == 2);
    ENSURE(strcmp(small, "(string") == 0); /* truncated, terminated */
    ENSURE(br_spec_load_string(k_base, "t.ini", NULL, 3, &s, g_err, sizeof g_err) == 2);
    ENSURE(br_spec_load(NULL, NULL, 0, &s, g_err, sizeof g_err) == 2);
    ENSURE(br_spec_load(BR_SCENE_DIR "/no-such.ini", NULL, 0, &s, g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, BR_SCENE_DIR "/no-such.ini: cannot open: No such file or directory") ==
           0);
    ENSURE(br_spec_load(BR_SCENE_DIR, NULL, 0, &s, g_err, sizeof g_err) == 2); /* a folder */
    ENSURE(s.pinion.teeth == 0); /* on error *out holds the defaults */
    ENSURE(br_spec_load_string("", "t.ini", NULL, 0, &s, g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "t.ini: [pair] method: missing, expected one of 0, 1") == 0);
}


/* ---- [deviations] -------------------------------------------------------------------------- */

static char g_dir[64];

static const char *write_scene(const char *dir, const char *name, const char *text)
{
    static char path[2048];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *fp = fopen(path, "w");
    if (!fp || fputs(text, fp) < 0 || fclose(fp) != 0) {
        fprintf(stderr, "cannot write %s\n", path);
        exit(1);
    }
    return path;
}

static void test_deviations_good(void)
{
    br_spec s;
    char want[256];
    /* from a file: relative paths resolved against the scene's folder, absolute ones kept */
    const char *p = write_scene(g_dir, "dev.ini",
                                with_base("[deviations]\ngear_drive = meas/g-drive.csv\n"
                                          "pinion_coast = /data/p coast.csv\n"));
    ENSURE(br_spec_load(p, NULL, 0, &s, g_err, sizeof g_err) == 0);
    snprintf(want, sizeof want, "%s/meas/g-drive.csv", g_dir);
    ENSURE(strcmp(s.deviation_path[BR_GEAR][BR_DRIVE], want) == 0);
    ENSURE(strcmp(s.deviation_path[BR_PINION][BR_COAST], "/data/p coast.csv") == 0);
    ENSURE(s.deviation_path[BR_GEAR][BR_COAST][0] == '\0');
    ENSURE(s.deviation_path[BR_PINION][BR_DRIVE][0] == '\0');
    unlink(p);
    /* a --set value is used as given (relative to the current folder), replacing the file's */
    const char *sets[] = {"deviations.gear_drive=here.csv", "deviations.gear_coast = c.csv"};
    p = write_scene(g_dir, "dev.ini", with_base("[deviations]\ngear_drive = g.csv\n"));
    ENSURE(br_spec_load(p, sets, 2, &s, g_err, sizeof g_err) == 0);
    ENSURE(strcmp(s.deviation_path[BR_GEAR][BR_DRIVE], "here.csv") == 0);
    ENSURE(strcmp(s.deviation_path[BR_GEAR][BR_COAST], "c.csv") == 0);
    unlink(p);
    /* from a string there is no folder: as given */
    ENSURE(load_ok(with_base("[deviations]\npinion_drive = x/p.csv\n"), NULL, 0, &s) == 0);
    ENSURE(strcmp(s.deviation_path[BR_PINION][BR_DRIVE], "x/p.csv") == 0);
}

static void test_deviations_bad(void)
{
    EXPECT_ERR(with_base("[deviations]\ngear_drive =\n"), NULL, 0,
               "t.ini:13: gear_drive = : expected a non-empty path of at most 1023 characters "
               "(with the scene's folder)");
    EXPECT_ERR(with_base("[deviations]\ngear = g.csv\n"), NULL, 0,
               "t.ini:13: gear = g.csv: unknown key in [deviations], expected one of gear_drive, "
               "gear_coast, pinion_drive, pinion_coast");
    EXPECT_ERR(with_base("[deviations]\ngear_drive = a.csv\ngear_drive = b.csv\n"), NULL, 0,
               "t.ini:14: gear_drive = b.csv: duplicate, first given on line 13");
    const char *set[] = {"deviations.pinion_drive="};
    EXPECT_ERR(k_base, set, 1,
               "--set deviations.pinion_drive=: expected a non-empty path of at most 1023 "
               "characters (with the scene's folder)");
    /* too long once the scene's folder (about 950 characters) is put in front */
    char dir[1024];
    size_t n = (size_t)snprintf(dir, sizeof dir, "%s", g_dir);
    for (int k = 0; k < 4; k++) {
        dir[n++] = '/';
        memset(dir + n, 'd' + k, 220);
        n += 220;
        dir[n] = '\0';
        ENSURE(mkdir(dir, 0700) == 0);
    }
    char value[160], text[1024], want[BR_ERR_MAX]; /* the message is cut to the buffer */
    memset(value, 'v', 150);
    strcpy(value + 150, ".csv");
    snprintf(text, sizeof text, "[deviations]\ngear_drive = %s\n", value);
    const char *p = write_scene(dir, "t.ini", with_base(text));
    br_spec s;
    snprintf(want, sizeof want, "%s:13: gear_drive = %s: expected a non-empty path of at most "
             "1023 characters (with the scene's folder)", p, value);
    ENSURE(br_spec_load(p, NULL, 0, &s, g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, want) == 0);
    unlink(p);
    for (int k = 0; k < 4; k++) {
        rmdir(dir);
        *strrchr(dir, '/') = '\0';
    }
}

/* ---- [bump.N] ------------------------------------------------------------------------------ */

static void test_bumps_good(void)
{
    br_spec s;
    const char *extra = "[bump.7]\n"
                        "member = pinion\nside = coast\ntooth = 8\ns1 = 0.25\ns2 = 0.75\n"
                        "height_um = -3\nradius_l_mm = 4\nradius_p_mm = 1.5\nshape = gauss\n"
                        "[bump.2]\n"
                        "tooth = 6\ns1 = 0.8\ns2 = 0.2\nheight_um = 12\nradius_mm = 2\n"
                        "[bump.64]\n"; /* empty: the default bump */
    ENSURE(load_ok(with_base(extra), NULL, 0, &s) == 0);
    ENSURE(s.n_bumps == 3);
    const br_bump_spec *b = &s.bumps[0]; /* bump.2 first: N order, not file order */
    ENSURE(b->member == BR_GEAR && b->side == BR_DRIVE && b->tooth == 6);
    ENSURE(b->s1 == 0.8 && b->s2 == 0.2 && b->height_um == 12.0);
    ENSURE(b->radius_l_mm == 2.0 && b->radius_p_mm == 2.0 && b->shape == BR_BUMP_COSINE);
    b = &s.bumps[1];
    ENSURE(b->member == BR_PINION && b->side == BR_COAST && b->tooth == 8);
    ENSURE(b->s1 == 0.25 && b->s2 == 0.75 && b->height_um == -3.0);
    ENSURE(b->radius_l_mm == 4.0 && b->radius_p_mm == 1.5 && b->shape == BR_BUMP_GAUSS);
    b = &s.bumps[2];
    ENSURE(b->member == BR_GEAR && b->tooth == 1 && b->s1 == 0.5 && b->height_um == 5.0);
    ENSURE(s.bumps[3].tooth == 1 && s.bumps[63].tooth == 1); /* unused slots: the default */
    /* --set adds a bump or changes one of the file */
    const char *sets[] = {"bump.3.tooth=39", "bump.2.height_um=-1"};
    ENSURE(load_ok(with_base("[bump.2]\ntooth = 4\n"), sets, 2, &s) == 0);
    ENSURE(s.n_bumps == 2 && s.bumps[0].tooth == 4 && s.bumps[0].height_um == -1.0);
    ENSURE(s.bumps[1].tooth == 39 && s.bumps[1].height_um == 5.0);
    /* a section may appear twice (keys not repeated) */
    ENSURE(load_ok(with_base("[bump.1]\ntooth = 2\n[bump.5]\n[bump.1]\ns1 = 0.1\n"), NULL, 0,
                   &s) == 0);
    ENSURE(s.n_bumps == 2 && s.bumps[0].tooth == 2 && s.bumps[0].s1 == 0.1);
}

static void test_bumps_bad_section(void)
{
    static const char *const names[] = {"bump.0", "bump.65", "bump.01", "bump.x", "bump.",
                                        "bump", "bump.1.5", "bump.+1"};
    for (size_t i = 0; i < sizeof names / sizeof names[0]; i++) {
        char text[64], want[512];
        snprintf(text, sizeof text, "[%s]\n", names[i]);
        snprintf(want, sizeof want, "t.ini:12: [%s]: unknown section, expected one of pair, "
                 "pinion, gear, cutter, tooth, easeoff, material, gear.drive, gear.coast, "
                 "pinion.drive, pinion.coast, deviations, bump.N (N = 1..64)", names[i]);
        EXPECT_ERR(with_base(text), NULL, 0, want);
    }
}

static void test_bumps_bad_keys(void)
{
    EXPECT_ERR(with_base("[bump.3]\nradius = 2\n"), NULL, 0,
               "t.ini:13: radius = 2: unknown key in [bump.3], expected one of member, side, "
               "tooth, s1, s2, height_um, radius_mm, radius_l_mm, radius_p_mm, shape");
    EXPECT_ERR(with_base("[bump.3]\ntooth = 2\n[bump.3]\ntooth = 3\n"), NULL, 0,
               "t.ini:15: tooth = 3: duplicate, first given on line 13");
    EXPECT_ERR(with_base("[bump.3]\nradius_p_mm = 2\nradius_mm = 3\n"), NULL, 0,
               "t.ini:14: radius_mm = 3: expected only one of radius_mm and radius_p_mm, "
               "radius_p_mm given on line 13");
    const char *set[] = {"bump.3.radius_l_mm=1"};
    EXPECT_ERR(with_base("[bump.3]\nradius_mm = 3\n"), set, 1,
               "--set bump.3.radius_l_mm=1: expected only one of radius_mm and radius_l_mm, "
               "radius_mm given on line 13");
    EXPECT_ERR(with_base("[bump.1]\nmember = wheel\n"), NULL, 0,
               "t.ini:13: member = wheel: expected one of gear, pinion");
    EXPECT_ERR(with_base("[bump.1]\nside = both\n"), NULL, 0,
               "t.ini:13: side = both: expected one of drive, coast");
    EXPECT_ERR(with_base("[bump.1]\nshape = square\n"), NULL, 0,
               "t.ini:13: shape = square: expected one of cosine, gauss");
    EXPECT_ERR(with_base("[bump.1]\ns1 = 1.5\n"), NULL, 0,
               "t.ini:13: s1 = 1.5: expected a number in [0, 1]");
    EXPECT_ERR(with_base("[bump.1]\nheight_um = inf\n"), NULL, 0,
               "t.ini:13: height_um = inf: expected a finite number in [-1000, 1000]");
    EXPECT_ERR(with_base("[bump.1]\nradius_mm = 0\n"), NULL, 0,
               "t.ini:13: radius_mm = 0: expected a number in (0, 100]");
    EXPECT_ERR(with_base("[bump.1]\ntooth = 0\n"), NULL, 0,
               "t.ini:13: tooth = 0: expected an integer in [1, 400]");
}

/* the tooth against the member's count, once both are known */
static void test_bumps_tooth_count(void)
{
    EXPECT_ERR(with_base("[bump.4]\ntooth = 40\n"), NULL, 0,
               "t.ini:13: tooth = 40: expected an integer in [1, 39] (the gear has 39 teeth)");
    EXPECT_ERR(with_base("[bump.4]\ntooth = 9\nmember = pinion\n"), NULL, 0,
               "t.ini:13: tooth = 9: expected an integer in [1, 8] (the pinion has 8 teeth)");
    const char *set[] = {"bump.1.tooth=40"};
    EXPECT_ERR(k_base, set, 1,
               "--set bump.1.tooth=40: expected an integer in [1, 39] (the gear has 39 teeth)");
    const char *fewer[] = {"gear.teeth=30"};
    EXPECT_ERR(with_base("[bump.2]\ntooth = 35\n"), fewer, 1,
               "t.ini:13: tooth = 35: expected an integer in [1, 30] (the gear has 30 teeth)");
}

/* ---- --bump and --deviations ----------------------------------------------------------------- */

static void test_add_bump(void)
{
    br_spec s;
    ENSURE(load_ok(with_base("[bump.9]\ntooth = 2\n"), NULL, 0, &s) == 0);
    ENSURE(br_spec_add_bump(&s, "member=gear,tooth=6,s1=0.8,s2=0.2,height_um=12,radius_mm=2.5",
                            g_err, sizeof g_err) == 0);
    ENSURE(s.n_bumps == 2 && s.bumps[0].tooth == 2 && s.bumps[1].tooth == 6);
    ENSURE(s.bumps[1].s1 == 0.8 && s.bumps[1].radius_p_mm == 2.5);
    ENSURE(br_spec_add_bump(&s, "tooth=40", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--bump tooth=40: tooth = 40: expected an integer in [1, 39] (the gear "
                         "has 39 teeth)") == 0);
    ENSURE(br_spec_add_bump(&s, "member=pinion,tooth=9", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--bump member=pinion,tooth=9: tooth = 9: expected an integer in [1, 8] "
                         "(the pinion has 8 teeth)") == 0);
    ENSURE(br_spec_add_bump(&s, "tooth=3,tooth=4", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--bump tooth=3,tooth=4: tooth = 4: duplicate, first given as item 1") ==
           0);
    ENSURE(s.n_bumps == 2);
    while (s.n_bumps < BR_MAX_BUMPS)
        ENSURE(br_spec_add_bump(&s, "tooth=1", g_err, sizeof g_err) == 0);
    ENSURE(br_spec_add_bump(&s, "tooth=1", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--bump tooth=1: expected at most 64 bumps in all (the scene's and "
                         "--bump)") == 0);
    ENSURE(s.n_bumps == BR_MAX_BUMPS);
}

static void test_set_deviation(void)
{
    br_spec s = br_spec_default();
    ENSURE(br_spec_set_deviation(&s, "gear.drive=m/g.csv", g_err, sizeof g_err) == 0);
    ENSURE(br_spec_set_deviation(&s, "pinion.coast=p=1.csv", g_err, sizeof g_err) == 0);
    ENSURE(strcmp(s.deviation_path[BR_GEAR][BR_DRIVE], "m/g.csv") == 0);
    ENSURE(strcmp(s.deviation_path[BR_PINION][BR_COAST], "p=1.csv") == 0);
    ENSURE(br_spec_set_deviation(&s, "gear_drive=x.csv", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--deviations gear_drive=x.csv: expected MEMBER.SIDE=CSV with "
                         "MEMBER.SIDE one of gear.drive, gear.coast, pinion.drive, "
                         "pinion.coast") == 0);
    ENSURE(br_spec_set_deviation(&s, "gear.drive", g_err, sizeof g_err) == 2);
    ENSURE(br_spec_set_deviation(&s, NULL, g_err, sizeof g_err) == 2);
    ENSURE(br_spec_set_deviation(&s, "gear.coast=", g_err, sizeof g_err) == 2);
    ENSURE(strcmp(g_err, "--deviations gear.coast=: expected a non-empty CSV path of at most 1023 "
                         "characters") == 0);
    ENSURE(s.deviation_path[BR_GEAR][BR_COAST][0] == '\0');
}

int main(void)
{
    snprintf(g_dir, sizeof g_dir, "/tmp/br_spec_XXXXXX");
    if (!mkdtemp(g_dir)) {
        perror("mkdtemp");
        return 1;
    }
    RUN(test_scene_hypoid);
    RUN(test_scene_takeda);
    RUN(test_scene_spiral);
    RUN(test_defaults);
    RUN(test_good_input);
    RUN(test_flank_all_keys);
    RUN(test_unknown_section);
    RUN(test_unknown_key);
    RUN(test_duplicate_key);
    RUN(test_missing_key);
    RUN(test_not_a_number);
    RUN(test_not_finite);
    RUN(test_out_of_range);
    RUN(test_negative_offset);
    RUN(test_module_diameter);
    RUN(test_conflicts);
    RUN(test_bad_set_syntax);
    RUN(test_set_override);
    RUN(test_line_too_long);
    RUN(test_null_and_files);
    RUN(test_deviations_good);
    RUN(test_deviations_bad);
    RUN(test_bumps_good);
    RUN(test_bumps_bad_section);
    RUN(test_bumps_bad_keys);
    RUN(test_bumps_tooth_count);
    RUN(test_add_bump);
    RUN(test_set_deviation);
    rmdir(g_dir);
    return TEST_EXIT();
}
