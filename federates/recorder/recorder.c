/*
 * recorder.c - the recorder federate (recorder.h).
 *
 * Data flow: it reads every topic of the object model (idl/README.md, the
 * reader part of each topic's profile), takes what each reader holds, and
 * inserts every sample as a row of the topic's table.  Each table is
 * described once, column by column (name, kind, offset in the C sample),
 * so creating the tables, inserting and reading back are one loop each.
 * It knows the run's length from the scenario (lcac_sim_frame_count) and
 * keeps, for each craft of its set (--craft ID --craft-count N), which of
 * the five topics the CSV needs it holds for each frame; when every frame of
 * every craft is complete (and after a short drain for the last samples
 * nobody waits for) it commits, writes the CSV from the database, the same
 * code as `lcac-recorder --export`, and resigns.  With N > 1 it writes one
 * CSV per craft, the CSV's name with "-craft-ID" before its extension
 * (trajectory.csv -> trajectory-craft-1.csv, ...), after indexing the
 * tables by craft and tick.  Inserts go in one transaction per frame (the
 * commit when the frame is complete for every craft, or when nothing
 * came), so 300 craft keep up.  Its
 * status tick is the last frame T whose row it holds, which is the
 * launcher's progress.  It is no input of anyone: the others' steps never
 * wait for it, so it must be READY before the scenario starts (the
 * volatile topics keep nothing for a late reader).  In lockstep the
 * scenario holds a frame while the recorder's tick is too far behind
 * (scenario.c), as the writers keep only the last 64 samples per craft.
 */
#include "recorder.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sqlite3.h>

#include "fed_run.h"
#include "fom.h"
#include "fom_checks.h"
#include "lcac/config.h"
#include "load.h"
#include "sim.h"
#include "fed_input.h"
#include "rec_refused.h"

#define REC_TAKE_BATCH 256
#define REC_DRAIN_S 0.5            /* after the last frame: what else is on the way */
#define REC_IDLE_SLEEP_NS 2000000L /* 2 ms between polls when nothing came */
#define REC_COMMIT_S 0.05          /* a transaction per 50 ms of frames at most */
#define REC_STATUS_FRAMES 8        /* the tick published at least every 8 frames */
#define REC_FEATURE_BYTES 48
#define REC_REFUSALS_LOGGED 10    /* per topic, as a federate input logs its first ten */

enum col_kind { C_I32, C_I64, C_U64, C_F64, C_BOOL, C_STR, C_F64A, C_I32A, C_I64A, C_FEATURES };

typedef struct rec_col {
    const char *name;
    enum col_kind kind;
    size_t off;
    size_t n; /* array elements */
} rec_col;

#define NONE ((size_t)-1)
#define COL(T, kind, field) {#field, kind, offsetof(T, field), 1}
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

typedef struct rec_topic {
    const char *name;                     /* DDS topic and table */
    const dds_topic_descriptor_t *desc;
    const char *profile;                  /* the reader's */
    size_t tick_off, craft_off;           /* NONE: the type has none */
    const rec_col *cols;
    size_t ncols;
} rec_topic;

