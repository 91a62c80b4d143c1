/*
 * fom_ranges.c - the range table of the object model and its check
 * (fom_ranges.h).  One table for every reader, so that a number one
 * federate refuses no other federate (nor the recorder) takes.
 */
#include "fom_ranges.h"

#include <inttypes.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "fed_fom.h"
#include "lcac/feature.h"
#include "lcac/scenario.h"
#include "world.h"

/* ---- the table ------------------------------------------------------------ */

/* Positions anywhere in a terrain database, with room to spare, ft. */
#define POS_FT 1e7
/* Terrain heights: above the deepest trench, below any mountain, ft. */
#define ALT_FT 1e5
/* Any force on the craft: its weight is about 4e5 lbf. */
#define FORCE_LBF 1e8
/* Any moment: a force above at a lever of 100 ft. */
#define MOMENT_FTLBF 1e10
/* Any flow of the lift system, ft^3/s. */
#define FLOW_CFS 1e6
/* Speeds of the craft through the air, ft/s (it makes about 70). */
#define SPEED_FPS 1e4
/* Body rates, rad/s (a tumble of 16 turns a second). */
#define RATE_RPS 100.0
/* Angles of the controls: two turns either way, rad. */
#define ANGLE_RAD (4.0 * 3.14159265358979323846)
/* The rudder's command: a right angle either way (the model takes 30), deg. */
#define RUDDER_DEG 90.0
/* Fan speeds, rpm (the LCAC's fans turn about 2,000). */
#define FAN_RPM 1e5
/* A quaternion component of a norm^2 within LCAC_FED_QUAT_NORM2_TOL of 1. */
#define QUAT_MAX (1.0 + LCAC_FED_QUAT_NORM2_TOL)
/* Counters of a federate's status: more than a run could count. */
#define COUNTER_MAX 1e15
/* Period statistics of a status, s. */
#define PERIOD_S 1e6
/* CLOCK_REALTIME in ns: up to the year 2255 (INT64_MAX is 2262). */
#define WALL_NS 9e18
/* Overland's status: 0 computed, the core's and the media's stop codes below. */
#define STATUS_MIN -100.0
/* EntityState (SI, WGS84): geocentric coordinates of any point within
 * POS_FT of an origin on the Earth, m; heights above the ellipsoid of
 * such points (the tangent plane rises away from the Earth), m; speeds,
 * SPEED_FPS in m/s and more; accelerations of a velocity that jumps
 * within a frame (a RESTORE), m/s^2. */
#define ECEF_M 2e7
#define HEIGHT_M 1e7
#define SPEED_MPS 1e4
#define ACCEL_MPS2 1e6
#define PI_RAD 3.14159265358979323846
/* The 8- and 16-bit fields of a DIS Entity State PDU. */
#define DIS_U8 255
#define DIS_U16 65535

#define P_MIN LCAC_FED_P_MIN_PSF
#define P_MAX LCAC_FED_P_MAX_PSF

