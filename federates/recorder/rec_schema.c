/*
 * rec_schema.c - the recording's schema (rec_schema.h): the column tables
 * of every topic, the SQL names and types their fields take, and the
 * loop that creates a topic's table and prepares its INSERT.  The rows
 * themselves are rec_row.c's.
 */
#include "rec_schema.h"

#include <stdarg.h>
#include <stdio.h>

/* a string's n is its buffer's size, which reading it back needs */
#define COL(T, kind, field)                                                                        \
    {#field, kind, offsetof(T, field), (kind) == C_STR ? sizeof(((T *)0)->field) : 1}
#define ARR(T, kind, field, n) {#field, kind, offsetof(T, field), n}

typedef lcac_fom_CraftState CS;
static const rec_col cols_state[] = {
    ARR(CS, C_F64A, pos_ned_ft, 3), ARR(CS, C_F64A, quat_bn, 4), ARR(CS, C_F64A, vel_body_fps, 3),
    ARR(CS, C_F64A, rate_body_rps, 3), ARR(CS, C_F64A, c_bn, 9)};
typedef lcac_fom_TerrainPoints TP;
static const rec_col cols_points[] = {ARR(TP, C_F64A, alt_ft, 15), ARR(TP, C_I64A, point_tick, 15)};
typedef lcac_fom_TerrainMedia TM;
static const rec_col cols_media[] = {
    ARR(TM, C_F64A, friction_coef, 16), ARR(TM, C_I32A, terrain_type, 16),
    COL(TM, C_I32, water_segments),     COL(TM, C_I32, off_edges),
    COL(TM, C_FEATURES, features),
    COL(TM, C_I32, features_total),     COL(TM, C_I32, collision_count)};
typedef lcac_fom_FanFlow FF;
static const rec_col cols_fan[] = {COL(FF, C_F64, q_cfs), COL(FF, C_F64, dq_dp_cfs_per_psf),
                                   COL(FF, C_F64, p_ref_psf), COL(FF, C_F64, fan_speed_rpm)};
typedef lcac_fom_BagPressure BP;
static const rec_col cols_bag[] = {COL(BP, C_F64, p_bag_psf)};
typedef lcac_fom_PropulsionForces PF;
static const rec_col cols_prop[] = {ARR(PF, C_F64A, force_body_lbf, 3),
                                    ARR(PF, C_F64A, moment_body_ftlbf, 3),
                                    COL(PF, C_F64, rudder_fy_lbf)};
typedef lcac_fom_WeightBalance WB;
static const rec_col cols_weight[] = {
    COL(WB, C_F64, gross_weight_lbf), COL(WB, C_F64, mass_slug),
    ARR(WB, C_F64A, inertia_slugft2, 3), COL(WB, C_F64, ixz_slugft2),
    ARR(WB, C_F64A, gc_offset_body_ft, 3)};
typedef lcac_fom_OverlandForces OF;
static const rec_col cols_overland[] = {
    ARR(OF, C_F64A, force_body_lbf, 3),   ARR(OF, C_F64A, moment_body_ftlbf, 3),
    ARR(OF, C_F64A, p_cushion_psf, 3),    COL(OF, C_F64, p_bag_psf),
    ARR(OF, C_F64A, terrain_alt_ft, 25),  COL(OF, C_F64, cushion_fz_lbf),
    ARR(OF, C_F64A, jet_force_lbf, 2),    ARR(OF, C_F64A, friction_force_lbf, 2),
    COL(OF, C_F64, hull_fz_lbf),          ARR(OF, C_F64A, drag_momentum_lbf, 2),
    ARR(OF, C_F64A, drag_profile_lbf, 2), ARR(OF, C_F64A, drag_skirt_lbf, 2),
    COL(OF, C_F64, q_fan_cfs),
    COL(OF, C_F64, q_escape_cfs),         COL(OF, C_F64, escape_area_ft2),
    COL(OF, C_F64, volume_ft3),           COL(OF, C_I32, water_segments),
    COL(OF, C_I32, status)};
typedef lcac_fom_PilotControls PC;
static const rec_col cols_controls[] = {
    COL(PC, C_F64, lift_throttle), ARR(PC, C_F64A, prop_pitch, 2), ARR(PC, C_F64A, bow_thrust, 2),
    ARR(PC, C_F64A, bow_azimuth_rad, 2), COL(PC, C_F64, rudder_deg)};
typedef lcac_fom_CollisionEvent CE;
static const rec_col cols_collision[] = {COL(CE, C_STR, volume), COL(CE, C_BOOL, reached)};
typedef lcac_fom_InitialConditions IC;
static const rec_col cols_initial[] = {
    {"state_pos_ned_ft", C_F64A, offsetof(IC, state.pos_ned_ft), 3},
    {"state_quat_bn", C_F64A, offsetof(IC, state.quat_bn), 4},
    {"state_vel_body_fps", C_F64A, offsetof(IC, state.vel_body_fps), 3},
    {"state_rate_body_rps", C_F64A, offsetof(IC, state.rate_body_rps), 3},
    {"state_c_bn", C_F64A, offsetof(IC, state.c_bn), 9},
    ARR(IC, C_F64A, p_cushion_psf, 3), COL(IC, C_F64, p_bag_psf), COL(IC, C_F64, fan_speed_rpm)};
typedef lcac_fom_FederateStatus FS;
static const rec_col cols_status[] = {
    COL(FS, C_STR, federate),         COL(FS, C_STR, role),
    COL(FS, C_I32, state),            COL(FS, C_U64, fom_hash),
    COL(FS, C_U64, terrain_hash),     COL(FS, C_I64, late_inputs),
    COL(FS, C_I64, missed_deadlines), COL(FS, C_I64, rejected_samples),
    COL(FS, C_I64, first_late_tick),  COL(FS, C_F64, mean_period_s),
    COL(FS, C_F64, period_p50_error_s), COL(FS, C_F64, period_p99_error_s),
    COL(FS, C_F64, period_max_error_s), COL(FS, C_I64, freezes),
    COL(FS, C_I64, resets)};
typedef lcac_fom_FederationControl FC;
static const rec_col cols_control[] = {COL(FC, C_I32, serial), COL(FC, C_I32, command),
                                       COL(FC, C_I64, wall_time_ns), COL(FC, C_STR, argument)};

typedef lcac_fom_EntityState ES;
static const rec_col cols_entity[] = {
    COL(ES, C_F64, time_s),
    COL(ES, C_I32, site_id),                  COL(ES, C_I32, application_id),
    COL(ES, C_I32, entity_number),            COL(ES, C_I32, force_id),
    COL(ES, C_I32, entity_kind),              COL(ES, C_I32, entity_domain),
    COL(ES, C_I32, entity_country),           COL(ES, C_I32, entity_category),
    COL(ES, C_I32, entity_subcategory),       COL(ES, C_I32, entity_specific),
    COL(ES, C_I32, entity_extra),             COL(ES, C_STR, marking),
    ARR(ES, C_F64A, position_ecef_m, 3),      COL(ES, C_F64, latitude_deg),
    COL(ES, C_F64, longitude_deg),            COL(ES, C_F64, height_m),
    ARR(ES, C_F64A, orientation_ecef_rad, 3), ARR(ES, C_F64A, orientation_ned_rad, 3),
    ARR(ES, C_F64A, velocity_ecef_mps, 3),    ARR(ES, C_F64A, velocity_ned_mps, 3),
    ARR(ES, C_F64A, acceleration_ecef_mps2, 3), ARR(ES, C_F64A, angular_velocity_body_rps, 3),
    COL(ES, C_I32, dead_reckoning_algorithm), COL(ES, C_I32, appearance),
    COL(ES, C_BOOL, on_cushion)};

#define TOPIC(X, tick, cols)                                                                       \
    {&lcac_fom_topics[LCAC_FOM_T_##X], tick, cols, sizeof cols / sizeof cols[0]}

const rec_topic rec_topics[T_COUNT] = {
    TOPIC(CRAFT_STATE, offsetof(CS, tick), cols_state),
    TOPIC(TERRAIN_POINTS, offsetof(TP, tick), cols_points),
    TOPIC(TERRAIN_MEDIA, offsetof(TM, tick), cols_media),
    TOPIC(FAN_FLOW, offsetof(FF, tick), cols_fan),
    TOPIC(BAG_PRESSURE, offsetof(BP, tick), cols_bag),
    TOPIC(PROPULSION_FORCES, offsetof(PF, tick), cols_prop),
    TOPIC(WEIGHT_BALANCE, offsetof(WB, tick), cols_weight),
    TOPIC(OVERLAND_FORCES, offsetof(OF, tick), cols_overland),
    TOPIC(PILOT_CONTROLS, offsetof(PC, tick), cols_controls),
    TOPIC(COLLISION_EVENT, offsetof(CE, tick), cols_collision),
    TOPIC(INITIAL_CONDITIONS, offsetof(IC, state.tick), cols_initial),
    TOPIC(FEDERATE_STATUS, offsetof(FS, tick), cols_status),
    TOPIC(FEDERATION_CONTROL, offsetof(FC, tick), cols_control),
    TOPIC(ENTITY_STATE, offsetof(ES, tick), cols_entity),
};

const int rec_row_topics[REC_ROW_TOPICS] = {T_STATE, T_OVERLAND, T_PROP, T_FAN, T_MEDIA};

int rec_col_name(const rec_col *c, size_t i, char *buf, size_t size)
{
    const int w = rec_col_is_array(c) ? snprintf(buf, size, "%s_%zu", c->name, i)
                                      : snprintf(buf, size, "%s", c->name);
    return w >= 0 && (size_t)w < size ? 0 : -1;
}

size_t rec_topic_width(const rec_topic *t)
{
    size_t w = 1; /* negative_zeros */
    for (size_t i = 0; i < t->ncols; i++)
        w += rec_col_width(&t->cols[i]);
    return w;
}

void rec_sql_add(rec_sql *q, const char *fmt, ...)
{
    if (q->full)
        return;
    va_list ap;
    va_start(ap, fmt);
    const int w = vsnprintf(q->text + q->len, q->size - q->len, fmt, ap);
    va_end(ap);
    if (w < 0 || (size_t)w >= q->size - q->len)
        q->full = 1;
    else
        q->len += (size_t)w;
}

void rec_select_list(rec_sql *q, const rec_topic *t, const char *alias)
{
    char name[REC_NAME_LEN];
    for (size_t i = 0; i < t->ncols; i++)
        for (size_t e = 0; e < rec_col_width(&t->cols[i]); e++) {
            rec_col_name(&t->cols[i], e, name, sizeof name);
            rec_sql_add(q, ", %s.%s", alias, name);
        }
    rec_sql_add(q, ", %s.negative_zeros", alias);
}

int rec_exec_sql(sqlite3 *db, const char *sql, char *err, size_t err_size)
{
    char *msg = NULL;
    if (sqlite3_exec(db, sql, NULL, NULL, &msg) != SQLITE_OK) {
        lcac_fed_fail(err, err_size, "sqlite: %s: %s", sql, msg ? msg : sqlite3_errmsg(db));
        sqlite3_free(msg);
        return -1;
    }
    return 0;
}

/* The SQL type of a field's column (each element's, for an array). */
static const char *sql_type(enum col_kind k)
{
    switch (k) {
    case C_F64: case C_F64A: return "REAL";
    case C_STR: return "TEXT";
    case C_FEATURES: return "BLOB";
    default: return "INTEGER";
    }
}

int rec_table_create(sqlite3 *db, const rec_topic *t, sqlite3_stmt **ins, char *err,
                     size_t err_size)
{
    char create_buf[8192], insert_buf[8192], name[REC_NAME_LEN];
    rec_sql create = rec_sql_on(create_buf, sizeof create_buf);
    rec_sql insert = rec_sql_on(insert_buf, sizeof insert_buf);
    rec_sql_add(&create,
                "CREATE TABLE IF NOT EXISTS %s (tick INTEGER, craft_id INTEGER, "
                "source_ts_ns INTEGER",
                t->fom->name);
    rec_sql_add(&insert, "INSERT INTO %s VALUES (?,?,?", t->fom->name);
    for (size_t i = 0; i < t->ncols; i++)
        for (size_t e = 0; e < rec_col_width(&t->cols[i]); e++) {
            if (rec_col_name(&t->cols[i], e, name, sizeof name) != 0) {
                lcac_fed_fail(err, err_size, "the table %s: the field %s: a name over %d bytes",
                              t->fom->name, t->cols[i].name, REC_NAME_LEN - 1);
                return -1;
            }
            rec_sql_add(&create, ", %s %s", name, sql_type(t->cols[i].kind));
            rec_sql_add(&insert, ",?");
        }
    rec_sql_add(&create, ", negative_zeros TEXT)");
    rec_sql_add(&insert, ",?)");
    if (create.full || insert.full) {
        lcac_fed_fail(err, err_size, "the table %s: more columns than its SQL's %zu bytes hold",
                      t->fom->name, sizeof create_buf);
        return -1;
    }
    return rec_table_make(db, create_buf, insert_buf, ins, err, err_size);
}

int rec_table_make(sqlite3 *db, const char *create, const char *insert, sqlite3_stmt **ins,
                   char *err, size_t err_size)
{
    if (rec_exec_sql(db, create, err, err_size) != 0)
        return -1;
    if (sqlite3_prepare_v2(db, insert, -1, ins, NULL) != SQLITE_OK) {
        lcac_fed_fail(err, err_size, "sqlite: %s: %s", insert, sqlite3_errmsg(db));
        return -1;
    }
    return 0;
}
