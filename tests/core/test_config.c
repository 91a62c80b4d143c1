/*
 * test_config.c - the configuration readers (core/config): the shipped
 * craft and terrain-type files load into the right fields, and every
 * mistake a user can make in a file is refused with a message that names
 * the file, the line and the key.
 *
 * The YAML texts are written inline as arrays of lines, so that a line's
 * number is its place in the array; a test changes one line (or blanks it,
 * which keeps the numbering) and checks the message's "FILE:LINE: key
 * 'NAME':" prefix against the line it changed.
 */
#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>
#include <dirent.h>
#include <unistd.h>

#include "ground.h"
#include "lcac/config.h"
#include "world.h"

#define FAKE     "t.yaml"
#define TEXT_CAP 16384
#define DEG      (3.14159265358979323846 / 180.0)

/* cmocka 1.1 compares only floats: a double within tol of the expected. */
#define assert_near(a, b, tol) near_or_fail((a), (b), (tol), #a, __FILE__, __LINE__)

static void near_or_fail(double a, double b, double tol, const char *expr, const char *file,
                         int line)
{
    if (!(fabs(a - b) <= tol))
        fail_msg("%s:%d: %s = %.17g, expected %.17g (within %g)", file, line, expr, a, b, tol);
}

/* ---- building texts ----------------------------------------------------- */

/* One change to a text: line `line` (1-based) becomes `text` ("" blanks it). */
typedef struct edit {
    int line;
    const char *text;
} edit;

/* lines joined by '\n' after the edits; extra (if not NULL) appended as the last line. */
static void build(char *out, const char *const *lines, size_t n, const edit *edits, size_t n_edits,
                  const char *extra)
{
    size_t i, j, used = 0;

    out[0] = '\0';
    for (i = 0; i < n; i++) {
        const char *l = lines[i];
        for (j = 0; j < n_edits; j++)
            if (edits[j].line == (int)i + 1)
                l = edits[j].text;
        used += (size_t)snprintf(out + used, TEXT_CAP - used, "%s\n", l);
        assert_true(used < TEXT_CAP);
    }
    if (extra)
        used += (size_t)snprintf(out + used, TEXT_CAP - used, "%s\n", extra);
    assert_true(used < TEXT_CAP);
}

/* The key of a "key: value" line. */
static void key_of(const char *line, char *key, size_t cap)
{
    size_t n = strcspn(line, ":");
    assert_true(n < cap);
    memcpy(key, line, n);
    key[n] = '\0';
}

/*
 * The error must start "FILE:LINE: " and, when key is not NULL, go on with
 * "key 'KEY': "; when part is not NULL the message must also contain it.
 */
static void check_message(const char *err, const char *file, int line, const char *key,
                          const char *part)
{
    char prefix[256];

    if (key)
        snprintf(prefix, sizeof prefix, "%s:%d: key '%s': ", file, line, key);
    else
        snprintf(prefix, sizeof prefix, "%s:%d: ", file, line);
    if (strncmp(err, prefix, strlen(prefix)) != 0)
        fail_msg("message \"%s\" does not start with \"%s\"", err, prefix);
    if (part && !strstr(err, part))
        fail_msg("message \"%s\" does not contain \"%s\"", err, part);
}

static int all_zero(const void *p, size_t n)
{
    const unsigned char *b = p;
    size_t i;
    for (i = 0; i < n; i++)
        if (b[i])
            return 0;
    return 1;
}

/* ---- the craft ---------------------------------------------------------- */

/* Every field a different value, each within the check's ranges. */
static const char *const craft_lines[] = {
    "# test craft: every field a different value",
    "air_density_slugft3: 0.0023",                  /* 2 */
    "p_atm_psf: 2100.5",                            /* 3 */
    "gamma: 1.41",                                  /* 4 */
    "discharge_coef: 0.61",                         /* 5 */
    "skirt_height_ft: 5.5",                         /* 6 */
    "seal_lift_ft: 0.45",                           /* 7 */
    "deform_loss_factor: 0.55",                     /* 8 */
    "min_depth_ft: 0.06",                           /* 9 */
    "bag_volume_ft3: 2950",                         /* 10 */
    "feed_area_ft2: 82.5",                          /* 11 */
    "skirt_friction_weight_fraction: 0.31",         /* 12 */
    "skirt_full_deflection_ft: 1.1",                /* 13 */
    "skirt_deflection_rate_s: 0.12",                /* 14 */
    "friction_speed_band_fps: 2.5",                 /* 15 */
    "hull_stiffness_lbfft: 1.4e6",                  /* 16 */
    "hull_damping_lbfsft: 1.5e5",                   /* 17 */
    "fan_count: 3",                                 /* 18 */
    "fan_shutoff_pressure_psf: 210",                /* 19 */
    "fan_flow_scale_cfs: 3100",                     /* 20 */
    "fan_design_speed_rpm: 1950",                   /* 21 */
    "fan_lag_s: 2.2",                               /* 22 */
    "fan_min_slope_flow_cfs: 140",                  /* 23 */
    "prop_shaft_power_hp: 6100",                    /* 24 */
    "prop_disc_diameter_ft: 11.5",                  /* 25 */
    "prop_position_body_ft: [-37, 11, -13]",        /* 26 */
    "bow_thruster_max_lbf: 6100",                   /* 27 */
    "bow_thruster_position_body_ft: [29, 14, -11]", /* 28 */
    "gyration_radius_ft: [12.5, 23.5, 25.5]",       /* 29 */
    "gc_height_below_cg_ft: 6.5",                   /* 30 */
    "pressure_sweeps: 2",                           /* 31 */
    "skirt_leak_area_ft2: 3.5",                     /* 32 */
    "prop_efficiency: 0.62",                        /* 33 */
    "rudder_area_ft2: 55",                          /* 34 */
    "rudder_lift_slope_per_rad: 2.7",               /* 35 */
    "rudder_stall_deg: 24",                         /* 36 */
    "rudder_post_stall_lift_fraction: 0.65",        /* 37 */
    "rudder_position_body_ft: [-43, 11.5, -13.5]",  /* 38 */
    "aero_cda_x_ft2: 640",                          /* 39 */
    "aero_cda_y_ft2: 1750",                         /* 40 */
    "aero_centre_body_ft: [1, 0, -6]",              /* 41 */
    "skirt_drag_gap_scale_ft: 2.5",                 /* 42 */
    "skirt_drag_speed_band_fps: 12",                /* 43 */
};
#define CRAFT_LINES (sizeof craft_lines / sizeof craft_lines[0])

static int is_int_key(const char *key)
{
    return strcmp(key, "fan_count") == 0 || strcmp(key, "pressure_sweeps") == 0;
}

static int is_vector_key(const char *key)
{
    return strcmp(key, "prop_position_body_ft") == 0 ||
           strcmp(key, "bow_thruster_position_body_ft") == 0 ||
           strcmp(key, "rudder_position_body_ft") == 0 ||
           strcmp(key, "aero_centre_body_ft") == 0 || strcmp(key, "gyration_radius_ft") == 0;
}

/* Parse the craft text with one line changed (line 0: none). */
static int craft_with(int line, const char *text, const char *extra, lcac_craft_params *p,
                      char *err)
{
    char buf[TEXT_CAP];
    edit e = {line, text};

    build(buf, craft_lines, CRAFT_LINES, &e, 1, extra);
    return lcac_config_parse_craft(FAKE, buf, strlen(buf), p, err, LCAC_ERR_LEN);
}

/* Expect the changed craft text to fail at line with key and part. */
static void craft_fails(int line, const char *text, const char *extra, int err_line,
                        const char *key, const char *part)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;

    memset(&p, 0xab, sizeof p);
    assert_int_equal(craft_with(line, text, extra, &p, err), -1);
    check_message(err, FAKE, err_line, key, part);
    assert_true(all_zero(&p, sizeof p));
}