#define TOPIC(name, T, prof, tick, craft, cols)                                                    \
    {name, &T##_desc, prof, tick, craft, cols, sizeof cols / sizeof cols[0]}

enum { T_STATE, T_POINTS, T_MEDIA, T_FAN, T_BAG, T_PROP, T_WEIGHT, T_OVERLAND, T_CONTROLS,
       T_COLLISION, T_INITIAL, T_STATUS, T_CONTROL, T_COUNT };

static const rec_topic topics[T_COUNT] = {
    TOPIC(LCAC_TOPIC_CRAFT_STATE, lcac_fom_CraftState, "lcac::forces_owned_primary",
          offsetof(CS, tick), offsetof(CS, craft_id), cols_state),
    TOPIC(LCAC_TOPIC_TERRAIN_POINTS, lcac_fom_TerrainPoints, "lcac::points_50hz",
          offsetof(TP, tick), offsetof(TP, craft_id), cols_points),
    TOPIC(LCAC_TOPIC_TERRAIN_MEDIA, lcac_fom_TerrainMedia, "lcac::state_30hz", offsetof(TM, tick),
          offsetof(TM, craft_id), cols_media),
    TOPIC(LCAC_TOPIC_FAN_FLOW, lcac_fom_FanFlow, "lcac::state_30hz", offsetof(FF, tick),
          offsetof(FF, craft_id), cols_fan),
    TOPIC(LCAC_TOPIC_BAG_PRESSURE, lcac_fom_BagPressure, "lcac::forces_owned_primary",
          offsetof(BP, tick), offsetof(BP, craft_id), cols_bag),
    TOPIC(LCAC_TOPIC_PROPULSION_FORCES, lcac_fom_PropulsionForces, "lcac::state_30hz",
          offsetof(PF, tick), offsetof(PF, craft_id), cols_prop),
    TOPIC(LCAC_TOPIC_WEIGHT_BALANCE, lcac_fom_WeightBalance, "lcac::static_data",
          offsetof(WB, tick), offsetof(WB, craft_id), cols_weight),
    TOPIC(LCAC_TOPIC_OVERLAND_FORCES, lcac_fom_OverlandForces, "lcac::forces_owned_primary",
          offsetof(OF, tick), offsetof(OF, craft_id), cols_overland),
    TOPIC(LCAC_TOPIC_PILOT_CONTROLS, lcac_fom_PilotControls, "lcac::state_30hz",
          offsetof(PC, tick), offsetof(PC, craft_id), cols_controls),
    TOPIC(LCAC_TOPIC_COLLISION_EVENT, lcac_fom_CollisionEvent, "lcac::control",
          offsetof(CE, tick), offsetof(CE, craft_id), cols_collision),
    TOPIC(LCAC_TOPIC_INITIAL_CONDITIONS, lcac_fom_InitialConditions, "lcac::static_data",
          offsetof(IC, state.tick), offsetof(IC, craft_id), cols_initial),
    TOPIC(LCAC_TOPIC_FEDERATE_STATUS, lcac_fom_FederateStatus, "lcac::status", offsetof(FS, tick),
          NONE, cols_status),
    TOPIC(LCAC_TOPIC_FEDERATION_CONTROL, lcac_fom_FederationControl, "lcac::control",
          offsetof(FC, tick), NONE, cols_control),
};

/* The five topics a CSV row is made of. */
static const int row_topics[] = {T_STATE, T_OVERLAND, T_PROP, T_FAN, T_MEDIA};
#define ROW_TOPICS (sizeof row_topics / sizeof row_topics[0])

static void fail(char *err, size_t err_size, const char *fmt, const char *a, const char *b)
{
    if (err && err_size)
        snprintf(err, err_size, fmt, a, b);
}

static size_t elem_size(enum col_kind k)
{
    return k == C_I32A ? sizeof(int32_t) : k == C_I64A ? sizeof(int64_t) : sizeof(double);
}

/* ---- the database --------------------------------------------------------- */

static int exec_sql(sqlite3 *db, const char *sql, char *err, size_t err_size)
{
    char *msg = NULL;
    if (sqlite3_exec(db, sql, NULL, NULL, &msg) != SQLITE_OK) {
        fail(err, err_size, "sqlite: %s: %s", sql, msg ? msg : sqlite3_errmsg(db));
        sqlite3_free(msg);
        return -1;
    }
    return 0;
}

static const char *sql_type(enum col_kind k)
{
    switch (k) {
    case C_F64: return "REAL";
    case C_STR: return "TEXT";
    case C_F64A: case C_I32A: case C_I64A: case C_FEATURES: return "BLOB";
    default: return "INTEGER";
    }
}

/* CREATE TABLE and the prepared INSERT of one topic. */
static int table_create(sqlite3 *db, const rec_topic *t, sqlite3_stmt **ins, char *err,
                        size_t err_size)
{
    char create[2048], insert[2048];
    int nc = snprintf(create, sizeof create,
                      "CREATE TABLE IF NOT EXISTS %s (tick INTEGER, craft_id INTEGER, "
                      "source_ts_ns INTEGER",
                      t->name);
    int ni = snprintf(insert, sizeof insert, "INSERT INTO %s VALUES (?,?,?", t->name);
    for (size_t i = 0; i < t->ncols; i++) {
        nc += snprintf(create + nc, sizeof create - (size_t)nc, ", %s %s", t->cols[i].name,
                       sql_type(t->cols[i].kind));
        ni += snprintf(insert + ni, sizeof insert - (size_t)ni, ",?");
    }
    snprintf(create + nc, sizeof create - (size_t)nc, ")");
    snprintf(insert + ni, sizeof insert - (size_t)ni, ")");
    if (exec_sql(db, create, err, err_size) != 0)
        return -1;
    if (sqlite3_prepare_v2(db, insert, -1, ins, NULL) != SQLITE_OK) {
        fail(err, err_size, "sqlite: %s: %s", insert, sqlite3_errmsg(db));
        return -1;
    }
    return 0;
}

static int64_t get_i64(const void *s, size_t off)
{
    int64_t v;
    memcpy(&v, (const char *)s + off, sizeof v);
    return v;
}

static int32_t get_i32(const void *s, size_t off)
{
    int32_t v;
    memcpy(&v, (const char *)s + off, sizeof v);
    return v;
}

/* The feature sequence as its BLOB (REC_FEATURE_BYTES each); buf holds 64. */
static size_t features_pack(const dds_sequence_lcac_fom_Feature *seq, unsigned char *buf)
{
    size_t n = seq->_length <= lcac_fom_MAX_FEATURES ? seq->_length : lcac_fom_MAX_FEATURES;
    memset(buf, 0, n * REC_FEATURE_BYTES);
    for (size_t i = 0; i < n; i++) {
        const lcac_fom_Feature *ft = &seq->_buffer[i];
        unsigned char *p = buf + i * REC_FEATURE_BYTES;
        memcpy(p, ft->base_ned_ft, 3 * sizeof(double));
        memcpy(p + 24, &ft->radius_ft, sizeof(double));
        memcpy(p + 32, &ft->height_ft, sizeof(double));
        memcpy(p + 40, &ft->type, sizeof(int32_t));
    }
    return n * REC_FEATURE_BYTES;
}

/* Insert one sample; 0 or -1 (message in err). */
static int row_insert(sqlite3_stmt *st, const rec_topic *t, const void *s, int64_t ts_ns,
                      char *err, size_t err_size)
{
    unsigned char feat[lcac_fom_MAX_FEATURES * REC_FEATURE_BYTES];
    sqlite3_reset(st);
    sqlite3_bind_int64(st, 1, get_i64(s, t->tick_off));
    if (t->craft_off == NONE)
        sqlite3_bind_null(st, 2);
    else
        sqlite3_bind_int(st, 2, get_i32(s, t->craft_off));
    sqlite3_bind_int64(st, 3, ts_ns);
    for (size_t i = 0; i < t->ncols; i++) {
        const rec_col *c = &t->cols[i];
        const char *p = (const char *)s + c->off;
        const int k = (int)i + 4;
        double d;
        uint64_t u;
        switch (c->kind) {
        case C_I32: sqlite3_bind_int(st, k, get_i32(s, c->off)); break;
        case C_I64: sqlite3_bind_int64(st, k, get_i64(s, c->off)); break;
        case C_U64: /* stored as its two's-complement bits */
            memcpy(&u, p, sizeof u);
            sqlite3_bind_int64(st, k, (sqlite3_int64)u);
            break;
        case C_F64:
            memcpy(&d, p, sizeof d);
            sqlite3_bind_double(st, k, d);
            break;
        case C_BOOL: sqlite3_bind_int(st, k, *(const bool *)p ? 1 : 0); break;
        case C_STR: sqlite3_bind_text(st, k, p, -1, SQLITE_TRANSIENT); break;
        case C_F64A: case C_I32A: case C_I64A:
            sqlite3_bind_blob(st, k, p, (int)(c->n * elem_size(c->kind)), SQLITE_TRANSIENT);
            break;
        case C_FEATURES: {
            size_t n = features_pack((const dds_sequence_lcac_fom_Feature *)(const void *)p, feat);
            sqlite3_bind_blob(st, k, feat, (int)n, SQLITE_TRANSIENT);
            break;
        }
        }
    }
    if (sqlite3_step(st) != SQLITE_DONE) {
        fail(err, err_size, "sqlite: insert into %s: %s", t->name,
             sqlite3_errmsg(sqlite3_db_handle(st)));
        return -1;
    }
    return 0;
}

/* Read the named columns of one row back into a sample (the inverse of
 * row_insert for the fields the CSV needs); 0, or -1 on a wrong BLOB size. */
static int row_read(sqlite3_stmt *st, int first, const rec_topic *t, void *s)
{
    for (size_t i = 0; i < t->ncols; i++) {
        const rec_col *c = &t->cols[i];
        char *p = (char *)s + c->off;
        const int k = first + (int)i;
        switch (c->kind) {
        case C_I32: {
            int32_t v = sqlite3_column_int(st, k);
            memcpy(p, &v, sizeof v);
            break;
        }
        case C_F64: {
            double v = sqlite3_column_double(st, k);
            memcpy(p, &v, sizeof v);
            break;
        }
        case C_F64A: case C_I32A: case C_I64A: {
            const size_t n = c->n * elem_size(c->kind);
            const void *b = sqlite3_column_blob(st, k);
            if ((size_t)sqlite3_column_bytes(st, k) != n || !b)
                return -1;
            memcpy(p, b, n);
            break;
        }
        default: break; /* not needed for the CSV */
        }
    }
    return 0;
}

/* ---- the CSV -------------------------------------------------------------- */

/* One CSV row from the five samples of frame T. */
static void row_from_samples(const lcac_fom_CraftState *s, const lcac_fom_OverlandForces *o,
                             const lcac_fom_PropulsionForces *p, const lcac_fom_FanFlow *fan,
                             const lcac_fom_TerrainMedia *m, struct lcac_csv_row *w)
{
    lcac_craft_state st;
    memset(&st, 0, sizeof st);
    memcpy(st.pos_ned_ft, s->pos_ned_ft, sizeof st.pos_ned_ft);
    memcpy(st.quat_bn, s->quat_bn, sizeof st.quat_bn);
    memcpy(st.vel_body_fps, s->vel_body_fps, sizeof st.vel_body_fps);
    memcpy(st.rate_body_rps, s->rate_body_rps, sizeof st.rate_body_rps);
    /* the Euler angles of the quaternion as published, as lcac-sim's row
     * takes them: normalising it here first (lcac_state_update_matrix)
     * would round it twice and can change their last bit */
    w->tick = s->tick;
    w->north_ft = st.pos_ned_ft[0];
    w->east_ft = st.pos_ned_ft[1];
    w->alt_ft = -st.pos_ned_ft[2];
    lcac_state_euler(&st, &w->roll_rad, &w->pitch_rad, &w->yaw_rad);
    for (int i = 0; i < 3; i++) {
        w->vel_body_fps[i] = st.vel_body_fps[i];
        w->rate_body_rps[i] = st.rate_body_rps[i];
        w->force_body_lbf[i] = o->force_body_lbf[i];
        w->moment_body_ftlbf[i] = o->moment_body_ftlbf[i];
    }
    w->p_bag_psf = o->p_bag_psf;
    for (int c = 0; c < LCAC_COMPARTMENTS; c++)
        w->p_psf[c] = o->p_cushion_psf[c];
    w->q_fan_cfs = o->q_fan_cfs;
    w->cushion_fz_lbf = o->cushion_fz_lbf;
    for (int i = 0; i < 2; i++) {
        w->jet_force_lbf[i] = o->jet_force_lbf[i];
        w->friction_force_lbf[i] = o->friction_force_lbf[i];
    }
    w->hull_fz_lbf = o->hull_fz_lbf;
    for (int i = 0; i < 2; i++) {
        w->drag_momentum_lbf[i] = o->drag_momentum_lbf[i];
        w->drag_profile_lbf[i] = o->drag_profile_lbf[i];
        w->drag_skirt_lbf[i] = o->drag_skirt_lbf[i];
    }
    w->thrust_fx_lbf = p->force_body_lbf[0];
    w->thrust_mz_ftlbf = p->moment_body_ftlbf[2];
    w->rudder_fy_lbf = p->rudder_fy_lbf;
    w->fan_speed_rpm = fan->fan_speed_rpm;
    w->escape_area_ft2 = o->escape_area_ft2;
    w->volume_ft3 = o->volume_ft3;
    w->q_escape_cfs = o->q_escape_cfs;
    w->water_segments = o->water_segments;
    w->collisions = m->collision_count > 0 ? (size_t)m->collision_count : 0;
}

/* The SELECT list of a topic's fields, prefixed by alias. */
static int select_cols(char *buf, size_t size, const rec_topic *t, const char *alias)
{
    int n = 0;
    for (size_t i = 0; i < t->ncols && (size_t)n < size; i++)
        n += snprintf(buf + n, size - (size_t)n, ", %s.%s", alias, t->cols[i].name);
    return n;
}

/* The last sample of each craft first..last and tick of one topic, as the
 * indexed temporary table last_TOPIC: the CSV's join then looks each row up
 * by (craft, tick) instead of scanning (300 craft x 1800 frames would be a
 * quadratic join of subqueries).  0, or -1 with a message in err. */
static int last_of(sqlite3 *db, const rec_topic *t, int first, int last, char *err,
                   size_t err_size)
{
    char sql[1024];
    snprintf(sql, sizeof sql,
             "DROP TABLE IF EXISTS temp.last_%s; "
             "CREATE TEMP TABLE last_%s AS SELECT * FROM %s WHERE rowid IN "
             "(SELECT max(rowid) FROM %s WHERE craft_id BETWEEN %d AND %d GROUP BY craft_id, "
             "tick); CREATE INDEX temp.last_%s_craft_tick ON last_%s (craft_id, tick)",
             t->name, t->name, t->name, t->name, first, last, t->name, t->name);
    return exec_sql(db, sql, err, err_size);
}

/* The CSV of craft id of a set of n: path itself for n = 1, else
 * "-craft-ID" before its extension (trajectory-craft-3.csv). */
static void craft_csv_path(const char *path, int id, int n, char *out, size_t size)
{
    if (n <= 1 || strcmp(path, "-") == 0) {
        snprintf(out, size, "%s", path);
        return;
    }
    const char *slash = strrchr(path, '/');
    const char *dot = strrchr(path, '.');
    if (!dot || (slash && dot < slash))
        dot = path + strlen(path);
    snprintf(out, size, "%.*s-craft-%d%s", (int)(dot - path), path, id, dot);
}

/* One craft's CSV file, opened with its header (stdout for "-"). */
static FILE *csv_open(const char *path, char *err, size_t err_size)
{
    FILE *out = strcmp(path, "-") == 0 ? stdout : fopen(path, "w");
    if (!out) {
        fail(err, err_size, "cannot write the CSV '%s': %s", path, strerror(errno));
        return NULL;
    }
    lcac_csv_header(out);
    return out;
}

static int csv_close(FILE *out, const char *path, char *err, size_t err_size)
{
    if (out && out != stdout && fclose(out) != 0) {
        fail(err, err_size, "writing the CSV '%s': %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* Write the CSVs of craft first .. first + count - 1 from db (csv_path,
 * or craft_csv_path's names when count > 1) with one query ordered by craft
 * and tick: a row for every tick that has all five samples.  The rows of
 * the last craft written, or -1. */
static long long csv_from_db(sqlite3 *db, int first, int count, const char *csv_path,
                             char *err, size_t err_size)
{
    static const char *const alias[ROW_TOPICS] = {"s", "o", "p", "f", "m"};
    for (size_t i = 0; i < ROW_TOPICS; i++)
        if (last_of(db, &topics[row_topics[i]], first, first + count - 1, err, err_size) != 0)
            return -1;
    char sql[8192];
    int n = snprintf(sql, sizeof sql, "SELECT s.craft_id, s.tick");
    for (size_t i = 0; i < ROW_TOPICS; i++)
        n += select_cols(sql + n, sizeof sql - (size_t)n, &topics[row_topics[i]], alias[i]);
    n += snprintf(sql + n, sizeof sql - (size_t)n, " FROM ");
    for (size_t i = 0; i < ROW_TOPICS; i++) {
        if (i > 0)
            n += snprintf(sql + n, sizeof sql - (size_t)n, " JOIN ");
        n += snprintf(sql + n, sizeof sql - (size_t)n, "last_%s %s", topics[row_topics[i]].name,
                      alias[i]);
        if (i > 0)
            n += snprintf(sql + n, sizeof sql - (size_t)n,
                          " ON %s.tick = s.tick AND %s.craft_id = s.craft_id", alias[i],
                          alias[i]);
    }
    snprintf(sql + n, sizeof sql - (size_t)n, " ORDER BY s.craft_id, s.tick");

    sqlite3_stmt *st = NULL;
    if (sqlite3_prepare_v2(db, sql, -1, &st, NULL) != SQLITE_OK) {
        fail(err, err_size, "sqlite: the CSV query: %s%s", sqlite3_errmsg(db),
             " (is this a recording of lcac-recorder?)");
        return -1;
    }
    char path[4096];
    int craft = first; /* the craft of the open file */
    craft_csv_path(csv_path, craft, count, path, sizeof path);
    FILE *out = csv_open(path, err, err_size);
    if (!out) {
        sqlite3_finalize(st);
        return -1;
    }
    long long rows = 0;
    int rc;
    while ((rc = sqlite3_step(st)) == SQLITE_ROW) {
        const int row_craft = sqlite3_column_int(st, 0);
        while (out && craft < row_craft && craft < first + count - 1) { /* the next craft's */
            const int closed = csv_close(out, path, err, err_size);
            craft_csv_path(csv_path, ++craft, count, path, sizeof path);
            out = closed == 0 ? csv_open(path, err, err_size) : NULL;
            rows = 0;
        }
        if (!out) {
            rows = -1;
            break;
        }
        lcac_fom_CraftState s = {0};
        lcac_fom_OverlandForces o = {0};
        lcac_fom_PropulsionForces p = {0};
        lcac_fom_FanFlow fan = {0};
        lcac_fom_TerrainMedia m = {0};
        void *samples[ROW_TOPICS] = {&s, &o, &p, &fan, &m};
        int k = 2;
        int bad = 0;
        for (size_t i = 0; i < ROW_TOPICS; i++) {
            const rec_topic *t = &topics[row_topics[i]];
            bad |= row_read(st, k, t, samples[i]);
            k += (int)t->ncols;
        }
        s.tick = sqlite3_column_int64(st, 1);
        if (bad) {
            char tick[32];
            snprintf(tick, sizeof tick, "%lld", (long long)s.tick);
            fail(err, err_size, "the recording's tick %s: %s", tick, "an array of the wrong size");
            rows = -1;
            break;
        }
        struct lcac_csv_row w;
        row_from_samples(&s, &o, &p, &fan, &m, &w);
        lcac_csv_write_row(out, &w);
        rows++;
    }
    if (rows >= 0 && rc != SQLITE_DONE) {
        fail(err, err_size, "sqlite: reading the recording: %s%s", sqlite3_errmsg(db), "");
        rows = -1;
    }
    sqlite3_finalize(st);
    if (csv_close(out, path, err, err_size) != 0)
        rows = -1;
    /* craft without a row: their files hold the header alone */
    while (rows >= 0 && craft < first + count - 1) {
        craft_csv_path(csv_path, ++craft, count, path, sizeof path);
        out = csv_open(path, err, err_size);
        rows = out && csv_close(out, path, err, err_size) == 0 ? 0 : -1;
    }
    return rows;
}

long long lcac_recorder_export(const char *db_path, int craft_id, const char *csv_path, char *err,
                               size_t err_size)
{
    sqlite3 *db = NULL;
    if (sqlite3_open_v2(db_path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK) {
        fail(err, err_size, "cannot open the recording '%s': %s", db_path,
             db ? sqlite3_errmsg(db) : "out of memory");
        sqlite3_close(db);
        return -1;
    }
    const long long rows = csv_from_db(db, craft_id, 1, csv_path, err, err_size);
    sqlite3_close(db);
    return rows;
}

/* ---- the federate --------------------------------------------------------- */

typedef struct recorder {
    lcac_fed *fed;
    sqlite3 *db;
    dds_entity_t readers[T_COUNT];
    sqlite3_stmt *insert[T_COUNT];
    sqlite3_stmt *refused_insert; /* the refused table (rec_refused.h) */
    long long counts[T_COUNT];
    long long refused[T_COUNT];   /* samples refused, per topic */
    long long frames;             /* the run's frames: the scenario's, after the last reset */
    long long scenario_frames;    /* the scenario's own */
    int craft_id, ncraft;         /* the set: craft_id .. craft_id + ncraft - 1 */
    unsigned char *have;          /* frames x ncraft x ROW_TOPICS: the craft's sample is held */
    int *held;                    /* frames: how many of have's ncraft x ROW_TOPICS are set */
    long long complete;           /* frames with all five of every craft, counted from 0 */
    int in_txn;
} recorder;

static void recorder_close(recorder *r)
{
    for (int i = 0; i < T_COUNT; i++)
        if (r->insert[i])
            sqlite3_finalize(r->insert[i]);
    if (r->refused_insert)
        sqlite3_finalize(r->refused_insert);
    if (r->db) {
        if (r->in_txn)
            sqlite3_exec(r->db, "COMMIT", NULL, NULL, NULL);
        sqlite3_close(r->db);
    }
    free(r->have);
    free(r->held);
    if (r->fed)
        lcac_fed_resign(r->fed);
}

static int recorder_open(recorder *r, const lcac_fed_options *o, const lcac_recorder_files *files,
                         char *err, size_t err_size)
{
    const char *path = files->db_path ? files->db_path : ":memory:";
    if (files->db_path)
        remove(files->db_path); /* a recording is of one run */
    if (sqlite3_open(path, &r->db) != SQLITE_OK) {
        fail(err, err_size, "cannot create the recording '%s': %s", path,
             r->db ? sqlite3_errmsg(r->db) : "out of memory");
        return -1;
    }
    /* a 32 MB page cache: 300 craft insert about 190,000 rows a second */
    if (exec_sql(r->db,
                 "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA cache_size=-32768",
                 err, err_size) != 0)
        return -1;
    for (int i = 0; i < T_COUNT; i++)
        if (table_create(r->db, &topics[i], &r->insert[i], err, err_size) != 0)
            return -1;
    if (rec_refused_create(r->db, &r->refused_insert, err, err_size) != 0)
        return -1;
    r->fed = lcac_fed_join(o, err, err_size);
    if (!r->fed)
        return -1;
    for (int i = 0; i < T_COUNT; i++) {
        dds_entity_t tp = lcac_fed_topic(r->fed, topics[i].desc, topics[i].name);
        r->readers[i] = tp < 0 ? tp : lcac_fed_reader(r->fed, tp, topics[i].profile);
        if (r->readers[i] < 0) {
            fail(err, err_size, "cannot read the topic %s: %s", topics[i].name,
                 dds_strretcode(r->readers[i]));
            return -1;
        }
    }
    return 0;
}

/* The have flags of frame f: ncraft x ROW_TOPICS. */
static size_t have_at(const recorder *r, long long f, int k, size_t slot)
{
    return ((size_t)f * (size_t)r->ncraft + (size_t)k) * ROW_TOPICS + slot;
}

/* Note a sample of one of the CSV's topics for the progress (O(1): a
 * count per frame, so 300 craft cost no scan). */
static void note_frame(recorder *r, int topic, const void *s)
{
    int slot = -1;
    for (size_t i = 0; i < ROW_TOPICS; i++)
        if (row_topics[i] == topic)
            slot = (int)i;
    if (slot < 0)
        return;
    const long long k = (long long)get_i32(s, topics[topic].craft_off) - r->craft_id;
    if (k < 0 || k >= r->ncraft)
        return;
    const int64_t tick = get_i64(s, topics[topic].tick_off);
    if (tick < 0 || tick % LCAC_FRAME_TICKS != 0 || tick / LCAC_FRAME_TICKS >= r->frames)
        return;
    const long long f = tick / LCAC_FRAME_TICKS;
    unsigned char *h = &r->have[have_at(r, f, (int)k, (size_t)slot)];
    if (!*h) {
        *h = 1;
        r->held[f]++;
    }
    while (r->complete < r->frames && r->held[r->complete] == r->ncraft * (int)ROW_TOPICS)
        r->complete++;
}

/* A RESET at tick R (fed_run.h) makes the run R / 5 frames longer than
 * the scenario: the recording goes on to R + the scenario's length; a
 * RESTORE at R of the save at S (origin O then) to R + the scenario's
 * length - (S - O). */
static int note_control(recorder *r, const lcac_fom_FederationControl *c, char *err,
                        size_t err_size)
{
    if (c->serial <= 0 || (c->command != lcac_fom_RESET && c->command != lcac_fom_RESTORE) ||
        c->tick < 0 || c->tick % LCAC_FRAME_TICKS != 0 || c->tick / LCAC_FRAME_TICKS > r->frames)
        return 0;
    long long done_ticks = 0; /* of the scenario, at the restore's tick */
    if (c->command == lcac_fom_RESTORE) {
        char name[LCAC_FED_NAME_LEN];
        long long s_tick, s_origin;
        if (lcac_fed_parse_restore(c->argument, name, sizeof name, &s_tick, &s_origin) != 0 ||
            (s_tick - s_origin) % LCAC_FRAME_TICKS != 0)
            return 0;
        done_ticks = s_tick - s_origin;
    }
    const long long frames =
        c->tick / LCAC_FRAME_TICKS + r->scenario_frames - done_ticks / LCAC_FRAME_TICKS;
    if (frames <= r->frames)
        return 0;
    const size_t per_frame = (size_t)r->ncraft * ROW_TOPICS;
    unsigned char *have = realloc(r->have, (size_t)frames * per_frame);
    if (have)
        r->have = have;
    int *held = have ? realloc(r->held, (size_t)frames * sizeof *held) : NULL;
    if (!have || !held) {
        fail(err, err_size, "out of memory%s%s", "", "");
        return -1;
    }
    r->held = held;
    memset(have + (size_t)r->frames * per_frame, 0, (size_t)(frames - r->frames) * per_frame);
    memset(held + r->frames, 0, (size_t)(frames - r->frames) * sizeof *held);
    lcac_fed_log(r->fed, "%s at tick %lld: recording %lld frames instead of %lld",
                 lcac_fed_command_name(c->command), (long long)c->tick, frames, r->frames);
    r->frames = frames;
    return 0;
}

/* Whether the writer of a sample owns its topic (fed_admit.h).  A writer
 * whose status has not come yet (a federate just joining writes its static
 * data first) is waited for, at most the runtime's grace: the recorder is
 * off every step's path, and the wait happens once per participant. */
static enum lcac_fed_verdict writer_verdict(recorder *r, int topic_index,
                                            const dds_sample_info_t *info, const char **why)
{
    const rec_topic *t = &topics[topic_index];
    dds_guid_t who;
    enum lcac_fed_verdict v = lcac_fed_sample_verdict(r->fed, r->readers[topic_index], t->name,
                                                      info->publication_handle, &who, why);
    const double t0 = lcac_fed_monotonic_s();
    for (int guard = 0; v == LCAC_FED_UNKNOWN && guard < 100000; guard++) {
        nanosleep(&(struct timespec){0, 2000000L}, NULL);
        lcac_fed_poll_peers(r->fed, NULL, 0);
        v = lcac_fed_participant_verdict(r->fed, &who, t->name, lcac_fed_monotonic_s() - t0,
                                         why);
    }
    return v;
}

/* Whether the recording takes this sample as data: its type's check
 * (fom_checks.h, the federates' own) and, for a per-craft type, a craft of
 * the set.  1, or 0 with the reason in why. */
static int sample_accepted(recorder *r, int topic_index, const void *sample,
                           const dds_sample_info_t *info, char *why, size_t why_size)
{
    const rec_topic *t = &topics[topic_index];
    const char *unowned = NULL;
    if (writer_verdict(r, topic_index, info, &unowned) != LCAC_FED_ADMITTED) {
        snprintf(why, why_size, "%s", unowned);
        return 0;
    }
    const lcac_fed_validate_fn check = lcac_fed_validator(t->desc);
    if (!check) {
        snprintf(why, why_size, "no check for the type %s", t->desc->m_typename);
        return 0;
    }
    if (check(sample, why, why_size) != 0)
        return 0;
    if (t->craft_off != NONE) {
        const long long craft = get_i32(sample, t->craft_off);
        if (craft < r->craft_id || craft >= (long long)r->craft_id + r->ncraft) {
            snprintf(why, why_size, "craft %lld is not recorded (craft %d .. %d)", craft,
                     r->craft_id, r->craft_id + r->ncraft - 1);
            return 0;
        }
    }
    return 1;
}

/* A refused sample: into the refused table only, counted, the first few logged. */
static int refuse_sample(recorder *r, int i, const void *s, const char *why, char *err,
                         size_t err_size)
{
    const rec_topic *t = &topics[i];
    if (r->refused[i]++ < REC_REFUSALS_LOGGED)
        lcac_fed_log(r->fed, "%s: sample refused: %s", t->name, why);
    long long total = 0;
    for (int k = 0; k < T_COUNT; k++)
        total += r->refused[k];
    lcac_fed_set_counters(r->fed, 0, 0, total);
    const int has_craft = t->craft_off != NONE;
    return rec_refused_insert(r->refused_insert, t->name, (long long)get_i64(s, t->tick_off),
                              has_craft, has_craft ? get_i32(s, t->craft_off) : 0, why, err,
                              err_size);
}

/* One sample taken from topic i's reader: its row (or its refusal). */
static int take_sample(recorder *r, int i, const void *s, const dds_sample_info_t *info,
                       char *err, size_t err_size)
{
    if (!r->in_txn) {
        if (exec_sql(r->db, "BEGIN", err, err_size) != 0)
            return -1;
        r->in_txn = 1;
    }
    char why[256];
    if (!sample_accepted(r, i, s, info, why, sizeof why))
        return refuse_sample(r, i, s, why, err, err_size);
    int rc = row_insert(r->insert[i], &topics[i], s, info->source_timestamp, err, err_size);
    r->counts[i]++;
    if (i == T_CONTROL && rc == 0)
        rc = note_control(r, s, err, err_size);
    note_frame(r, i, s);
    return rc;
}

/* Take every reader's samples into the database; samples taken, or -1. */
static int recorder_poll(recorder *r, char *err, size_t err_size)
{
    int taken = 0;
    for (int i = 0; i < T_COUNT; i++) {
        void *ptrs[REC_TAKE_BATCH] = {NULL};
        dds_sample_info_t infos[REC_TAKE_BATCH];
        dds_return_t n;
        while ((n = dds_take(r->readers[i], ptrs, infos, REC_TAKE_BATCH, REC_TAKE_BATCH)) > 0) {
            int rc = 0;
            for (int k = 0; k < n && rc == 0; k++) {
                if (!infos[k].valid_data)
                    continue;
                rc = take_sample(r, i, ptrs[k], &infos[k], err, err_size);
                taken++;
            }
            dds_return_loan(r->readers[i], ptrs, n);
            if (rc != 0)
                return -1;
        }
        if (n < 0) {
            fail(err, err_size, "dds_take on %s: %s", topics[i].name, dds_strretcode(n));
            return -1;
        }
    }
    return taken;
}

/* The refusals of the run, per topic, in the log (the status carries the sum). */
static void log_refused(const recorder *r)
{
    char buf[1024] = "";
    size_t n = 0;
    for (int i = 0; i < T_COUNT && n < sizeof buf; i++)
        if (r->refused[i] > 0) {
            const int w = snprintf(buf + n, sizeof buf - n, "%s%s %lld", n ? ", " : "",
                                   topics[i].name, r->refused[i]);
            n += w > 0 ? (size_t)w : 0;
        }
    lcac_fed_log(r->fed, "refused samples: %s", n ? buf : "none");
}

static int recorder_commit(recorder *r, char *err, size_t err_size)
{
    if (!r->in_txn)
        return 0;
    r->in_txn = 0;
    return exec_sql(r->db, "COMMIT", err, err_size);
}

/* The first frame still missing a sample, for the timeout message. */
static void missing_message(const recorder *r, char *buf, size_t size)
{
    const long long f = r->complete;
    if (f >= r->frames) {
        snprintf(buf, size, "nothing");
        return;
    }
    int n = snprintf(buf, size, "tick %lld:", f * LCAC_FRAME_TICKS);
    int c = 0; /* the first craft missing one */
    while (c < r->ncraft - 1) {
        size_t k = 0;
        while (k < ROW_TOPICS && r->have[have_at(r, f, c, k)])
            k++;
        if (k < ROW_TOPICS)
            break;
        c++;
    }
    if (r->ncraft > 1 && n >= 0 && (size_t)n < size)
        n += snprintf(buf + n, size - (size_t)n, " craft %d", r->craft_id + c);
    for (size_t k = 0; k < ROW_TOPICS && n >= 0 && (size_t)n < size; k++)
        if (!r->have[have_at(r, f, c, k)])
            n += snprintf(buf + n, size - (size_t)n, " %s", topics[row_topics[k]].name);
}

/* Many craft: the CSV queries select by craft and tick, so index those
 * once after the run (cheaper than keeping an index during it). */
static int index_row_tables(sqlite3 *db, char *err, size_t err_size)
{
    for (size_t i = 0; i < ROW_TOPICS; i++) {
        char sql[256];
        snprintf(sql, sizeof sql, "CREATE INDEX IF NOT EXISTS %s_craft_tick ON %s (craft_id, tick)",
                 topics[row_topics[i]].name, topics[row_topics[i]].name);
        if (exec_sql(db, sql, err, err_size) != 0)
            return -1;
    }
    return 0;
}

/* Every craft's CSV; 0, or -1 with a message in err. */
static int write_csvs(recorder *r, const char *csv_path, char *err, size_t err_size)
{
    if (r->ncraft > 1 && index_row_tables(r->db, err, err_size) != 0)
        return -1;
    const long long rows = csv_from_db(r->db, r->craft_id, r->ncraft, csv_path, err, err_size);
    if (rows < 0)
        return -1;
    if (r->ncraft == 1) {
        lcac_fed_log(r->fed, "wrote %lld rows to %s", rows, csv_path);
    } else {
        char a[4096], b[4096];
        craft_csv_path(csv_path, r->craft_id, r->ncraft, a, sizeof a);
        craft_csv_path(csv_path, r->craft_id + r->ncraft - 1, r->ncraft, b, sizeof b);
        lcac_fed_log(r->fed, "wrote the CSVs of %d craft: %s .. %s (%lld rows in the last)",
                     r->ncraft, a, b, rows);
    }
    return 0;
}

static long long scenario_frames(const char *scenario, char *err, size_t err_size)
{
    lcac_terrain_types types;
    lcac_scenario sc;
    if (lcac_load_types(NULL, &types, err, err_size) != 0 ||
        lcac_load_scenario(scenario, &types, &sc, err, err_size) != 0)
        return -1;
    const long long frames = lcac_sim_frame_count(&sc);
    lcac_scenario_free(&sc);
    return frames;
}

int lcac_recorder_run(const lcac_fed_options *o, const lcac_recorder_files *files, char *err,
                      size_t err_size)
{
    recorder r;
    memset(&r, 0, sizeof r);
    r.frames = r.scenario_frames = scenario_frames(o->scenario, err, err_size);
    if (r.frames <= 0) {
        if (r.frames == 0)
            fail(err, err_size, "the scenario '%s' has no frames%s", o->scenario, "");
        return -1;
    }
    r.craft_id = o->craft_id;
    r.ncraft = o->craft_count > 0 ? o->craft_count : 1;
    r.have = calloc((size_t)r.frames * (size_t)r.ncraft, ROW_TOPICS);
    r.held = calloc((size_t)r.frames, sizeof *r.held);
    if (!r.have || !r.held) {
        free(r.have);
        free(r.held);
        fail(err, err_size, "out of memory%s%s", "", "");
        return -1;
    }
    if (recorder_open(&r, o, files, err, err_size) != 0) {
        recorder_close(&r);
        return -1;
    }
    lcac_fed_set_state(r.fed, lcac_fom_READY, -1);
    lcac_fed_log(r.fed, "recording %s, %lld frames of %d craft, into %s", o->scenario, r.frames,
                 r.ncraft, files->db_path ? files->db_path : "memory");

    int rc = 0;
    double last_sample = lcac_fed_monotonic_s(), done_at = -1.0;
    long long reported = 0, flushed = 0;
    double committed_at = last_sample;
    while (!lcac_fed_should_stop(r.fed)) {
        char peer_err[256];
        if (lcac_fed_poll_peers(r.fed, peer_err, sizeof peer_err) != 0) {
            lcac_fed_set_state(r.fed, lcac_fom_REFUSED, -1);
            fail(err, err_size, "refused: %s%s", peer_err, "");
            rc = -1;
            break;
        }
        const int taken = recorder_poll(&r, err, err_size);
        if (taken < 0) {
            rc = -1;
            break;
        }
        const double now = lcac_fed_monotonic_s();
        if (taken > 0)
            last_sample = now;
        /* one transaction per 50 ms, not per frame or per idle poll: a
         * lockstep run at thousands of frames a second would commit about
         * as often, each commit a WAL append; what is held is committed
         * within 50 ms and at the end */
        if (r.in_txn && now - committed_at >= REC_COMMIT_S) {
            if (recorder_commit(&r, err, err_size) != 0) {
                rc = -1;
                break;
            }
            committed_at = now;
        }
        if (r.complete > reported) {
            reported = r.complete;
            lcac_fed_set_state(r.fed, lcac_fom_RUNNING, (r.complete - 1) * LCAC_FRAME_TICKS);
            /* not only every 20 ms: the lockstep scenario waits for this
             * tick (scenario.c, LCAC_FED_RECORDER_LAG_TICKS) */
            if (r.complete - flushed >= REC_STATUS_FRAMES) {
                flushed = r.complete;
                lcac_fed_flush_status(r.fed);
            }
        }
        if (r.complete == r.frames && done_at < 0.0)
            done_at = now;
        if (done_at >= 0.0 && now - done_at >= REC_DRAIN_S)
            break;
        if (now - last_sample > o->timeout_s) {
            char what[256];
            missing_message(&r, what, sizeof what);
            char frames[96];
            snprintf(frames, sizeof frames, "%lld of %lld frames complete after %.0f s without a "
                     "sample", r.complete, r.frames, o->timeout_s);
            fail(err, err_size, "timeout: %s; missing %s", frames, what);
            rc = -1;
            break;
        }
        if (taken == 0) {
            struct timespec ts = {0, REC_IDLE_SLEEP_NS};
            nanosleep(&ts, NULL);
        }
    }
    if (rc == 0 && r.complete < r.frames) {
        char what[256];
        missing_message(&r, what, sizeof what);
        fail(err, err_size, "stopped before the end: missing %s%s", what, "");
        rc = -1;
    }
    char commit_err[256];
    if (recorder_commit(&r, commit_err, sizeof commit_err) != 0 && rc == 0) {
        fail(err, err_size, "%s%s", commit_err, "");
        rc = -1;
    }
    long long total = 0;
    for (int i = 0; i < T_COUNT; i++)
        total += r.counts[i];
    lcac_fed_log(r.fed, "recorded %lld samples, %lld of %lld frames complete", total, r.complete,
                 r.frames);
    log_refused(&r);
    if (files->csv_path) {
        char csv_err[256];
        if (write_csvs(&r, files->csv_path, csv_err, sizeof csv_err) != 0 && rc == 0) {
            fail(err, err_size, "%s%s", csv_err, "");
            rc = -1;
        }
    }
    if (rc == 0)
        lcac_fed_set_state(r.fed, lcac_fom_RUNNING, (r.frames - 1) * LCAC_FRAME_TICKS);
    recorder_close(&r);
    return rc;
}

int lcac_recorder_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    const lcac_recorder_files files = {"lcac-recording.sqlite", "lcac-recorder.csv"};
    return lcac_recorder_run(o, &files, err, err_size);
}
