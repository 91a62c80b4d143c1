/*
 * craft.c - the sanity check of the craft's parameters (craft.h).
 *
 * The parameter file (deploy/craft/lcac.yaml) is the one description of
 * the craft; the reader (core/config/config_craft.c) makes sure every key
 * is there and is a finite number, and this check makes sure the numbers
 * make a craft the models can run: densities, pressures, areas, volumes
 * and lengths positive, fractions inside [0, 1], a perfect gas with
 * gamma > 1, a rudder lift curve an aerofoil can have, and the one
 * relation between values that a 30 Hz frame needs (the friction speed
 * band, below).
 *
 * Every message starts "key 'NAME': ", NAME being the field's name, which
 * is also its key in the file; config_craft.c relies on that form to add
 * the file name and the line of the offending value in front.
 */
#include "lcac/craft.h"

#include <stdio.h>

/* Standard gravity, ft/s^2, and the overland frame period, s. */
#define CHECK_G_FTPS2 32.174
#define CHECK_FRAME_S (1.0 / 30.0)

/*
 * The largest friction coefficient the friction band is sized for.  The
 * shipped terrain types stop at 0.70 (marsh); 0.8 leaves a margin.
 */
#define CHECK_MU_MAX LCAC_FRICTION_COEF_MAX

static int fail(char *err, int err_size, const char *key, const char *what, double v)
{
    if (err && err_size > 0)
        snprintf(err, (size_t)err_size, "key '%s': %s, got %g", key, what, v);
    return -1;
}

/* The comparisons are written so that a NaN fails every one of them. */
static int positive(char *err, int err_size, const char *key, double v)
{
    return v > 0.0 && v < 1e300 ? 0 : fail(err, err_size, key, "must be a finite number > 0", v);
}

static int non_negative(char *err, int err_size, const char *key, double v)
{
    return v >= 0.0 && v < 1e300 ? 0 : fail(err, err_size, key, "must be a finite number >= 0", v);
}

static int fraction(char *err, int err_size, const char *key, double v)
{
    return v >= 0.0 && v <= 1.0 ? 0 : fail(err, err_size, key, "must be in [0, 1]", v);
}

static int finite(char *err, int err_size, const char *key, double v)
{
    return v > -1e300 && v < 1e300 ? 0 : fail(err, err_size, key, "must be a finite number", v);
}

static int check_air(const lcac_craft_params *p, char *err, int err_size)
{
    if (positive(err, err_size, "air_density_slugft3", p->air_density_slugft3) ||
        positive(err, err_size, "p_atm_psf", p->p_atm_psf))
        return -1;
    if (!(p->gamma > 1.0 && p->gamma < 1e300))
        return fail(err, err_size, "gamma", "must be > 1 (a perfect gas)", p->gamma);
    if (!(p->discharge_coef > 0.0 && p->discharge_coef <= 1.0))
        return fail(err, err_size, "discharge_coef", "must be in (0, 1]", p->discharge_coef);
    return 0;
}

static int check_cushion(const lcac_craft_params *p, char *err, int err_size)
{
    if (positive(err, err_size, "skirt_height_ft", p->skirt_height_ft))
        return -1;
    if (!(p->seal_lift_ft >= 0.0 && p->seal_lift_ft < p->skirt_height_ft))
        return fail(err, err_size, "seal_lift_ft", "must be >= 0 and below skirt_height_ft",
                    p->seal_lift_ft);
    if (fraction(err, err_size, "deform_loss_factor", p->deform_loss_factor) ||
        non_negative(err, err_size, "skirt_leak_area_ft2", p->skirt_leak_area_ft2))
        return -1;
    if (!(p->min_depth_ft > 0.0 && p->min_depth_ft < p->skirt_height_ft))
        return fail(err, err_size, "min_depth_ft", "must be > 0 and below skirt_height_ft",
                    p->min_depth_ft);
    if (positive(err, err_size, "bag_volume_ft3", p->bag_volume_ft3) ||
        positive(err, err_size, "feed_area_ft2", p->feed_area_ft2))
        return -1;
    return 0;
}

/*
 * The friction band.  Skirt and hull friction ramp in linearly over
 * friction_speed_band_fps so that they do not chatter around zero speed.
 * Over one 30 Hz frame the friction can change the speed by at most
 * mu_max * g * dt (all the weight pressing, mu_max = CHECK_MU_MAX = 0.8);
 * that must stay under half the band, or the smoothed friction could
 * reverse the velocity in one frame:
 *     friction_speed_band_fps >= 2 * 0.8 * 32.174 * (1/30) = 1.716 ft/s.
 */