static void test_craft_shipped_file(void **state)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_craft_params p;
    (void)state;

    if (lcac_config_load_craft(LCAC_DEPLOY_DIR "/craft/lcac.yaml", &p, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_near(p.air_density_slugft3, 0.002377, 0.0);
    assert_near(p.p_atm_psf, 2116.2, 0.0);
    assert_near(p.gamma, 1.4, 0.0);
    assert_near(p.discharge_coef, 0.6, 0.0);
    assert_near(p.skirt_height_ft, 5.0, 0.0);
    assert_near(p.bag_volume_ft3, 2900.0, 0.0);
    assert_near(p.friction_speed_band_fps, 2.0, 0.0);
    assert_near(p.hull_stiffness_lbfft, 1.5e6, 0.0);
    assert_int_equal(p.fan_count, 4);
    assert_near(p.fan_flow_scale_cfs, 5000.0, 0.0);
    assert_near(p.prop_position_body_ft[0], -38.0, 0.0);
    assert_near(p.prop_position_body_ft[1], 12.0, 0.0);
    assert_near(p.prop_position_body_ft[2], -14.0, 0.0);
    assert_near(p.bow_thruster_position_body_ft[2], -12.0, 0.0);
    assert_near(p.gyration_radius_ft[1], 24.0, 0.0);
    assert_near(p.gc_height_below_cg_ft, 6.0, 0.0);
    assert_int_equal(lcac_craft_params_check(&p, err, (int)sizeof err), 0);
}

/* Each key of the inline craft lands in its own field. */
static void test_craft_every_field(void **state)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_craft_params p;
    (void)state;

    if (craft_with(0, NULL, NULL, &p, err) != 0)
        fail_msg("%s", err);
    assert_near(p.air_density_slugft3, 0.0023, 0.0);
    assert_near(p.p_atm_psf, 2100.5, 0.0);
    assert_near(p.gamma, 1.41, 0.0);
    assert_near(p.discharge_coef, 0.61, 0.0);
    assert_near(p.skirt_height_ft, 5.5, 0.0);
    assert_near(p.seal_lift_ft, 0.45, 0.0);
    assert_near(p.deform_loss_factor, 0.55, 0.0);
    assert_near(p.min_depth_ft, 0.06, 0.0);
    assert_near(p.bag_volume_ft3, 2950.0, 0.0);
    assert_near(p.feed_area_ft2, 82.5, 0.0);
    assert_near(p.skirt_friction_weight_fraction, 0.31, 0.0);
    assert_near(p.skirt_full_deflection_ft, 1.1, 0.0);
    assert_near(p.skirt_deflection_rate_s, 0.12, 0.0);
    assert_near(p.friction_speed_band_fps, 2.5, 0.0);
    assert_near(p.hull_stiffness_lbfft, 1.4e6, 0.0);
    assert_near(p.hull_damping_lbfsft, 1.5e5, 0.0);
    assert_int_equal(p.fan_count, 3);
    assert_int_equal(p.pressure_sweeps, 2);
    assert_near(p.skirt_leak_area_ft2, 3.5, 0.0);
    assert_near(p.fan_shutoff_pressure_psf, 210.0, 0.0);
    assert_near(p.fan_flow_scale_cfs, 3100.0, 0.0);
    assert_near(p.fan_design_speed_rpm, 1950.0, 0.0);
    assert_near(p.fan_lag_s, 2.2, 0.0);
    assert_near(p.fan_min_slope_flow_cfs, 140.0, 0.0);
    assert_near(p.prop_shaft_power_hp, 6100.0, 0.0);
    assert_near(p.prop_disc_diameter_ft, 11.5, 0.0);
    assert_near(p.prop_efficiency, 0.62, 0.0);
    assert_near(p.rudder_area_ft2, 55.0, 0.0);
    assert_near(p.rudder_lift_slope_per_rad, 2.7, 0.0);
    assert_near(p.rudder_stall_deg, 24.0, 0.0);
    assert_near(p.rudder_post_stall_lift_fraction, 0.65, 0.0);
    assert_near(p.rudder_position_body_ft[0], -43.0, 0.0);
    assert_near(p.rudder_position_body_ft[1], 11.5, 0.0);
    assert_near(p.rudder_position_body_ft[2], -13.5, 0.0);
    assert_near(p.aero_cda_x_ft2, 640.0, 0.0);
    assert_near(p.aero_cda_y_ft2, 1750.0, 0.0);
    assert_near(p.aero_centre_body_ft[0], 1.0, 0.0);
    assert_near(p.aero_centre_body_ft[2], -6.0, 0.0);
    assert_near(p.skirt_drag_gap_scale_ft, 2.5, 0.0);
    assert_near(p.skirt_drag_speed_band_fps, 12.0, 0.0);
    assert_near(p.prop_position_body_ft[0], -37.0, 0.0);
    assert_near(p.prop_position_body_ft[1], 11.0, 0.0);
    assert_near(p.prop_position_body_ft[2], -13.0, 0.0);
    assert_near(p.bow_thruster_max_lbf, 6100.0, 0.0);
    assert_near(p.bow_thruster_position_body_ft[0], 29.0, 0.0);
    assert_near(p.bow_thruster_position_body_ft[1], 14.0, 0.0);
    assert_near(p.bow_thruster_position_body_ft[2], -11.0, 0.0);
    assert_near(p.gyration_radius_ft[0], 12.5, 0.0);
    assert_near(p.gyration_radius_ft[1], 23.5, 0.0);
    assert_near(p.gyration_radius_ft[2], 25.5, 0.0);
    assert_near(p.gc_height_below_cg_ft, 6.5, 0.0);
}

/* Blanking any key's line: missing, reported at the mapping's first line (2). */
static void test_craft_missing_each_key(void **state)
{
    char key[64];
    size_t i;
    (void)state;

    for (i = 1; i < CRAFT_LINES; i++) {
        key_of(craft_lines[i], key, sizeof key);
        craft_fails((int)i + 1, "", NULL, i == 1 ? 3 : 2, key, "missing required key");
    }
}

/* A word where a number belongs, for every key, at that key's line. */
static void test_craft_non_number_each_key(void **state)
{
    char key[64], line[128];
    size_t i;
    (void)state;

    for (i = 1; i < CRAFT_LINES; i++) {
        key_of(craft_lines[i], key, sizeof key);
        snprintf(line, sizeof line, "%s: fast", key);
        if (is_vector_key(key))
            craft_fails((int)i + 1, line, NULL, (int)i + 1, key,
                        "expected a sequence of 3 numbers, got 'fast'");
        else if (is_int_key(key))
            craft_fails((int)i + 1, line, NULL, (int)i + 1, key, "expected an integer, got 'fast'");
        else
            craft_fails((int)i + 1, line, NULL, (int)i + 1, key, "expected a number, got 'fast'");
    }
}

/* NaN and infinity in YAML's and in C's spelling, for every scalar key. */
static void test_craft_non_finite(void **state)
{
    static const char *const words[] = {".nan", ".NaN", ".inf",      "-.inf",
                                        "inf",  "nan",  "-infinity", "1e999"};
    char key[64], line[128];
    size_t i, w;
    (void)state;

    for (i = 1; i < CRAFT_LINES; i++) {
        key_of(craft_lines[i], key, sizeof key);
        if (is_vector_key(key) || is_int_key(key))
            continue;
        for (w = 0; w < sizeof words / sizeof words[0]; w++) {
            snprintf(line, sizeof line, "%s: %s", key, words[w]);
            craft_fails((int)i + 1, line, NULL, (int)i + 1, key, "not a finite number");
        }
    }
    craft_fails(29, "gyration_radius_ft: [12, .nan, 26]", NULL, 29, "gyration_radius_ft",
                "element 1: not a finite number: '.nan'");
    craft_fails(18, "fan_count: .inf", NULL, 18, "fan_count", "expected an integer");
}

static void test_craft_bad_numbers(void **state)
{
    (void)state;
    craft_fails(4, "gamma: \"1.4\"", NULL, 4, "gamma", "quoted string '1.4'");
    craft_fails(4, "gamma:", NULL, 4, "gamma", "expected a number, got nothing");
    craft_fails(4, "gamma: 1.4.1", NULL, 4, "gamma", "got '1.4.1'");
    craft_fails(4, "gamma: 1,4", NULL, 4, "gamma", "got '1,4'");
    craft_fails(4, "gamma: [1.4]", NULL, 4, "gamma", "expected a number, got a sequence");
    craft_fails(4, "gamma: {a: 1}", NULL, 4, "gamma", "expected a number, got a mapping");
    craft_fails(18, "fan_count: 3.0", NULL, 18, "fan_count", "expected an integer, got '3.0'");
    craft_fails(18, "fan_count: 99999999999", NULL, 18, "fan_count", "integer out of range");
}

static void test_craft_unknown_and_duplicate_key(void **state)
{
    (void)state;
    craft_fails(0, NULL, "gamma_x: 1.4", 44, "gamma_x", "unknown key (did you mean 'gamma'?)");
    craft_fails(0, NULL, "colour: red", 44, "colour", "unknown key");
    craft_fails(0, NULL, "gamma: 1.4", 44, "gamma", "duplicate key (first given on line 4)");
    craft_fails(0, NULL, "[a, b]: 1", 44, NULL, "a key must be a scalar");
    /* the keys the momentum-theory propellers replaced are gone */
    craft_fails(0, NULL, "prop_max_thrust_lbf: 25000", 44, "prop_max_thrust_lbf", "unknown key");
}



static void test_craft_sequence_length(void **state)
{
    (void)state;
    craft_fails(26, "prop_position_body_ft: [-37, 11]", NULL, 26, "prop_position_body_ft",
                "expected a sequence of 3 numbers, got 2");
    craft_fails(26, "prop_position_body_ft: [-37, 11, -13, 0]", NULL, 26, "prop_position_body_ft",
                "expected a sequence of 3 numbers, got 4");
    craft_fails(26, "prop_position_body_ft: []", NULL, 26, "prop_position_body_ft", "got 0");
    craft_fails(29, "gyration_radius_ft: [12, x, 26]", NULL, 29, "gyration_radius_ft",
                "element 1: expected a number, got 'x'");
    craft_fails(29, "gyration_radius_ft: [12, [1], 26]", NULL, 29, "gyration_radius_ft",
                "element 1: expected a number, got a sequence");
}

