/*
 * rec_export.c - the run's CSV from its recording (rec_export.h): the last
 * sample of each (craft, tick) of the five row topics, joined by craft and
 * tick in one query, each row turned back into lcac-sim's CSV row.
 */
#include "rec_export.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "lcac/config.h"
#include "lcac/state.h"
#include "recorder.h"
#include "rec_read.h"
#include "rec_schema.h"
#include "sim.h" /* the CSV: lcac-sim's columns */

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
             t->fom->name, t->fom->name, t->fom->name, t->fom->name, first, last, t->fom->name,
             t->fom->name);
    return rec_exec_sql(db, sql, err, err_size);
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
        lcac_fed_fail(err, err_size, "cannot write the CSV '%s': %s", path, strerror(errno));
        return NULL;
    }
    lcac_csv_header(out);
    return out;
}

static int csv_close(FILE *out, const char *path, char *err, size_t err_size)
{
    if (out && out != stdout && fclose(out) != 0) {
        lcac_fed_fail(err, err_size, "writing the CSV '%s': %s", path, strerror(errno));
        return -1;
    }
    return 0;
}

/* The CSV's query over the last samples of craft first .. first + count
 * - 1, prepared in *st: a row for every tick that has all five samples,
 * ordered by craft and tick, its columns the craft, the tick and then each
 * row topic's in rec_row_topics' order.  0, or -1 with a message in err. */
static int csv_query(sqlite3 *db, int first, int count, sqlite3_stmt **st, char *err,
                     size_t err_size)
{
    static const char *const alias[REC_ROW_TOPICS] = {"s", "o", "p", "f", "m"};
    for (size_t i = 0; i < REC_ROW_TOPICS; i++)
        if (last_of(db, &rec_topics[rec_row_topics[i]], first, first + count - 1, err,
                    err_size) != 0)
            return -1;
    char sql[16384];
    rec_sql q = rec_sql_on(sql, sizeof sql);
    rec_sql_add(&q, "SELECT s.craft_id, s.tick");
    for (size_t i = 0; i < REC_ROW_TOPICS; i++)
        rec_select_list(&q, &rec_topics[rec_row_topics[i]], alias[i]);
    rec_sql_add(&q, " FROM ");
    for (size_t i = 0; i < REC_ROW_TOPICS; i++) {
        rec_sql_add(&q, "%slast_%s %s", i > 0 ? " JOIN " : "",
                    rec_topics[rec_row_topics[i]].fom->name, alias[i]);
        if (i > 0)
            rec_sql_add(&q, " ON %s.tick = s.tick AND %s.craft_id = s.craft_id", alias[i],
                        alias[i]);
    }
    rec_sql_add(&q, " ORDER BY s.craft_id, s.tick");
    if (q.full) {
        lcac_fed_fail(err, err_size, "the CSV query is longer than its %zu bytes", sizeof sql);
        return -1;
    }
    if (sqlite3_prepare_v2(db, sql, -1, st, NULL) != SQLITE_OK) {
        lcac_fed_fail(err, err_size,
                 "sqlite: the CSV query: %s (is this a recording of lcac-recorder? one with "
                 "arrays as BLOBs is of an older lcac-recorder)",
                 sqlite3_errmsg(db));
        return -1;
    }
    return 0;
}

/* The CSV row of the query's current result row, to out; 0, or -1 with a
 * message in err when the recording holds no number where the CSV needs
 * one. */
static int csv_write_row(sqlite3_stmt *st, FILE *out, char *err, size_t err_size)
{
    lcac_fom_CraftState s = {0};
    lcac_fom_OverlandForces o = {0};
    lcac_fom_PropulsionForces p = {0};
    lcac_fom_FanFlow fan = {0};
    lcac_fom_TerrainMedia m = {0};
    void *samples[REC_ROW_TOPICS] = {&s, &o, &p, &fan, &m};
    int k = 2;
    for (size_t i = 0; i < REC_ROW_TOPICS; i++) {
        const rec_topic *t = &rec_topics[rec_row_topics[i]];
        char why[256];
        if (rec_row_read(st, k, t, samples[i], why, sizeof why) != 0) {
            lcac_fed_fail(err, err_size, "the recording's %s at tick %lld: %s", t->fom->name,
                          (long long)sqlite3_column_int64(st, 1), why);
            return -1;
        }
        k += (int)rec_topic_width(t);
    }
    s.tick = sqlite3_column_int64(st, 1);
    struct lcac_csv_row w;
    row_from_samples(&s, &o, &p, &fan, &m, &w);
    lcac_csv_write_row(out, &w);
    return 0;
}

/* Write the CSVs of craft first .. first + count - 1 from db (csv_path,
 * or craft_csv_path's names when count > 1) with one query ordered by craft
 * and tick: a row for every tick that has all five samples.  The rows of
 * the last craft written, or -1. */
static long long csv_from_db(sqlite3 *db, int first, int count, const char *csv_path,
                             char *err, size_t err_size)
{
    sqlite3_stmt *st = NULL;
    if (csv_query(db, first, count, &st, err, err_size) != 0)
        return -1;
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
        if (!out || csv_write_row(st, out, err, err_size) != 0) {
            rows = -1;
            break;
        }
        rows++;
    }
    if (rows >= 0 && rc != SQLITE_DONE) {
        lcac_fed_fail(err, err_size, "sqlite: reading the recording: %s", sqlite3_errmsg(db));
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
    sqlite3 *db = rec_read_open(db_path, err, err_size); /* refused whole when damaged */
    if (!db)
        return -1;
    const long long rows = csv_from_db(db, craft_id, 1, csv_path, err, err_size);
    sqlite3_close(db);
    return rows;
}

/* Many craft: the CSV queries select by craft and tick, so index those
 * once after the run (cheaper than keeping an index during it). */
static int index_row_tables(sqlite3 *db, char *err, size_t err_size)
{
    for (size_t i = 0; i < REC_ROW_TOPICS; i++) {
        char sql[256];
        snprintf(sql, sizeof sql, "CREATE INDEX IF NOT EXISTS %s_craft_tick ON %s (craft_id, tick)",
                 rec_topics[rec_row_topics[i]].fom->name, rec_topics[rec_row_topics[i]].fom->name);
        if (rec_exec_sql(db, sql, err, err_size) != 0)
            return -1;
    }
    return 0;
}

/* Every craft's CSV (rec_export.h). */
int rec_write_csvs(lcac_fed *fed, sqlite3 *db, int first, int count, const char *csv_path,
                   char *err, size_t err_size)
{
    if (count > 1 && index_row_tables(db, err, err_size) != 0)
        return -1;
    const long long rows = csv_from_db(db, first, count, csv_path, err, err_size);
    if (rows < 0)
        return -1;
    if (count == 1) {
        lcac_fed_log(fed, "wrote %lld rows to %s", rows, csv_path);
    } else {
        char a[4096], b[4096];
        craft_csv_path(csv_path, first, count, a, sizeof a);
        craft_csv_path(csv_path, first + count - 1, count, b, sizeof b);
        lcac_fed_log(fed, "wrote the CSVs of %d craft: %s .. %s (%lld rows in the last)", count, a,
                     b, rows);
    }
    return 0;
}