static int check_friction(const lcac_craft_params *p, char *err, int err_size)
{
    const double band_min = 2.0 * CHECK_MU_MAX * CHECK_G_FTPS2 * CHECK_FRAME_S;

    if (fraction(err, err_size, "skirt_friction_weight_fraction",
                 p->skirt_friction_weight_fraction) ||
        positive(err, err_size, "skirt_full_deflection_ft", p->skirt_full_deflection_ft) ||
        non_negative(err, err_size, "skirt_deflection_rate_s", p->skirt_deflection_rate_s))
        return -1;
    if (!(p->friction_speed_band_fps >= band_min && p->friction_speed_band_fps < 1e300)) {
        if (err && err_size > 0)
            snprintf(err, (size_t)err_size,
                     "key 'friction_speed_band_fps': must be >= 2 * mu_max * g * dt = "
                     "2 * %g * %g * (1/30) = %.4f ft/s so that friction cannot reverse the "
                     "velocity in one 30 Hz frame, got %g",
                     CHECK_MU_MAX, CHECK_G_FTPS2, band_min, p->friction_speed_band_fps);
        return -1;
    }
    return 0;
}

static int check_hull_and_fans(const lcac_craft_params *p, char *err, int err_size)
{
    if (positive(err, err_size, "hull_stiffness_lbfft", p->hull_stiffness_lbfft) ||
        non_negative(err, err_size, "hull_damping_lbfsft", p->hull_damping_lbfsft))
        return -1;
    if (p->pressure_sweeps < 0 || p->pressure_sweeps > 100)
        return fail(err, err_size, "pressure_sweeps",
                    "must be 0 (simultaneous) or a number of sweeps from 1 to 100",
                    (double)p->pressure_sweeps);
    if (p->fan_count < 1 || p->fan_count > 8)
        return fail(err, err_size, "fan_count", "must be an integer from 1 to 8",
                    (double)p->fan_count);
    if (positive(err, err_size, "fan_shutoff_pressure_psf", p->fan_shutoff_pressure_psf) ||
        positive(err, err_size, "fan_flow_scale_cfs", p->fan_flow_scale_cfs) ||
        positive(err, err_size, "fan_design_speed_rpm", p->fan_design_speed_rpm) ||
        positive(err, err_size, "fan_lag_s", p->fan_lag_s) ||
        positive(err, err_size, "fan_min_slope_flow_cfs", p->fan_min_slope_flow_cfs))
        return -1;
    return 0;
}

/* A body-axis position of a starboard unit: finite, Y > 0 (port is its mirror). */
static int starboard_position(char *err, int err_size, const char *key, const double v[3])
{
    int i;

    for (i = 0; i < 3; i++)
        if (finite(err, err_size, key, v[i]))
            return -1;
    if (!(v[1] > 0.0))
        return fail(err, err_size, key,
                    "element 1 (Y) must be > 0: the starboard unit, port is its mirror", v[1]);
    return 0;
}

/* A body-axis position given for the whole craft: every element finite. */
static int finite_position(char *err, int err_size, const char *key, const double v[3])
{
    int i;

    for (i = 0; i < 3; i++)
        if (finite(err, err_size, key, v[i]))
            return -1;
    return 0;
}

/*
 * The rudders.  The lift slope cannot exceed thin-aerofoil theory's 2 pi
 * per rad; the stall must lie within the travel, since the post-stall line
 * runs from the stall to full travel (LCAC_RUDDER_MAX_DEG).
 */