/* Values that read as numbers but fail lcac_craft_params_check, at their line. */
static void test_craft_out_of_range(void **state)
{
    (void)state;
    craft_fails(2, "air_density_slugft3: 0", NULL, 2, "air_density_slugft3", "> 0");
    craft_fails(3, "p_atm_psf: -2116.2", NULL, 3, "p_atm_psf", "> 0");
    craft_fails(4, "gamma: 1.0", NULL, 4, "gamma", "must be > 1");
    craft_fails(5, "discharge_coef: 1.2", NULL, 5, "discharge_coef", "(0, 1]");
    craft_fails(5, "discharge_coef: 0", NULL, 5, "discharge_coef", "(0, 1]");
    craft_fails(7, "seal_lift_ft: -0.1", NULL, 7, "seal_lift_ft", NULL);
    craft_fails(8, "deform_loss_factor: 1.5", NULL, 8, "deform_loss_factor", "[0, 1]");
    craft_fails(8, "deform_loss_factor: -0.1", NULL, 8, "deform_loss_factor", "[0, 1]");
    craft_fails(9, "min_depth_ft: 0", NULL, 9, "min_depth_ft", NULL);
    craft_fails(10, "bag_volume_ft3: -1", NULL, 10, "bag_volume_ft3", "> 0");
    craft_fails(11, "feed_area_ft2: 0", NULL, 11, "feed_area_ft2", "> 0");
    craft_fails(12, "skirt_friction_weight_fraction: 1.01", NULL, 12,
                "skirt_friction_weight_fraction", "[0, 1]");
    craft_fails(16, "hull_stiffness_lbfft: 0", NULL, 16, "hull_stiffness_lbfft", "> 0");
    craft_fails(18, "fan_count: 0", NULL, 18, "fan_count", "1 to 8");
    craft_fails(18, "fan_count: 9", NULL, 18, "fan_count", "1 to 8");
    craft_fails(31, "pressure_sweeps: -1", NULL, 31, "pressure_sweeps", "1 to 100");
    craft_fails(31, "pressure_sweeps: 101", NULL, 31, "pressure_sweeps", "1 to 100");
    craft_fails(22, "fan_lag_s: 0", NULL, 22, "fan_lag_s", "> 0");
    craft_fails(26, "prop_position_body_ft: [-37, -11, -13]", NULL, 26, "prop_position_body_ft",
                "starboard");
    craft_fails(29, "gyration_radius_ft: [12.5, 0, 25.5]", NULL, 29, "gyration_radius_ft", "> 0");
    craft_fails(24, "prop_shaft_power_hp: 0", NULL, 24, "prop_shaft_power_hp", "> 0");
    craft_fails(25, "prop_disc_diameter_ft: -11.7", NULL, 25, "prop_disc_diameter_ft", "> 0");
    craft_fails(33, "prop_efficiency: 0", NULL, 33, "prop_efficiency", "(0, 1]");
    craft_fails(33, "prop_efficiency: 1.05", NULL, 33, "prop_efficiency", "(0, 1]");
    craft_fails(34, "rudder_area_ft2: -1", NULL, 34, "rudder_area_ft2", ">= 0");
    craft_fails(35, "rudder_lift_slope_per_rad: 6.3", NULL, 35, "rudder_lift_slope_per_rad",
                "(0, 2 pi]");
    craft_fails(36, "rudder_stall_deg: 31", NULL, 36, "rudder_stall_deg", "(0, 30]");
    craft_fails(36, "rudder_stall_deg: 0", NULL, 36, "rudder_stall_deg", "the rudders' travel");
    craft_fails(37, "rudder_post_stall_lift_fraction: 1.2", NULL, 37,
                "rudder_post_stall_lift_fraction", "[0, 1]");
    craft_fails(38, "rudder_position_body_ft: [-43, -11.5, -13.5]", NULL, 38,
                "rudder_position_body_ft", "starboard");
    craft_fails(39, "aero_cda_x_ft2: -640", NULL, 39, "aero_cda_x_ft2", ">= 0");
    craft_fails(40, "aero_cda_y_ft2: -1", NULL, 40, "aero_cda_y_ft2", ">= 0");
    craft_fails(42, "skirt_drag_gap_scale_ft: 0", NULL, 42, "skirt_drag_gap_scale_ft", "> 0");
    /* the skirt drag's band: 2 * 0.5 * 32.174 / 30 = 1.0725 ft/s at least */
    craft_fails(43, "skirt_drag_speed_band_fps: 1.07", NULL, 43, "skirt_drag_speed_band_fps",
                "1.0725 ft/s");
}

/* The no-chatter relation: band >= 2 * 0.8 * 32.174 / 30 = 1.71595 ft/s. */
static void test_craft_friction_band(void **state)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;
    (void)state;

    craft_fails(15, "friction_speed_band_fps: 1.7", NULL, 15, "friction_speed_band_fps",
                "1.7159 ft/s");
    craft_fails(15, "friction_speed_band_fps: 0", NULL, 15, "friction_speed_band_fps", NULL);
    assert_int_equal(craft_with(15, "friction_speed_band_fps: 1.7160", NULL, &p, err), 0);
}

static void test_craft_check_direct(void **state)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;
    (void)state;

    assert_int_equal(craft_with(0, NULL, NULL, &p, err), 0);
    assert_int_equal(lcac_craft_params_check(&p, err, (int)sizeof err), 0);
    p.gamma = NAN;
    assert_int_equal(lcac_craft_params_check(&p, err, (int)sizeof err), -1);
    assert_non_null(strstr(err, "key 'gamma'"));
    p.gamma = 1.4;
    p.fan_lag_s = INFINITY;
    assert_int_equal(lcac_craft_params_check(&p, err, (int)sizeof err), -1);
    assert_non_null(strstr(err, "key 'fan_lag_s'"));
    p.fan_lag_s = 2.0;
    p.bow_thruster_position_body_ft[0] = NAN;
    assert_int_equal(lcac_craft_params_check(&p, err, (int)sizeof err), -1);
    assert_non_null(strstr(err, "key 'bow_thruster_position_body_ft'"));
    assert_int_equal(lcac_craft_params_check(&p, NULL, 0), -1);
}

/* ---- errors of any file ------------------------------------------------- */

static void types_fails(const char *text, int line, const char *key, const char *part)
{
    char err[LCAC_ERR_LEN];
    lcac_terrain_types t;

    memset(&t, 0xab, sizeof t);
    assert_int_equal(lcac_config_parse_types(FAKE, text, strlen(text), &t, err, sizeof err), -1);
    check_message(err, FAKE, line, key, part);
    assert_true(all_zero(&t, sizeof t));
}

static void test_syntax_errors(void **state)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;
    (void)state;

    /* a tab cannot indent YAML: libyaml's problem_mark is on the tab's line */
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n\t- {name: b, friction_coef: 0.3}\n", 3,
                NULL, "YAML syntax error: found character that cannot start any token");
    /* an unclosed flow mapping is found where the next entry begins */
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n  - {name: b, friction_coef: 0.3\n"
                "  - {name: c, friction_coef: 0.3}\n",
                4, NULL, "did not find expected ',' or '}'");
    types_fails("types: x: y\n", 1, NULL, "mapping values are not allowed");
    types_fails("types:\n  - name: a\n    friction_coef: *nope\n", 3, NULL, "undefined alias");
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\nbad: \xc3\x28\n", 3, NULL,
                "cannot read the text");
    /* the craft file too */
    assert_int_equal(craft_with(10, "bag_volume_ft3: [2950", NULL, &p, err), -1);
    check_message(err, FAKE, 11, NULL, "YAML syntax error");
}

static void test_empty_and_odd_documents(void **state)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;
    lcac_scenario s;
    lcac_terrain_types t = {.n_types = 1, .types = {{.name = "concrete"}}};
    (void)state;

    types_fails("", 1, NULL, "empty document");
    types_fails("# nothing but a comment\n\n", 1, NULL, "empty document");
    types_fails("- 1\n- 2\n", 1, NULL, "expected a mapping of keys at the top level");
    types_fails("just words\n", 1, NULL, "expected a mapping of keys at the top level, got 'just");
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n---\ntypes: []\n", 4, NULL,
                "a second YAML document");
    assert_int_equal(lcac_config_parse_craft(FAKE, "", 0, &p, err, sizeof err), -1);
    check_message(err, FAKE, 1, NULL, "empty document");
    assert_int_equal(lcac_config_parse_craft(FAKE, NULL, 0, &p, err, sizeof err), -1);
    check_message(err, FAKE, 1, NULL, "empty document");
    assert_int_equal(lcac_config_parse_scenario(FAKE, "\n", 1, &t, &s, err, sizeof err), -1);
    check_message(err, FAKE, 1, NULL, "empty document");
}

static void test_nonexistent_files(void **state)
{
    static const char path[] = "/nonexistent-lcac-dir/lcac.yaml";
    char err[LCAC_ERR_LEN], want[LCAC_ERR_LEN];
    lcac_craft_params p;
    lcac_terrain_types t;
    lcac_scenario s;
    (void)state;

    snprintf(want, sizeof want, "%s: cannot open: %s", path, strerror(ENOENT));
    assert_int_equal(lcac_config_load_craft(path, &p, err, sizeof err), -1);
    assert_string_equal(err, want);
    assert_int_equal(lcac_config_load_types(path, &t, err, sizeof err), -1);
    assert_string_equal(err, want);
    assert_int_equal(lcac_config_load_scenario(path, &t, &s, err, sizeof err), -1);
    assert_string_equal(err, want);
    assert_true(all_zero(&s, sizeof s));
    /* a directory opens but does not read */
    assert_int_equal(lcac_config_load_types(LCAC_DEPLOY_DIR, &t, err, sizeof err), -1);
    assert_non_null(strstr(err, LCAC_DEPLOY_DIR));
    /* a NULL or tiny error buffer is not written past */
    assert_int_equal(lcac_config_load_craft(path, &p, NULL, 0), -1);
    err[0] = 'x';
    err[1] = 'y';
    assert_int_equal(lcac_config_load_craft(path, &p, err, 1), -1);
    assert_int_equal(err[0], '\0');
    assert_int_equal(err[1], 'y');
}