#define E(T, f, n, kind, lo, hi, unit)                                                           \
    {&lcac_fom_##T##_desc, #f, offsetof(lcac_fom_##T, f), n, kind, lo, hi, 1, unit, NULL, 0}
#define F(T, f, n, lo, hi, unit) E(T, f, n, LCAC_FOM_F64, lo, hi, unit)
#define L(T, f, n, lo, hi, unit) E(T, f, n, LCAC_FOM_I32, lo, hi, unit)
#define TICK(T, f, n, lo, step)                                                                  \
    {&lcac_fom_##T##_desc, #f, offsetof(lcac_fom_##T, f), n, LCAC_FOM_TICK, lo,                  \
     LCAC_FOM_MAX_TICK, step, "1/150 s", NULL, 0}
#define STR(T, f)                                                                                \
    E(T, f, sizeof(((lcac_fom_##T *)0)->f), LCAC_FOM_STRING, 0, 0, "")
#define CRAFT(T) L(T, craft_id, 1, 0, INT32_MAX, "id")

static const lcac_fom_range table[] = {
    CRAFT(CraftState),
    TICK(CraftState, tick, 1, 0, LCAC_FRAME_TICKS),
    F(CraftState, pos_ned_ft, 3, -POS_FT, POS_FT, "ft"),
    F(CraftState, quat_bn, 4, -QUAT_MAX, QUAT_MAX, ""),
    F(CraftState, vel_body_fps, 3, -SPEED_FPS, SPEED_FPS, "ft/s"),
    F(CraftState, rate_body_rps, 3, -RATE_RPS, RATE_RPS, "rad/s"),
    F(CraftState, c_bn, 9, -1.0 - LCAC_FED_DCM_TOL, 1.0 + LCAC_FED_DCM_TOL, ""),

    CRAFT(TerrainPoints),
    TICK(TerrainPoints, tick, 1, 0, LCAC_VISUAL_TICKS),
    F(TerrainPoints, alt_ft, lcac_fom_TERRAIN_POINTS, -ALT_FT, ALT_FT, "ft"),
    TICK(TerrainPoints, point_tick, lcac_fom_TERRAIN_POINTS, -1, 1),

    F(Feature, base_ned_ft, 3, -POS_FT, POS_FT, "ft"),
    F(Feature, radius_ft, 1, 0.0, LCAC_FEATURE_MAX_RADIUS_FT, "ft"),
    F(Feature, height_ft, 1, -ALT_FT, ALT_FT, "ft"),
    L(Feature, type, 1, 0, INT32_MAX, "index"),

    CRAFT(TerrainMedia),
    TICK(TerrainMedia, tick, 1, 0, LCAC_FRAME_TICKS),
    F(TerrainMedia, friction_coef, lcac_fom_SKIRT_SEGMENTS, 0.0, 5.0, ""),
    L(TerrainMedia, terrain_type, lcac_fom_SKIRT_SEGMENTS, -1, LCAC_MAX_TERRAIN_TYPES - 1, "index"),
    L(TerrainMedia, water_segments, 1, 0, lcac_fom_SKIRT_SEGMENTS, "segments"),
    L(TerrainMedia, off_edges, 1, 0, 15, "bits"),
    {&lcac_fom_TerrainMedia_desc, "features", offsetof(lcac_fom_TerrainMedia, features), 1,
     LCAC_FOM_SEQUENCE, 0, lcac_fom_MAX_FEATURES, 1, "features", &lcac_fom_Feature_desc,
     sizeof(lcac_fom_Feature)},
    L(TerrainMedia, features_total, 1, 0, 1e6, "features"),
    L(TerrainMedia, collision_count, 1, 0, lcac_fom_MAX_COLLISIONS, "volumes"),

    CRAFT(FanFlow),
    TICK(FanFlow, tick, 1, 0, LCAC_FRAME_TICKS),
    F(FanFlow, q_cfs, 1, 0.0, FLOW_CFS, "ft^3/s"),
    F(FanFlow, dq_dp_cfs_per_psf, 1, -FLOW_CFS, 0.0, "ft^3/s per lb/ft^2"),
    F(FanFlow, p_ref_psf, 1, P_MIN, P_MAX, "lb/ft^2"),
    F(FanFlow, fan_speed_rpm, 1, 0.0, FAN_RPM, "rpm"),

    CRAFT(BagPressure),
    TICK(BagPressure, tick, 1, 0, LCAC_FRAME_TICKS),
    F(BagPressure, p_bag_psf, 1, P_MIN, P_MAX, "lb/ft^2"),

    CRAFT(PropulsionForces),
    TICK(PropulsionForces, tick, 1, 0, LCAC_FRAME_TICKS),
    F(PropulsionForces, force_body_lbf, 3, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(PropulsionForces, moment_body_ftlbf, 3, -MOMENT_FTLBF, MOMENT_FTLBF, "ft lbf"),
    F(PropulsionForces, rudder_fy_lbf, 1, -FORCE_LBF, FORCE_LBF, "lbf"),

    CRAFT(WeightBalance),
    TICK(WeightBalance, tick, 1, 0, 1),
    F(WeightBalance, gross_weight_lbf, 1, 1.0, 1e7, "lbf"),
    F(WeightBalance, mass_slug, 1, 0.01, 1e6, "slug"),
    F(WeightBalance, inertia_slugft2, 3, 1.0, 1e12, "slug ft^2"),
    F(WeightBalance, ixz_slugft2, 1, -1e12, 1e12, "slug ft^2"),
    F(WeightBalance, gc_offset_body_ft, 3, -LCAC_FED_MAX_GC_OFFSET_FT, LCAC_FED_MAX_GC_OFFSET_FT,
      "ft"),

    CRAFT(OverlandForces),
    TICK(OverlandForces, tick, 1, 0, LCAC_FRAME_TICKS),
    F(OverlandForces, force_body_lbf, 3, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, moment_body_ftlbf, 3, -MOMENT_FTLBF, MOMENT_FTLBF, "ft lbf"),
    F(OverlandForces, p_cushion_psf, 3, P_MIN, P_MAX, "lb/ft^2"),
    F(OverlandForces, p_bag_psf, 1, P_MIN, P_MAX, "lb/ft^2"),
    F(OverlandForces, terrain_alt_ft, lcac_fom_GRID_POINTS, -ALT_FT, ALT_FT, "ft"),
    F(OverlandForces, cushion_fz_lbf, 1, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, jet_force_lbf, 2, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, friction_force_lbf, 2, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, hull_fz_lbf, 1, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, drag_momentum_lbf, 2, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, drag_profile_lbf, 2, -FORCE_LBF, FORCE_LBF, "lbf"),
    F(OverlandForces, drag_skirt_lbf, 2, -FORCE_LBF, FORCE_LBF, "lbf"),
    /* signed: the linear fan law and the escape under a skirt both change
     * sign with the pressure difference */
    F(OverlandForces, q_fan_cfs, 1, -FLOW_CFS, FLOW_CFS, "ft^3/s"),
    F(OverlandForces, q_escape_cfs, 1, -FLOW_CFS, FLOW_CFS, "ft^3/s"),
    F(OverlandForces, escape_area_ft2, 1, 0.0, 1e6, "ft^2"),
    F(OverlandForces, volume_ft3, 1, 0.0, 1e8, "ft^3"),
    L(OverlandForces, water_segments, 1, 0, lcac_fom_SKIRT_SEGMENTS, "segments"),
    L(OverlandForces, status, 1, STATUS_MIN, 0, ""),

    CRAFT(PilotControls),
    TICK(PilotControls, tick, 1, 0, LCAC_FRAME_TICKS),
    F(PilotControls, lift_throttle, 1, 0.0, 1.0, "fraction"),
    F(PilotControls, prop_pitch, 2, -1.0, 1.0, "fraction"),
    F(PilotControls, bow_thrust, 2, 0.0, 1.0, "fraction"),
    F(PilotControls, bow_azimuth_rad, 2, -ANGLE_RAD, ANGLE_RAD, "rad"),
    F(PilotControls, rudder_deg, 1, -RUDDER_DEG, RUDDER_DEG, "deg"),

    CRAFT(CollisionEvent),
    TICK(CollisionEvent, tick, 1, 0, LCAC_FRAME_TICKS),
    STR(CollisionEvent, volume),
    E(CollisionEvent, reached, 1, LCAC_FOM_BOOL, 0, 1, ""),

    CRAFT(InitialConditions),
    {&lcac_fom_InitialConditions_desc, "state", offsetof(lcac_fom_InitialConditions, state), 1,
     LCAC_FOM_STRUCT, 0, 0, 1, "CraftState", &lcac_fom_CraftState_desc, 0},
    F(InitialConditions, p_cushion_psf, 3, P_MIN, P_MAX, "lb/ft^2"),
    F(InitialConditions, p_bag_psf, 1, P_MIN, P_MAX, "lb/ft^2"),
    F(InitialConditions, fan_speed_rpm, 1, 0.0, FAN_RPM, "rpm"),

    STR(FederateStatus, federate),
    STR(FederateStatus, role),
    L(FederateStatus, state, 1, lcac_fom_JOINING, lcac_fom_REFUSED, "enum"),
    TICK(FederateStatus, tick, 1, -1, 1),
    E(FederateStatus, fom_hash, 1, LCAC_FOM_U64, 0, 0, "hash"),
    E(FederateStatus, terrain_hash, 1, LCAC_FOM_U64, 0, 0, "hash"),
    E(FederateStatus, late_inputs, 1, LCAC_FOM_I64, 0, COUNTER_MAX, "samples"),
    E(FederateStatus, missed_deadlines, 1, LCAC_FOM_I64, 0, COUNTER_MAX, "deadlines"),
    E(FederateStatus, rejected_samples, 1, LCAC_FOM_I64, 0, COUNTER_MAX, "samples"),
    TICK(FederateStatus, first_late_tick, 1, -1, 1),
    F(FederateStatus, mean_period_s, 1, 0.0, PERIOD_S, "s"),
    F(FederateStatus, period_p50_error_s, 1, 0.0, PERIOD_S, "s"),
    F(FederateStatus, period_p99_error_s, 1, 0.0, PERIOD_S, "s"),
    F(FederateStatus, period_max_error_s, 1, 0.0, PERIOD_S, "s"),
    E(FederateStatus, freezes, 1, LCAC_FOM_I64, 0, COUNTER_MAX, "commands"),
    E(FederateStatus, resets, 1, LCAC_FOM_I64, 0, COUNTER_MAX, "commands"),

    L(FederationControl, serial, 1, INT32_MIN, INT32_MAX, ""),
    L(FederationControl, command, 1, lcac_fom_START, lcac_fom_SEEK, "enum"),
    TICK(FederationControl, tick, 1, -1, 1),
    E(FederationControl, wall_time_ns, 1, LCAC_FOM_I64, 0, WALL_NS, "ns"),
    STR(FederationControl, argument),

    CRAFT(EntityState),
    TICK(EntityState, tick, 1, 0, LCAC_FRAME_TICKS),
    F(EntityState, time_s, 1, 0.0, LCAC_FOM_MAX_TICK / 150.0, "s"),
    L(EntityState, site_id, 1, 0, DIS_U16, "id"),
    L(EntityState, application_id, 1, 0, DIS_U16, "id"),
    L(EntityState, entity_number, 1, 0, DIS_U16, "id"),
    L(EntityState, force_id, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_kind, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_domain, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_country, 1, 0, DIS_U16, "enum"),
    L(EntityState, entity_category, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_subcategory, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_specific, 1, 0, DIS_U8, "enum"),
    L(EntityState, entity_extra, 1, 0, DIS_U8, "enum"),
    STR(EntityState, marking),
    F(EntityState, position_ecef_m, 3, -ECEF_M, ECEF_M, "m"),
    F(EntityState, latitude_deg, 1, -90.0, 90.0, "deg"),
    F(EntityState, longitude_deg, 1, -180.0, 180.0, "deg"),
    F(EntityState, height_m, 1, -HEIGHT_M, HEIGHT_M, "m"),
    F(EntityState, orientation_ecef_rad, 3, -PI_RAD, PI_RAD, "rad"),
    F(EntityState, orientation_ned_rad, 3, -PI_RAD, PI_RAD, "rad"),
    F(EntityState, velocity_ecef_mps, 3, -SPEED_MPS, SPEED_MPS, "m/s"),
    F(EntityState, velocity_ned_mps, 3, -SPEED_MPS, SPEED_MPS, "m/s"),
    F(EntityState, acceleration_ecef_mps2, 3, -ACCEL_MPS2, ACCEL_MPS2, "m/s^2"),
    F(EntityState, angular_velocity_body_rps, 3, -RATE_RPS, RATE_RPS, "rad/s"),
    L(EntityState, dead_reckoning_algorithm, 1, 0, DIS_U8, "enum"),
    L(EntityState, appearance, 1, 0, INT32_MAX, "bits"),
    E(EntityState, on_cushion, 1, LCAC_FOM_BOOL, 0, 1, ""),
};

const lcac_fom_range *lcac_fom_ranges(size_t *n)
{
    *n = sizeof table / sizeof table[0];
    return table;
}

const char *lcac_fom_type_name(const dds_topic_descriptor_t *desc)
{
    const char *colon = strrchr(desc->m_typename, ':');
    return colon ? colon + 1 : desc->m_typename;
}

/* ---- the check ------------------------------------------------------------ */

static void range_bounds(const lcac_fom_range *r, char *buf, size_t size)
{
    snprintf(buf, size, "[%.12g, %.12g]", r->min, r->max);
}

void lcac_fom_range_text(const lcac_fom_range *r, char *buf, size_t size)
{
    switch (r->kind) {
    case LCAC_FOM_U64: snprintf(buf, size, "any"); break;
    case LCAC_FOM_BOOL: snprintf(buf, size, "0 or 1"); break;
    case LCAC_FOM_STRING: snprintf(buf, size, "NUL within %zu bytes", r->count); break;
    case LCAC_FOM_STRUCT: snprintf(buf, size, "its type's ranges"); break;
    case LCAC_FOM_SEQUENCE: snprintf(buf, size, "length 0 .. %.0f, each element's ranges", r->max);
        break;
    case LCAC_FOM_TICK:
        if (r->step > 1) {
            snprintf(buf, size, "%.12g .. %.12g, a multiple of %lld", r->min, r->max, r->step);
            break;
        }
        /* fall through */
    default: snprintf(buf, size, "%.12g .. %.12g", r->min, r->max); break;
    }
}

/* Where a failure is: the path of the field's struct, "" at the top, or
 * one level down, "state." or "features[3]." (no type of lcac.idl nests
 * deeper).  Built only when a check fails: a valid sample - every sample
 * of a run - costs no formatting. */
typedef struct where {
    const char *field;  /* the enclosing struct's field below the top; NULL at the top */
    long long index;    /* its element in a sequence; -1 none */
    char *why;
    size_t why_size;
    int has_tick;       /* the top-level type has a tick: a refusal starts "tick T: " */
    long long tick;
} where;

static void where_prefix(const where *w, char *buf, size_t size)
{
    char tick[40] = "";
    if (w->has_tick)
        snprintf(tick, sizeof tick, "tick %lld: ", w->tick);
    if (!w->field)
        snprintf(buf, size, "%s", tick);
    else if (w->index < 0)
        snprintf(buf, size, "%s%s.", tick, w->field);
    else
        snprintf(buf, size, "%s%s[%lld].", tick, w->field, w->index);
}

static int refuse(const where *w, const lcac_fom_range *r, size_t i, const char *value,
                  const char *what)
{
    char idx[24] = "", prefix[160];
    if (r->count > 1 && r->kind != LCAC_FOM_STRING)
        snprintf(idx, sizeof idx, "[%zu]", i);
    where_prefix(w, prefix, sizeof prefix);
    snprintf(w->why, w->why_size, "%s%s%s = %s %s", prefix, r->field, idx, value, what);
    return -1;
}

static int out_of_range(const where *w, const lcac_fom_range *r, size_t i, const char *text)
{
    char bounds[96], what[112];
    range_bounds(r, bounds, sizeof bounds);
    snprintf(what, sizeof what, "outside %s", bounds);
    return refuse(w, r, i, text, what);
}

static int check_number(const where *w, const lcac_fom_range *r, size_t i, double v)
{
    if (v >= r->min && v <= r->max) /* NaN fails both */
        return 0;
    char text[40];
    snprintf(text, sizeof text, "%.17g", v);
    return out_of_range(w, r, i, text);
}

static int check_integer(const where *w, const lcac_fom_range *r, size_t i, long long v)
{
    /* compared as integers: near 9e18 a double no longer tells v from v + 1
     * (the bounds themselves are exact in both) */
    const int outside = v < (long long)r->min || v > (long long)r->max;
    const int off_step = r->kind == LCAC_FOM_TICK && r->step > 1 && v >= 0 && v % r->step != 0;
    if (!outside && !off_step)
        return 0;
    char text[32];
    snprintf(text, sizeof text, "%lld", v);
    if (outside)
        return out_of_range(w, r, i, text);
    char what[48];
    snprintf(what, sizeof what, "is not a multiple of %lld", r->step);
    return refuse(w, r, i, text, what);
}

static int check_type(const dds_topic_descriptor_t *desc, const unsigned char *s, const where *w);

/* The where of a struct one level down: field, element index (-1: none). */
static where where_below(const where *w, const char *field, long long index)
{
    where sub = *w;
    sub.field = field;
    sub.index = index;
    return sub;
}

static int check_sequence(const lcac_fom_range *r, const unsigned char *s, const where *w)
{
    dds_sequence_t seq;
    memcpy(&seq, s + r->offset, sizeof seq);
    if (seq._length > (uint32_t)r->max) {
        char text[32];
        snprintf(text, sizeof text, "%" PRIu32, seq._length);
        const lcac_fom_range length = {r->type, r->field, 0, 1, LCAC_FOM_I64, 0, r->max, 1, "",
                                       NULL, 0};
        return out_of_range(w, &length, 0, text);
    }
    if (seq._length > 0 && !seq._buffer)
        return refuse(w, r, 0, "NULL", "buffer with a length");
    for (uint32_t i = 0; i < seq._length; i++) {
        const where sub = where_below(w, r->field, (long long)i);
        if (check_type(r->sub, seq._buffer + (size_t)i * r->sub_size, &sub) != 0)
            return -1;
    }
    return 0;
}

/* One element i of entry r in sample s. */
static int check_element(const lcac_fom_range *r, size_t i, const unsigned char *s,
                         const where *w)
{
    const unsigned char *p = s + r->offset;
    double d;
    int32_t i32;
    int64_t i64;
    switch (r->kind) {
    case LCAC_FOM_F64:
        memcpy(&d, p + i * sizeof d, sizeof d);
        return check_number(w, r, i, d);
    case LCAC_FOM_I32:
        memcpy(&i32, p + i * sizeof i32, sizeof i32);
        return check_integer(w, r, i, i32);
    case LCAC_FOM_I64: case LCAC_FOM_TICK:
        memcpy(&i64, p + i * sizeof i64, sizeof i64);
        return check_integer(w, r, i, (long long)i64);
    case LCAC_FOM_BOOL:
        return p[0] <= 1 ? 0 : check_integer(w, r, 0, p[0]);
    case LCAC_FOM_STRING: {
        if (memchr(p, '\0', r->count))
            return 0;
        char prefix[160];
        where_prefix(w, prefix, sizeof prefix);
        snprintf(w->why, w->why_size, "%s%s not terminated within %zu characters", prefix,
                 r->field, r->count - 1);
        return -1;
    }
    case LCAC_FOM_STRUCT: {
        const where sub = where_below(w, r->field, -1);
        return check_type(r->sub, p, &sub);
    }
    case LCAC_FOM_SEQUENCE: return check_sequence(r, s, w);
    case LCAC_FOM_U64: return 0;
    }
    return 0;
}

static int check_type(const dds_topic_descriptor_t *desc, const unsigned char *s, const where *w)
{
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++) {
        const lcac_fom_range *r = &table[k];
        if (r->type != desc)
            continue;
        const size_t n = r->kind == LCAC_FOM_STRING ? 1 : r->count;
        for (size_t i = 0; i < n; i++)
            if (check_element(r, i, s, w) != 0)
                return -1;
    }
    return 0;
}

/* The where of a sample at the top: its tick, when the type has one. */
static where where_top(const dds_topic_descriptor_t *desc, const unsigned char *s, char *why,
                       size_t why_size)
{
    where w = {NULL, -1, why, why_size, 0, 0};
    for (size_t k = 0; k < sizeof table / sizeof table[0]; k++)
        if (table[k].type == desc && strcmp(table[k].field, "tick") == 0) {
            int64_t t;
            memcpy(&t, s + table[k].offset, sizeof t);
            w.has_tick = 1;
            w.tick = (long long)t;
            break;
        }
    return w;
}

int lcac_fom_check(const dds_topic_descriptor_t *desc, const void *sample, char *why,
                   size_t why_size)
{
    int known = 0;
    for (size_t k = 0; k < sizeof table / sizeof table[0] && !known; k++)
        known = table[k].type == desc;
    if (!known) {
        snprintf(why, why_size, "type %s has no ranges", desc ? desc->m_typename : "(none)");
        return -1;
    }
    const where w = where_top(desc, sample, why, why_size);
    return check_type(desc, sample, &w);
}