static int check_rudders(const lcac_craft_params *p, char *err, int err_size)
{
    const double two_pi = 6.283185307179586;

    if (non_negative(err, err_size, "rudder_area_ft2", p->rudder_area_ft2))
        return -1;
    if (!(p->rudder_lift_slope_per_rad > 0.0 && p->rudder_lift_slope_per_rad <= two_pi))
        return fail(err, err_size, "rudder_lift_slope_per_rad",
                    "must be in (0, 2 pi] (thin-aerofoil theory's slope is the most)",
                    p->rudder_lift_slope_per_rad);
    if (!(p->rudder_stall_deg > 0.0 && p->rudder_stall_deg <= LCAC_RUDDER_MAX_DEG)) {
        if (err && err_size > 0)
            snprintf(err, (size_t)err_size,
                     "key 'rudder_stall_deg': must be in (0, %g] (the rudders' travel), got %g",
                     LCAC_RUDDER_MAX_DEG, p->rudder_stall_deg);
        return -1;
    }
    if (fraction(err, err_size, "rudder_post_stall_lift_fraction",
                 p->rudder_post_stall_lift_fraction) ||
        starboard_position(err, err_size, "rudder_position_body_ft", p->rudder_position_body_ft))
        return -1;
    return 0;
}

/*
 * Resistance.  The skirt drag's speed band must be at least the friction
 * band's minimum for the same reason as that band (check_friction), with
 * the largest skirt drag a terrain type may have in place of mu_max.
 */
static int check_resistance(const lcac_craft_params *p, char *err, int err_size)
{
    const double band_min = 2.0 * LCAC_SKIRT_DRAG_COEF_MAX * CHECK_G_FTPS2 * CHECK_FRAME_S;

    if (non_negative(err, err_size, "aero_cda_x_ft2", p->aero_cda_x_ft2) ||
        non_negative(err, err_size, "aero_cda_y_ft2", p->aero_cda_y_ft2) ||
        finite_position(err, err_size, "aero_centre_body_ft", p->aero_centre_body_ft) ||
        positive(err, err_size, "skirt_drag_gap_scale_ft", p->skirt_drag_gap_scale_ft))
        return -1;
    if (!(p->skirt_drag_speed_band_fps >= band_min && p->skirt_drag_speed_band_fps < 1e300)) {
        if (err && err_size > 0)
            snprintf(err, (size_t)err_size,
                     "key 'skirt_drag_speed_band_fps': must be >= 2 * %g * %g * (1/30) = %.4f "
                     "ft/s so that skirt drag cannot reverse the velocity in one 30 Hz frame, "
                     "got %g",
                     LCAC_SKIRT_DRAG_COEF_MAX, CHECK_G_FTPS2, band_min,
                     p->skirt_drag_speed_band_fps);
        return -1;
    }
    return 0;
}

static int check_thrust_and_body(const lcac_craft_params *p, char *err, int err_size)
{
    int i;

    if (positive(err, err_size, "prop_shaft_power_hp", p->prop_shaft_power_hp) ||
        positive(err, err_size, "prop_disc_diameter_ft", p->prop_disc_diameter_ft))
        return -1;
    if (!(p->prop_efficiency > 0.0 && p->prop_efficiency <= 1.0))
        return fail(err, err_size, "prop_efficiency", "must be in (0, 1]", p->prop_efficiency);
    if (starboard_position(err, err_size, "prop_position_body_ft", p->prop_position_body_ft) ||
        positive(err, err_size, "bow_thruster_max_lbf", p->bow_thruster_max_lbf) ||
        starboard_position(err, err_size, "bow_thruster_position_body_ft",
                           p->bow_thruster_position_body_ft))
        return -1;
    if (check_rudders(p, err, err_size) || check_resistance(p, err, err_size))
        return -1;
    for (i = 0; i < 3; i++)
        if (positive(err, err_size, "gyration_radius_ft", p->gyration_radius_ft[i]))
            return -1;
    return finite(err, err_size, "gc_height_below_cg_ft", p->gc_height_below_cg_ft);
}

/*
 * Contract (craft.h): 0 when every field is in range and the friction band
 * suits a 30 Hz frame; else -1 with "key 'NAME': reason, got VALUE" in err
 * (truncated to err_size, nothing written when err is NULL or err_size <= 0).
 * NaN and infinite values fail every check.  The first failing field, in
 * the order of craft.h, is the one reported.
 */
int lcac_craft_params_check(const lcac_craft_params *p, char *err, int err_size)
{
    if (err && err_size > 0)
        err[0] = '\0';
    if (!p) {
        if (err && err_size > 0)
            snprintf(err, (size_t)err_size, "no craft parameters given");
        return -1;
    }
    if (check_air(p, err, err_size) || check_cushion(p, err, err_size) ||
        check_friction(p, err, err_size) || check_hull_and_fans(p, err, err_size) ||
        check_thrust_and_body(p, err, err_size))
        return -1;
    return 0;
}