/* ---- the terrain types -------------------------------------------------- */

static void load_shipped_types(lcac_terrain_types *t)
{
    char err[LCAC_ERR_LEN] = "";
    if (lcac_config_load_types(LCAC_DEPLOY_DIR "/terrain/types.yaml", t, err, sizeof err) != 0)
        fail_msg("%s", err);
}

/* A shipped file cut at a line end: the end marker is gone, the file is
 * refused with its path and last line, whatever keys the cut dropped. */
static void cut_short_refused(const char *shipped, int keep_lines)
{
    char dir[] = "/tmp/lcac-cut-XXXXXX", path[128], err[LCAC_ERR_LEN], want[LCAC_ERR_LEN];
    assert_non_null(mkdtemp(dir));
    snprintf(path, sizeof path, "%s/cut.yaml", dir);
    FILE *in = fopen(shipped, "r"), *out = fopen(path, "w");
    assert_non_null(in);
    assert_non_null(out);
    char line[512];
    for (int n = 0; n < keep_lines && fgets(line, sizeof line, in); n++)
        fputs(line, out);
    fclose(in);
    fclose(out);

    lcac_craft_params p;
    lcac_terrain_types t;
    lcac_scenario s;
    load_shipped_types(&t);
    const int rc = strstr(shipped, "craft/") ? lcac_config_load_craft(path, &p, err, sizeof err)
                   : strstr(shipped, "types") ? lcac_config_load_types(path, &t, err, sizeof err)
                                              : lcac_config_load_scenario(path, &t, &s, err,
                                                                          sizeof err);
    assert_int_equal(rc, -1);
    snprintf(want, sizeof want, "%s:%d: the file does not end with the YAML end marker", path,
             keep_lines + 1);
    if (strncmp(err, want, strlen(want)) != 0)
        fail_msg("%s: expected '%s...', got '%s'", shipped, want, err);
    remove(path);
    rmdir(dir);
}

static void test_files_cut_short(void **state)
{
    (void)state;
    /* the beach scenario's first 12 lines and the types table's first 14
     * parse as YAML, and dropped only optional keys or list entries */
    cut_short_refused(LCAC_DEPLOY_DIR "/scenarios/beach.yaml", 12);
    cut_short_refused(LCAC_DEPLOY_DIR "/terrain/types.yaml", 14);
    cut_short_refused(LCAC_DEPLOY_DIR "/craft/lcac.yaml", 20);
}

static void test_types_shipped_file(void **state)
{
    lcac_terrain_types t;
    (void)state;

    load_shipped_types(&t);
    assert_int_equal(t.n_types, 5);
    assert_string_equal(t.types[0].name, "concrete");
    assert_near(t.types[0].friction_coef, 0.35, 0.0);
    assert_int_equal(t.types[0].is_water, 0);
    assert_string_equal(t.types[2].name, "marsh");
    assert_near(t.types[2].friction_coef, 0.70, 0.0);
    assert_near(t.types[3].friction_coef, 0.30, 0.0);
    assert_string_equal(t.types[4].name, "water");
    assert_int_equal(t.types[4].is_water, 1);
    assert_int_equal(lcac_terrain_types_find(&t, "concrete"), 0);
    assert_int_equal(lcac_terrain_types_find(&t, "sand"), 1);
    assert_int_equal(lcac_terrain_types_find(&t, "grass"), 3);
    assert_int_equal(lcac_terrain_types_find(&t, "water"), 4);
    assert_int_equal(lcac_terrain_types_find(&t, "Sand"), -1);
    assert_int_equal(lcac_terrain_types_find(&t, "tarmac"), -1);
    assert_int_equal(lcac_terrain_types_find(&t, NULL), -1);
    assert_int_equal(lcac_terrain_types_find(NULL, "sand"), -1);
}

static void test_types_errors(void **state)
{
    char text[TEXT_CAP];
    size_t used, i;
    (void)state;

    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n  - {name: a, friction_coef: 0.4}\n", 3,
                "types[1].name", "duplicate type name 'a'");
    types_fails("types:\n  - {name: a, friction_coef: 0.81}\n", 2, "types[0].friction_coef",
                "[0, 0.8]");
    types_fails("types:\n  - {name: a, friction_coef: -0.1}\n", 2, "types[0].friction_coef",
                "[0, 0.8]");
    types_fails("types:\n  - {name: a, friction_coef: .nan}\n", 2, "types[0].friction_coef",
                "not a finite number");
    types_fails("types:\n  - {name: a, friction_coef: inf}\n", 2, "types[0].friction_coef",
                "not a finite number");
    types_fails("types:\n  - {name: a, friction_coef: slippery}\n", 2, "types[0].friction_coef",
                "expected a number, got 'slippery'");
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n  - {friction_coef: 0.3}\n", 3,
                "types[1].name", "missing required key");
    types_fails("types:\n  - {name: a}\n", 2, "types[0].friction_coef", "missing required key");
    types_fails("types:\n  - {name: \"\", friction_coef: 0.3}\n", 2, "types[0].name",
                "needs a name");
    types_fails("types:\n  - {name: a, frction_coef: 0.3}\n", 2, "types[0].frction_coef",
                "unknown key (did you mean 'friction_coef'?)");
    types_fails("types:\n  - name: a\n    friction_coef: 0.3\n    name: b\n", 4, "types[0].name",
                "duplicate key (first given on line 2)");
    types_fails("types:\n  - {name: a, friction_coef: 0.3, water: maybe}\n", 2, "types[0].water",
                "expected true or false, got 'maybe'");
    types_fails("types:\n  - {name: a, friction_coef: 0.3}\n  - concrete\n", 3, "types[1]",
                "expected a mapping, got 'concrete'");
    types_fails("types: []\n", 1, "types", "at least one");
    types_fails("types: concrete\n", 1, "types", "expected a sequence, got 'concrete'");
    types_fails("# the table\nkinds: []\n", 2, "kinds", "unknown key");
    types_fails("# the table\n\n", 1, NULL, "empty document");
    types_fails("# the table\nx: 1\n", 2, "x", "unknown key");
    types_fails("# the table\ntypes:\n", 2, "types", "expected a sequence, got nothing");
    types_fails("# the table\ntypes: [] \ntypes: []\n", 3, "types", "duplicate key");
    /* a name too long for LCAC_NAME_LEN */
    types_fails("types:\n  - {name: a_name_that_goes_on_and_on_well_past_forty_seven_chars, "
                "friction_coef: 0.3}\n",
                2, "types[0].name", "too long");
    /* Windows line ends count one line each */
    types_fails(
        "types:\r\n  - {name: a, friction_coef: 0.3}\r\n  - {name: a, friction_coef: 0.3}\r\n", 3,
        "types[1].name", "duplicate type name 'a'");
    /* one type too many */
    used = (size_t)snprintf(text, sizeof text, "types:\n");
    for (i = 0; i <= LCAC_MAX_TERRAIN_TYPES; i++)
        used += (size_t)snprintf(text + used, sizeof text - used,
                                 "  - {name: t%zu, friction_coef: 0.3}\n", i);
    types_fails(text, 1, "types", "at most 16");
    /* missing "types": reported at the line where the document's mapping starts */
    types_fails("# the table\n{}\n", 2, "types", "missing required key");
}

/* ---- scenarios ---------------------------------------------------------- */

static const char *const scenario_lines[] = {
    "name: test_run",                          /* 1 */
    "description: \"A test scenario.\"",       /* 2 */
    "duration_s: 30",                          /* 3 */
    "terrain:",                                /* 4 */
    "  kind: slope",                           /* 5 */
    "  base_alt_ft: 2.0",                      /* 6 */
    "  slope_north: 0.1",                      /* 7 */
    "  slope_east: -0.05",                     /* 8 */
    "  type: concrete",                        /* 9 */
    "  type_bands:",                           /* 10 */
    "    - {north_from_ft: 300, type: grass}", /* 11 */
    "    - {north_from_ft: 600, type: sand}",  /* 12 */
    "features:",                               /* 13 */
    "  - {north_ft: 60, east_ft: -19, radius_ft: 1.0, height_ft: 2.0, type: 1, count: 3, "
    "step_north_ft: 0, step_east_ft: 2.0}",                              /* 14 */
    "  - {north_ft: 100, east_ft: 10, radius_ft: 5.0, height_ft: -1.5}", /* 15 */
    "weight:",                                                           /* 16 */
    "  gross_weight_lbf: 300000",                                        /* 17 */
    "  cg_shift_body_ft: [1.0, -0.5, 0.25]",                             /* 18 */
    "start:",                                                            /* 19 */
    "  mode: trim",                                                      /* 20 */
    "  north_ft: -100",                                                  /* 21 */
    "  east_ft: 5",                                                      /* 22 */
    "  heading_deg: 90",                                                 /* 23 */
    "  speed_fps: 10",                                                   /* 24 */
    "controls:",                                                         /* 25 */
    "  - {t_s: 0, lift_throttle: 1.0}",                                  /* 26 */
    "  - {t_s: 5, lift_throttle: 1.0, prop_pitch: [0.5, 0.5], bow_thrust: [0, 1], "
    "bow_azimuth_deg: [0, 90]}",                              /* 27 */
    "  - {t_s: 10, lift_throttle: 0.5, prop_pitch: [-1, 1]}", /* 28 */
};
#define SCENARIO_LINES (sizeof scenario_lines / sizeof scenario_lines[0])

static int scenario_with(const edit *edits, size_t n_edits, const lcac_terrain_types *types,
                         lcac_scenario *s, char *err)
{
    char buf[TEXT_CAP];

    build(buf, scenario_lines, SCENARIO_LINES, edits, n_edits, NULL);
    return lcac_config_parse_scenario(FAKE, buf, strlen(buf), types, s, err, LCAC_ERR_LEN);
}

/* The scenario with the edits must fail at line with key (and part); *out zeroed. */
static void scenario_fails(const edit *edits, size_t n_edits, int line, const char *key,
                           const char *part)
{
    char err[LCAC_ERR_LEN];
    lcac_terrain_types t;
    lcac_scenario s;

    load_shipped_types(&t);
    memset(&s, 0xab, sizeof s);
    assert_int_equal(scenario_with(edits, n_edits, &t, &s, err), -1);
    check_message(err, FAKE, line, key, part);
    assert_true(all_zero(&s, sizeof s));
}

/* One edit. */
static void scenario_fails1(int at, const char *text, int line, const char *key, const char *part)
{
    edit e = {at, text};
    scenario_fails(&e, 1, line, key, part);
}

static void test_scenario_fields(void **state)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    (void)state;

    load_shipped_types(&t);
    if (scenario_with(NULL, 0, &t, &s, err) != 0)
        fail_msg("%s", err);
    assert_string_equal(s.name, "test_run");
    assert_string_equal(s.description, "A test scenario.");
    assert_near(s.duration_s, 30.0, 0.0);
    assert_int_equal(s.types.n_types, 5);
    assert_string_equal(s.types.types[3].name, "grass");

    assert_int_equal(s.terrain.kind, LCAC_TERRAIN_SLOPE);
    assert_near(s.terrain.base_alt_ft, 2.0, 0.0);
    assert_near(s.terrain.slope_north, 0.1, 0.0);
    assert_near(s.terrain.slope_east, -0.05, 0.0);
    assert_int_equal(s.terrain.default_type, 0);
    assert_int_equal(s.terrain.n_bands, 2);
    assert_near(s.terrain.bands[0].north_from_ft, 300.0, 0.0);
    assert_int_equal(s.terrain.bands[0].type, 3);
    assert_near(s.terrain.bands[1].north_from_ft, 600.0, 0.0);
    assert_int_equal(s.terrain.bands[1].type, 1);

    /* three cylinders 2 ft apart (touching, allowed) and one ditch; base
     * Down = -(2 + 0.1 N - 0.05 E) */
    assert_int_equal(s.n_features, 4);
    assert_near(s.features[0].base_ned_ft[0], 60.0, 0.0);
    assert_near(s.features[0].base_ned_ft[1], -19.0, 0.0);
    assert_near(s.features[0].base_ned_ft[2], -8.95, 1e-12);
    assert_near(s.features[1].base_ned_ft[1], -17.0, 0.0);
    assert_near(s.features[1].base_ned_ft[2], -8.85, 1e-12);
    assert_near(s.features[2].base_ned_ft[0], 60.0, 0.0);
    assert_near(s.features[2].base_ned_ft[1], -15.0, 0.0);
    assert_near(s.features[2].base_ned_ft[2], -8.75, 1e-12);
    assert_near(s.features[2].radius_ft, 1.0, 0.0);
    assert_near(s.features[2].height_ft, 2.0, 0.0);
    assert_int_equal(s.features[2].type, 1);
    assert_near(s.features[3].base_ned_ft[0], 100.0, 0.0);
    assert_near(s.features[3].base_ned_ft[2], -11.5, 1e-12);
    assert_near(s.features[3].radius_ft, 5.0, 0.0);
    assert_near(s.features[3].height_ft, -1.5, 0.0);
    assert_int_equal(s.features[3].type, 0);

    assert_near(s.gross_weight_lbf, 300000.0, 0.0);
    assert_near(s.cg_shift_body_ft[0], 1.0, 0.0);
    assert_near(s.cg_shift_body_ft[1], -0.5, 0.0);
    assert_near(s.cg_shift_body_ft[2], 0.25, 0.0);
    assert_int_equal(s.start, LCAC_START_TRIM);
    assert_near(s.start_north_ft, -100.0, 0.0);
    assert_near(s.start_east_ft, 5.0, 0.0);
    assert_near(s.start_heading_rad, 90.0 * DEG, 1e-15);
    assert_near(s.start_speed_fps, 10.0, 0.0);

    assert_int_equal(s.n_keyframes, 3);
    assert_near(s.keyframes[0].t_s, 0.0, 0.0);
    assert_near(s.keyframes[0].controls.lift_throttle, 1.0, 0.0);
    assert_near(s.keyframes[0].controls.prop_pitch[1], 0.0, 0.0);
    assert_near(s.keyframes[1].controls.bow_thrust[1], 1.0, 0.0);
    assert_near(s.keyframes[1].controls.bow_azimuth_rad[1], 90.0 * DEG, 1e-15);
    assert_near(s.keyframes[2].controls.prop_pitch[0], -1.0, 0.0);
    lcac_scenario_destroy(&s);
    assert_true(all_zero(&s, sizeof s));
    lcac_scenario_destroy(&s); /* twice is harmless */
    lcac_scenario_destroy(NULL);
}

/* The instructor's timeline (lines 29 to 31 after the edit of line 28). */
#define LAST_KEYFRAME "  - {t_s: 10, lift_throttle: 0.5, prop_pitch: [-1, 1]}\ninstructor:\n"

static void test_scenario_instructor(void **state)
{
    (void)state;
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    load_shipped_types(&t);
    const edit ok = {28, LAST_KEYFRAME "  - {at_s: 1.5, command: freeze, hold_s: 2}\n"
                                       "  - {at_s: 3, command: reset}\n"
                                       "  - {at_s: 7, command: rewind, to_s: 2.5}"};
    assert_int_equal(scenario_with(&ok, 1, &t, &s, err), 0);
    assert_int_equal(s.n_instructor, 3);
    assert_int_equal(s.instructor[2].command, LCAC_INSTRUCT_REWIND);
    assert_near(s.instructor[2].to_s, 2.5, 0.0);
    assert_int_equal(s.instructor[0].command, LCAC_INSTRUCT_FREEZE);
    assert_near(s.instructor[0].at_s, 1.5, 0.0);
    assert_near(s.instructor[0].hold_s, 2.0, 0.0);
    assert_int_equal(s.instructor[1].command, LCAC_INSTRUCT_RESET);
    assert_near(s.instructor[1].at_s, 3.0, 0.0);
    lcac_scenario_destroy(&s);

    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: pause}", 30,
                    "instructor[0].command", "unknown command 'pause' (freeze, reset, save, restore or rewind)");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 3, command: rewind}", 30, "instructor[0].to_s",
                    "missing required key");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 3, command: rewind, to_s: 3}", 30,
                    "instructor[0].to_s", "a rewind goes back: in [0, at_s = 3) s, got 3");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 3, command: reset, to_s: 1}", 30,
                    "instructor[0].to_s", "is for a rewind");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: restore, name: a}", 30,
                    "instructor[0].name", "restores 'a', which no earlier event saves");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: save}", 30, "instructor[0].name",
                    "missing required key");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: save, name: a/b}", 30,
                    "instructor[0].name", "letters, digits");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: reset, name: a}", 30,
                    "instructor[0].name", "is for a save or a restore");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: freeze}", 30,
                    "instructor[0].hold_s", "missing required key");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 1, command: reset, hold_s: 1}", 30,
                    "instructor[0].hold_s", "is for a freeze");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 0.05, command: reset}", 30,
                    "instructor[0].at_s", "[0.1, 86400]");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 2, command: reset}\n  - {at_s: 2, command: reset}",
                    31, "instructor[1].at_s", "strictly ascending");
    scenario_fails1(28, LAST_KEYFRAME "  - {at_s: 2, command: freeze, hold_s: -1}", 30,
                    "instructor[0].hold_s", "[0, 3600]");
}

/* Only the required keys: every optional one takes its default. */
/* origin: the terrain's place on the Earth, its stated default when absent. */
/* Line 28 as it is, for a key after it on line 29. */
#define LINE_28 "  - {t_s: 10, lift_throttle: 0.5, prop_pitch: [-1, 1]}\n"

/* A scenario with no origin of its own on a database made from a
 * georeferenced DEM (valley: the demo GeoTIFF's CRS) takes the database's
 * geodetic point; one on a procedural database (beach) keeps the default. */
static void test_origin_from_database(void **state)
{
    (void)state;
    char err[LCAC_ERR_LEN] = "";
    lcac_world w;
    lcac_ground g;
    if (lcac_world_load(&w, "valley", err, sizeof err) != 0)
        fail_msg("valley: %s", err);
    assert_false(w.scenario.origin_given);
    if (lcac_ground_build(&w.scenario, &g, err, sizeof err) != 0)
        fail_msg("valley ground: %s", err);
    assert_true(g.terrain.has_geodetic);
    assert_near(w.scenario.origin_lat_deg, g.terrain.geodetic_lat_deg, 0.0);
    assert_near(w.scenario.origin_lon_deg, g.terrain.geodetic_lon_deg, 0.0);
    assert_near(w.scenario.origin_alt_m, g.terrain.geodetic_alt_m, 0.0);
    assert_true(fabs(w.scenario.origin_lat_deg - LCAC_ORIGIN_DEFAULT_LAT_DEG) > 1.0);
    lcac_ground_destroy(&g);
    lcac_world_destroy(&w);
    if (lcac_world_load(&w, "beach", err, sizeof err) != 0)
        fail_msg("beach: %s", err);
    assert_near(w.scenario.origin_lat_deg, LCAC_ORIGIN_DEFAULT_LAT_DEG, 0.0);
    assert_near(w.scenario.origin_lon_deg, LCAC_ORIGIN_DEFAULT_LON_DEG, 0.0);
    lcac_world_destroy(&w);
}

static void test_scenario_origin(void **state)
{
    (void)state;
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    load_shipped_types(&t);
    assert_int_equal(scenario_with(NULL, 0, &t, &s, err), 0);
    assert_near(s.origin_lat_deg, LCAC_ORIGIN_DEFAULT_LAT_DEG, 0.0);
    assert_near(s.origin_lon_deg, LCAC_ORIGIN_DEFAULT_LON_DEG, 0.0);
    assert_near(s.origin_alt_m, LCAC_ORIGIN_DEFAULT_ALT_M, 0.0);
    lcac_scenario_destroy(&s);
    const edit given = {28, LINE_28 "origin: {lat_deg: -33.9, lon_deg: 151.2, alt_m: 12}"};
    assert_int_equal(scenario_with(&given, 1, &t, &s, err), 0);
    assert_near(s.origin_lat_deg, -33.9, 0.0);
    assert_near(s.origin_lon_deg, 151.2, 0.0);
    assert_near(s.origin_alt_m, 12.0, 0.0);
    lcac_scenario_destroy(&s);
    const edit no_alt = {28, LINE_28 "origin: {lat_deg: 10, lon_deg: 20}"};
    assert_int_equal(scenario_with(&no_alt, 1, &t, &s, err), 0);
    assert_near(s.origin_alt_m, 0.0, 0.0);
    lcac_scenario_destroy(&s);

    scenario_fails1(28, LINE_28 "origin: {lat_deg: 91, lon_deg: 0}", 29, "origin.lat_deg",
                    "must be in [-90, 90], got 91");
    scenario_fails1(28, LINE_28 "origin: {lat_deg: 0, lon_deg: -180.5}", 29,
                    "origin.lon_deg", "must be in [-180, 180]");
    scenario_fails1(28, LINE_28 "origin: {lat_deg: 0, lon_deg: 0, alt_m: 20000}", 29,
                    "origin.alt_m", "must be in [-1000, 10000]");
    scenario_fails1(28, LINE_28 "origin: {lon_deg: 0}", 29, "origin.lat_deg",
                    "missing required key");
}

static void test_scenario_minimal(void **state)
{
    static const char text[] = "name: m\n"
                               "duration_s: 1\n"
                               "terrain: {kind: undulation, amplitude_ft: 1.0, wavelength_ft: 200, "
                               "type: marsh}\n"
                               "weight: {gross_weight_lbf: 150000}\n"
                               "start: {mode: resting}\n"
                               "controls:\n"
                               "  - {t_s: 0.5}\n";
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    (void)state;

    load_shipped_types(&t);
    if (lcac_config_parse_scenario(FAKE, text, strlen(text), &t, &s, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_string_equal(s.description, "");
    assert_int_equal(s.terrain.kind, LCAC_TERRAIN_UNDULATION);
    assert_near(s.terrain.base_alt_ft, 0.0, 0.0);
    assert_near(s.terrain.amplitude_ft, 1.0, 0.0);
    assert_near(s.terrain.wavelength_ft, 200.0, 0.0);
    assert_near(s.terrain.wave_heading_rad, 0.0, 0.0);
    assert_int_equal(s.terrain.default_type, 2);
    assert_int_equal(s.terrain.n_bands, 0);
    assert_int_equal(s.n_features, 0);
    assert_null(s.features);
    assert_near(s.cg_shift_body_ft[2], 0.0, 0.0);
    assert_int_equal(s.start, LCAC_START_RESTING);
    assert_near(s.start_speed_fps, 0.0, 0.0);
    assert_int_equal(s.n_keyframes, 1);
    assert_near(s.keyframes[0].t_s, 0.5, 0.0);
    assert_near(s.keyframes[0].controls.lift_throttle, 0.0, 0.0);
    lcac_scenario_destroy(&s);
}

/* Walls of 10000 touching cylinders along East and along North load, and
 * one more cylinder placed on the far end of a wall is found overlapping. */
static void test_scenario_long_walls(void **state)
{
    static const char *const head = "name: walls\n"
                                    "duration_s: 1\n"
                                    "terrain: {kind: slope, slope_east: 0.01, type: sand}\n"
                                    "weight: {gross_weight_lbf: 300000}\n"
                                    "start: {mode: trim}\n"
                                    "controls: [{t_s: 0}]\n"
                                    "features:\n"
                                    "  - {north_ft: 50, east_ft: 0, radius_ft: 1, height_ft: 3, "
                                    "count: 10000, step_east_ft: 2}\n"
                                    "  - {north_ft: 0, east_ft: -50, radius_ft: 1, height_ft: 3, "
                                    "count: 10000, step_north_ft: 2}\n";
    char text[TEXT_CAP], err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    (void)state;

    load_shipped_types(&t);
    if (lcac_config_parse_scenario(FAKE, head, strlen(head), &t, &s, err, sizeof err) != 0)
        fail_msg("%s", err);
    assert_int_equal(s.n_features, 20000);
    assert_near(s.features[9999].base_ned_ft[1], 19998.0, 0.0);
    assert_near(s.features[9999].base_ned_ft[2], -199.98, 1e-9);
    assert_near(s.features[19999].base_ned_ft[0], 19998.0, 0.0);
    lcac_scenario_destroy(&s);
    snprintf(text, sizeof text, "%s%s", head,
             "  - {north_ft: 51, east_ft: 19997, radius_ft: 1, height_ft: 1}\n");
    assert_int_equal(lcac_config_parse_scenario(FAKE, text, strlen(text), &t, &s, err, sizeof err),
                     -1);
    check_message(err, FAKE, 10, "features[2]", "cylinder 0 overlaps cylinder 9998 of features[0]");
    assert_true(all_zero(&s, sizeof s));
}

static void test_scenario_header_errors(void **state)
{
    edit no_weight[] = {{16, ""}, {17, ""}, {18, ""}};
    edit no_controls[] = {{25, ""}, {26, ""}, {27, ""}, {28, ""}};
    (void)state;

    scenario_fails1(1, "", 2, "name", "missing required key");
    scenario_fails1(1, "name: \"\"", 1, "name", "needs a name");
    scenario_fails1(1, "name: a_name_that_goes_on_and_on_well_past_forty_seven_chars", 1, "name",
                    "too long");
    scenario_fails1(2, "description: [a, b]", 2, "description",
                    "expected a string, got a sequence");
    scenario_fails1(3, "duration_s: 0", 3, "duration_s", "(0, 86400]");
    scenario_fails1(3, "duration_s: 86400.5", 3, "duration_s", "(0, 86400]");
    scenario_fails1(3, "duration_s: .nan", 3, "duration_s", "not a finite number");
    scenario_fails1(3, "duration_s: long", 3, "duration_s", "expected a number");
    scenario_fails1(3, "durations: 30", 3, "durations", "did you mean 'duration_s'?");
    scenario_fails1(3, "name: again", 3, "name", "duplicate key (first given on line 1)");
    scenario_fails(no_weight, 3, 1, "weight", "missing required key");
    scenario_fails(no_controls, 4, 1, "controls", "missing required key");
    scenario_fails1(26, "  - {t_s: 0, lift_throttle: 1.0", 27, NULL, "YAML syntax error");
}

static void test_scenario_terrain_errors(void **state)
{
    edit flat_slope[] = {{5, "  kind: flat"}};
    edit wave_no_amp[] = {{5, "  kind: undulation"}, {7, "  wavelength_ft: 200"}, {8, ""}};
    edit wave_zero_len[] = {
        {5, "  kind: undulation"}, {7, "  wavelength_ft: 0"}, {8, "  amplitude_ft: 1"}};
    edit wave_neg_amp[] = {
        {5, "  kind: undulation"}, {7, "  wavelength_ft: 100"}, {8, "  amplitude_ft: -1"}};
    edit slope_wave_key[] = {{8, "  wave_heading_deg: 10"}};
    edit not_a_map[] = {{4, "terrain: flat"},
                        {5, ""},
                        {6, ""},
                        {7, ""},
                        {8, ""},
                        {9, ""},
                        {10, ""},
                        {11, ""},
                        {12, ""}};
    (void)state;

    scenario_fails(not_a_map, 9, 4, "terrain", "expected a mapping, got 'flat'");
    scenario_fails1(5, "  kind: hill", 5, "terrain.kind", "unknown terrain kind 'hill'");
    scenario_fails1(5, "", 6, "terrain.kind", "missing required key");
    scenario_fails(flat_slope, 1, 7, "terrain.slope_north", "not kind slope");
    scenario_fails(slope_wave_key, 1, 8, "terrain.wave_heading_deg", "not kind undulation");
    scenario_fails(wave_no_amp, 3, 5, "terrain.amplitude_ft", "missing required key");
    scenario_fails(wave_zero_len, 3, 7, "terrain.wavelength_ft", "> 0");
    scenario_fails(wave_neg_amp, 3, 8, "terrain.amplitude_ft", ">= 0");
    scenario_fails1(6, "  base_alt_ft: inf", 6, "terrain.base_alt_ft", "not a finite number");
    scenario_fails1(9, "  type: tarmac", 9, "terrain.type",
                    "unknown terrain type 'tarmac' (the types are: concrete, sand, marsh, grass, "
                    "water)");
    scenario_fails1(9, "", 5, "terrain.type", "missing required key");
    scenario_fails1(12, "    - {north_from_ft: 200, type: sand}", 12,
                    "terrain.type_bands[1].north_from_ft", "ascending");
    scenario_fails1(12, "    - {north_from_ft: 300, type: sand}", 12,
                    "terrain.type_bands[1].north_from_ft", "ascending");
    scenario_fails1(12, "    - {north_from_ft: 600, type: gravel}", 12,
                    "terrain.type_bands[1].type", "unknown terrain type 'gravel'");
    scenario_fails1(12, "    - {north_from_ft: 600}", 12, "terrain.type_bands[1].type",
                    "missing required key");
}

static void test_scenario_feature_errors(void **state)
{
    edit features_map[] = {{13, "features: {north_ft: 1}"}, {14, ""}, {15, ""}};
    (void)state;

    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 20, height_ft: -1.5}", 15,
                    "features[1].radius_ft", "(0, 20)");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 25, height_ft: -1.5}", 15,
                    "features[1].radius_ft", "(0, 20)");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 0, height_ft: -1.5}", 15,
                    "features[1].radius_ft", "(0, 20)");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: .nan, height_ft: -1.5}", 15,
                    "features[1].radius_ft", "not a finite number");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 0}", 15,
                    "features[1].height_ft", "must not be zero");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 1, type: -1}",
                    15, "features[1].type", ">= 0");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 1, count: 0}",
                    15, "features[1].count", "from 1 to");
    scenario_fails1(15, "  - {north_ft: 100, radius_ft: 5, height_ft: 1}", 15,
                    "features[1].east_ft", "missing required key");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 1, colour: red}",
                    15, "features[1].colour", "unknown key");
    scenario_fails(features_map, 3, 13, "features", "expected a sequence, got a mapping");
    /* overlapping the middle cylinder of features[0] (60, -17): 1.414 ft < 2 ft */
    scenario_fails1(15, "  - {north_ft: 61, east_ft: -16, radius_ft: 1.0, height_ft: 1}", 15,
                    "features[1]", "cylinder 0 overlaps cylinder 1 of features[0] (line 14)");
    /* a big cylinder swallowing a small one */
    scenario_fails1(15, "  - {north_ft: 62, east_ft: -15, radius_ft: 10, height_ft: 1}", 15,
                    "features[1]", "overlaps cylinder 0 of features[0] (line 14)");
    /* a row whose step is shorter than a diameter overlaps itself */
    scenario_fails1(14,
                    "  - {north_ft: 60, east_ft: -19, radius_ft: 1.0, height_ft: 2.0, count: 3, "
                    "step_east_ft: 1.5}",
                    14, "features[0]", "cylinder 1 overlaps cylinder 0 of the same feature");
    scenario_fails1(15,
                    "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 1, count: 10001}",
                    15, "features[1].count", "from 1 to 10000");
    scenario_fails1(15, "  - {north_ft: 100, east_ft: 10, radius_ft: 5, height_ft: 1, count: 1.5}",
                    15, "features[1].count", "expected an integer");
    /* count 3 with no step: all three on one spot */
    scenario_fails1(14,
                    "  - {north_ft: 60, east_ft: -19, radius_ft: 1.0, height_ft: 2.0, count: 3}",
                    14, "features[0]", "cylinder 1 overlaps cylinder 0 of the same feature");
}

static void test_scenario_weight_start_errors(void **state)
{
    (void)state;
    scenario_fails1(17, "  gross_weight_lbf: 500000", 17, "weight.gross_weight_lbf",
                    "[150000, 450000]");
    scenario_fails1(17, "  gross_weight_lbf: 149999", 17, "weight.gross_weight_lbf",
                    "[150000, 450000]");
    scenario_fails1(17, "", 18, "weight.gross_weight_lbf", "missing required key");
    scenario_fails1(18, "  cg_shift_body_ft: [1.0, -0.5]", 18, "weight.cg_shift_body_ft",
                    "expected a sequence of 3 numbers, got 2");
    scenario_fails1(20, "  mode: flying", 20, "start.mode", "unknown start mode 'flying'");
    scenario_fails1(20, "", 21, "start.mode", "missing required key");
    scenario_fails1(22, "  north_ft: 5", 22, "start.north_ft",
                    "duplicate key (first given on line 21)");
    scenario_fails1(23, "  heading_deg: north", 23, "start.heading_deg", "expected a number");
    scenario_fails1(24, "  speed_fps: -1", 24, "start.speed_fps", ">= 0");
}

static void test_scenario_control_errors(void **state)
{
    edit empty[] = {{25, "controls: []"}, {26, ""}, {27, ""}, {28, ""}};
    (void)state;

    scenario_fails1(28, "  - {t_s: 5, lift_throttle: 0.5}", 28, "controls[2].t_s",
                    "strictly ascending t_s: 5 follows 5");
    scenario_fails1(28, "  - {t_s: 4, lift_throttle: 0.5}", 28, "controls[2].t_s", "ascending");
    scenario_fails1(26, "  - {t_s: -1, lift_throttle: 1.0}", 26, "controls[0].t_s", ">= 0");
    scenario_fails1(26, "  - {lift_throttle: 1.0}", 26, "controls[0].t_s", "missing required key");
    scenario_fails1(26, "  - {t_s: 0, lift_throttle: 1.5}", 26, "controls[0].lift_throttle",
                    "[0, 1]");
    scenario_fails1(26, "  - {t_s: 0, prop_pitch: [2, 0]}", 26, "controls[0].prop_pitch",
                    "element 0 must be in [-1, 1]");
    scenario_fails1(26, "  - {t_s: 0, prop_pitch: [0]}", 26, "controls[0].prop_pitch",
                    "expected a sequence of 2 numbers, got 1");
    scenario_fails1(26, "  - {t_s: 0, bow_thrust: [0, -0.1]}", 26, "controls[0].bow_thrust",
                    "element 1 must be in [0, 1]");
    scenario_fails1(26, "  - {t_s: 0, bow_azimuth_deg: [0, .inf]}", 26,
                    "controls[0].bow_azimuth_deg", "element 1: not a finite number");
    scenario_fails1(26, "  - {t_s: 0, throttle: 1}", 26, "controls[0].throttle", "unknown key");
    scenario_fails1(26, "  - {t_s: 0, rudder_deg: 30.5}", 26, "controls[0].rudder_deg",
                    "must be in [-30, 30], got 30.5");
    scenario_fails1(26, "  - {t_s: 0, rudder_deg: .nan}", 26, "controls[0].rudder_deg",
                    "not a finite number");
    scenario_fails(empty, 4, 25, "controls", "at least one keyframe");
}

static void test_scenario_needs_types(void **state)
{
    char buf[TEXT_CAP], err[LCAC_ERR_LEN];
    lcac_terrain_types none;
    lcac_scenario s;
    (void)state;

    memset(&none, 0, sizeof none);
    build(buf, scenario_lines, SCENARIO_LINES, NULL, 0, NULL);
    assert_int_equal(lcac_config_parse_scenario(FAKE, buf, strlen(buf), NULL, &s, err, sizeof err),
                     -1);
    check_message(err, FAKE, 1, NULL, "terrain-type table");
    assert_int_equal(lcac_config_parse_scenario(FAKE, buf, strlen(buf), &none, &s, err, sizeof err),
                     -1);
    assert_true(all_zero(&s, sizeof s));
}

/* Every scenario shipped under deploy/scenarios loads with the shipped types. */
static void test_scenario_shipped_files(void **state)
{
    char path[1024], err[LCAC_ERR_LEN];
    lcac_terrain_types t;
    struct dirent *e;
    DIR *dir;
    (void)state;

    load_shipped_types(&t);
    dir = opendir(LCAC_DEPLOY_DIR "/scenarios");
    if (!dir)
        return;
    while ((e = readdir(dir)) != NULL) {
        size_t n = strlen(e->d_name);
        lcac_scenario s;
        if (n < 6 || strcmp(e->d_name + n - 5, ".yaml") != 0)
            continue;
        snprintf(path, sizeof path, "%s/scenarios/%s", LCAC_DEPLOY_DIR, e->d_name);
        if (lcac_config_load_scenario(path, &t, &s, err, sizeof err) != 0) {
            closedir(dir);
            fail_msg("%s", err);
        }
        assert_true(s.n_keyframes >= 1);
        lcac_scenario_destroy(&s);
    }
    closedir(dir);
}

/* ---- controls over time ------------------------------------------------- */

static void assert_controls(const lcac_controls *c, double lift, double p0, double p1, double b0,
                            double b1, double a0, double a1)
{
    assert_near(c->lift_throttle, lift, 1e-12);
    assert_near(c->prop_pitch[0], p0, 1e-12);
    assert_near(c->prop_pitch[1], p1, 1e-12);
    assert_near(c->bow_thrust[0], b0, 1e-12);
    assert_near(c->bow_thrust[1], b1, 1e-12);
    assert_near(c->bow_azimuth_rad[0], a0, 1e-12);
    assert_near(c->bow_azimuth_rad[1], a1, 1e-12);
}

/* The parsed timeline: keyframes at 0, 5 and 10 s (scenario_lines 26-28). */
static void test_controls_from_file(void **state)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    lcac_controls c;
    (void)state;

    load_shipped_types(&t);
    if (scenario_with(NULL, 0, &t, &s, err) != 0)
        fail_msg("%s", err);
    lcac_scenario_controls_at(&s, -3.0, &c); /* held before the first */
    assert_controls(&c, 1.0, 0, 0, 0, 0, 0, 0);
    lcac_scenario_controls_at(&s, 0.0, &c);
    assert_controls(&c, 1.0, 0, 0, 0, 0, 0, 0);
    lcac_scenario_controls_at(&s, 2.5, &c); /* halfway to the second */
    assert_controls(&c, 1.0, 0.25, 0.25, 0, 0.5, 0, 45.0 * DEG);
    lcac_scenario_controls_at(&s, 4.0, &c); /* 4/5 of the way */
    assert_controls(&c, 1.0, 0.4, 0.4, 0, 0.8, 0, 72.0 * DEG);
    lcac_scenario_controls_at(&s, 5.0, &c); /* exactly on the second */
    assert_controls(&c, 1.0, 0.5, 0.5, 0, 1.0, 0, 90.0 * DEG);
    lcac_scenario_controls_at(&s, 7.5, &c); /* halfway to the third */
    assert_controls(&c, 0.75, -0.25, 0.75, 0, 0.5, 0, 45.0 * DEG);
    lcac_scenario_controls_at(&s, 10.0, &c);
    assert_controls(&c, 0.5, -1, 1, 0, 0, 0, 0);
    lcac_scenario_controls_at(&s, 1000.0, &c); /* held after the last */
    assert_controls(&c, 0.5, -1, 1, 0, 0, 0, 0);
    lcac_scenario_controls_at(&s, NAN, &c); /* a NaN time: the first */
    assert_controls(&c, 1.0, 0, 0, 0, 0, 0, 0);
    lcac_scenario_destroy(&s);
}

/* The rudder in the timeline: degrees as written, interpolated like the
 * others, 0 where a keyframe leaves it out. */
static void test_controls_rudder(void **state)
{
    char err[LCAC_ERR_LEN] = "";
    lcac_terrain_types t;
    lcac_scenario s;
    lcac_controls c;
    const edit e = {27, "  - {t_s: 5, lift_throttle: 1.0, rudder_deg: -20}"};
    (void)state;

    load_shipped_types(&t);
    if (scenario_with(&e, 1, &t, &s, err) != 0)
        fail_msg("%s", err);
    assert_near(s.keyframes[1].controls.rudder_deg, -20.0, 0.0);
    lcac_scenario_controls_at(&s, 2.5, &c);
    assert_near(c.rudder_deg, -10.0, 1e-12);
    lcac_scenario_controls_at(&s, 7.5, &c); /* toward the third keyframe's 0 */
    assert_near(c.rudder_deg, -10.0, 1e-12);
    lcac_scenario_controls_at(&s, 10.0, &c);
    assert_near(c.rudder_deg, 0.0, 0.0);
    lcac_scenario_destroy(&s);
}

/* A hand-made timeline of five keyframes, uneven gaps, for the search. */
static void test_controls_interpolation(void **state)
{
    lcac_control_keyframe k[5];
    lcac_scenario s;
    lcac_controls c;
    int i;
    (void)state;

    memset(k, 0, sizeof k);
    memset(&s, 0, sizeof s);
    for (i = 0; i < 5; i++) {
        k[i].t_s = (double)(i * i); /* 0, 1, 4, 9, 16 */
        k[i].controls.lift_throttle = 0.2 * i;
        k[i].controls.prop_pitch[0] = -0.5 * i;
        k[i].controls.bow_thrust[1] = i % 2;
        k[i].controls.bow_azimuth_rad[0] = 0.1 * i;
    }
    s.keyframes = k;
    s.n_keyframes = 5;
    lcac_scenario_controls_at(&s, 0.25, &c); /* 1/4 of [0, 1] */
    assert_controls(&c, 0.05, -0.125, 0, 0, 0.25, 0.025, 0);
    lcac_scenario_controls_at(&s, 3.0, &c); /* 2/3 of [1, 4] */
    assert_controls(&c, 0.2 + 0.2 * 2.0 / 3.0, -0.5 - 0.5 * 2.0 / 3.0, 0, 0, 1.0 - 2.0 / 3.0,
                    0.1 + 0.1 * 2.0 / 3.0, 0);
    lcac_scenario_controls_at(&s, 6.0, &c); /* 2/5 of [4, 9] */
    assert_controls(&c, 0.4 + 0.2 * 0.4, -1.0 - 0.5 * 0.4, 0, 0, 0.4, 0.2 + 0.1 * 0.4, 0);
    lcac_scenario_controls_at(&s, 15.3, &c); /* 0.9 of [9, 16] */
    assert_controls(&c, 0.6 + 0.2 * 0.9, -1.5 - 0.5 * 0.9, 0, 0, 1.0 - 0.9, 0.3 + 0.1 * 0.9, 0);
    lcac_scenario_controls_at(&s, 16.0, &c);
    assert_controls(&c, 0.8, -2.0, 0, 0, 0, 0.4, 0);
    /* one keyframe: held everywhere; none: all zero */
    s.n_keyframes = 1;
    lcac_scenario_controls_at(&s, 100.0, &c);
    assert_controls(&c, 0, 0, 0, 0, 0, 0, 0);
    s.keyframes = &k[3];
    lcac_scenario_controls_at(&s, -100.0, &c);
    assert_controls(&c, 0.6, -1.5, 0, 0, 1, 0.3, 0);
    s.n_keyframes = 0;
    lcac_scenario_controls_at(&s, 1.0, &c);
    assert_controls(&c, 0, 0, 0, 0, 0, 0, 0);
    lcac_scenario_controls_at(NULL, 1.0, &c);
    assert_controls(&c, 0, 0, 0, 0, 0, 0, 0);
}

/* Each file's optional format line: its own version passes, another fails
 * at that line and key. */
static void test_format_lines(void **state)
{
    char err[LCAC_ERR_LEN];
    lcac_craft_params p;
    lcac_terrain_types t;
    (void)state;
    assert_int_equal(craft_with(0, NULL, "format: lcac-craft 1", &p, err), 0);
    craft_fails(0, NULL, "format: lcac-craft 2", 44, "format", "expected 'lcac-craft 1'");
    static const char types_ok[] = "format: lcac-terrain-types 1\ntypes:\n  - {name: a, friction_coef: 0.3}\n";
    assert_int_equal(lcac_config_parse_types(FAKE, types_ok, strlen(types_ok), &t, err, sizeof err), 0);
    types_fails("format: lcac-terrain-types 9\ntypes:\n  - {name: a, friction_coef: 0.3}\n", 1,
                "format", "expected 'lcac-terrain-types 1'");
    scenario_fails1(1, "format: lcac-scenario 3\nname: test_run", 1, "format",
                    "expected 'lcac-scenario 1'");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_craft_shipped_file),
        cmocka_unit_test(test_craft_every_field),
        cmocka_unit_test(test_craft_missing_each_key),
        cmocka_unit_test(test_craft_non_number_each_key),
        cmocka_unit_test(test_craft_non_finite),
        cmocka_unit_test(test_craft_bad_numbers),
        cmocka_unit_test(test_craft_unknown_and_duplicate_key),
        cmocka_unit_test(test_craft_sequence_length),
        cmocka_unit_test(test_craft_out_of_range),
        cmocka_unit_test(test_craft_friction_band),
        cmocka_unit_test(test_craft_check_direct),
        cmocka_unit_test(test_syntax_errors),
        cmocka_unit_test(test_empty_and_odd_documents),
        cmocka_unit_test(test_nonexistent_files),
        cmocka_unit_test(test_files_cut_short),
        cmocka_unit_test(test_types_shipped_file),
        cmocka_unit_test(test_types_errors),
        cmocka_unit_test(test_scenario_fields),
        cmocka_unit_test(test_scenario_minimal),
        cmocka_unit_test(test_format_lines),
        cmocka_unit_test(test_scenario_long_walls),
        cmocka_unit_test(test_scenario_header_errors),
        cmocka_unit_test(test_scenario_terrain_errors),
        cmocka_unit_test(test_scenario_feature_errors),
        cmocka_unit_test(test_scenario_weight_start_errors),
        cmocka_unit_test(test_scenario_control_errors),
        cmocka_unit_test(test_scenario_needs_types),
        cmocka_unit_test(test_scenario_instructor),
        cmocka_unit_test(test_scenario_origin),
        cmocka_unit_test(test_origin_from_database),
        cmocka_unit_test(test_scenario_shipped_files),
        cmocka_unit_test(test_controls_from_file),
        cmocka_unit_test(test_controls_interpolation),
        cmocka_unit_test(test_controls_rudder),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
