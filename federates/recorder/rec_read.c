/*
 * rec_read.c - a recording read back (rec_read.h): opened and checked, its
 * object model, its rows as samples.
 */
#include "rec_read.h"

#include <stdio.h>
#include <string.h>

/* SQLite's own check of every page and b-tree, without the slow index
 * cross-checks: a file cut short or overwritten in the middle fails it
 * even where its first pages (the schema) still read. */
static int check_pages(sqlite3 *db, const char *path, char *err, size_t err_size)
{
    sqlite3_stmt *st = NULL;
    int rc = sqlite3_prepare_v2(db, "PRAGMA quick_check(1)", -1, &st, NULL);
    if (rc == SQLITE_OK)
        rc = sqlite3_step(st);
    if (rc != SQLITE_ROW) {
        const int code = sqlite3_errcode(db);
        lcac_fed_fail(err, err_size, "the recording '%s' %s (SQLite: %s)", path,
                      code == SQLITE_NOTADB  ? "is not an SQLite database"
                      : code == SQLITE_CORRUPT ? "is damaged or cut short"
                                               : "cannot be read",
                      sqlite3_errmsg(db));
        sqlite3_finalize(st);
        return -1;
    }
    const char *verdict = (const char *)sqlite3_column_text(st, 0);
    if (!verdict || strcmp(verdict, "ok") != 0) {
        lcac_fed_fail(err, err_size, "the recording '%s' is damaged (SQLite's quick_check: %s)",
                      path, verdict ? verdict : "no answer");
        sqlite3_finalize(st);
        return -1;
    }
    sqlite3_finalize(st);
    return 0;
}

/* The tables every reader needs, those of the CSV's row, with the
 * recorder's columns: preparing each one's read is the check (a missing
 * table or column fails it).  A reader of more tables finds each when it
 * opens its cursor, with the same message. */
static int check_tables(sqlite3 *db, const char *path, char *err, size_t err_size)
{
    for (size_t i = 0; i < REC_ROW_TOPICS; i++) {
        rec_cursor c;
        char why[512];
        if (rec_cursor_open(&c, db, &rec_topics[rec_row_topics[i]], why, sizeof why) != 0) {
            lcac_fed_fail(err, err_size, "'%s' is no recording of lcac-recorder: %s", path, why);
            return -1;
        }
        rec_cursor_close(&c);
    }
    return 0;
}

sqlite3 *rec_read_open(const char *path, char *err, size_t err_size)
{
    sqlite3 *db = NULL;
    if (sqlite3_open_v2(path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK) {
        lcac_fed_fail(err, err_size, "cannot open the recording '%s': %s", path,
                      db ? sqlite3_errmsg(db) : "out of memory");
        sqlite3_close(db);
        return NULL;
    }
    if (check_pages(db, path, err, err_size) != 0 || check_tables(db, path, err, err_size) != 0) {
        sqlite3_close(db);
        return NULL;
    }
    return db;
}

int rec_read_fom_hash(sqlite3 *db, const char *path, uint64_t *hash, char *err, size_t err_size)
{
    /* every status carries it; the recorder's own is the recording's
     * maker, any other the same build's peer (a peer of another object
     * model is refused admission, its status still recorded) */
    static const char sql[] = "SELECT fom_hash FROM lcac_FederateStatus "
                              "ORDER BY role <> 'recorder', rowid LIMIT 1";
    sqlite3_stmt *st = NULL;
    int rc = sqlite3_prepare_v2(db, sql, -1, &st, NULL);
    if (rc == SQLITE_OK)
        rc = sqlite3_step(st);
    if (rc != SQLITE_ROW || sqlite3_column_type(st, 0) != SQLITE_INTEGER) {
        lcac_fed_fail(err, err_size,
                      "the recording '%s' holds no FederateStatus with an object model hash%s%s",
                      path, rc == SQLITE_ROW || rc == SQLITE_DONE ? "" : ": ",
                      rc == SQLITE_ROW || rc == SQLITE_DONE ? "" : sqlite3_errmsg(db));
        sqlite3_finalize(st);
        return -1;
    }
    *hash = (uint64_t)sqlite3_column_int64(st, 0); /* stored as its two's-complement bits */
    sqlite3_finalize(st);
    return 0;
}

int rec_cursor_open(rec_cursor *c, sqlite3 *db, const rec_topic *t, char *err, size_t err_size)
{
    char sql[16384];
    rec_sql q = rec_sql_on(sql, sizeof sql);
    rec_sql_add(&q, "SELECT r.rowid, r.tick, r.craft_id");
    rec_select_list(&q, t, "r");
    rec_sql_add(&q, " FROM %s r ORDER BY r.rowid", t->fom->name);
    c->st = NULL;
    c->t = t;
    if (q.full) {
        lcac_fed_fail(err, err_size, "the read of %s is longer than its %zu bytes", t->fom->name,
                      sizeof sql);
        return -1;
    }
    if (sqlite3_prepare_v2(db, sql, -1, &c->st, NULL) != SQLITE_OK) {
        lcac_fed_fail(err, err_size, "the table %s: %s", t->fom->name, sqlite3_errmsg(db));
        sqlite3_finalize(c->st);
        c->st = NULL;
        return -1;
    }
    return 0;
}

int rec_cursor_next(rec_cursor *c, void *s, long long *rowid, char *err, size_t err_size)
{
    const int rc = sqlite3_step(c->st);
    if (rc == SQLITE_DONE)
        return 0;
    sqlite3 *db = sqlite3_db_handle(c->st);
    const rec_topic *t = c->t;
    if (rc != SQLITE_ROW) {
        lcac_fed_fail(err, err_size, "reading %s: %s", t->fom->name, sqlite3_errmsg(db));
        return -1;
    }
    *rowid = sqlite3_column_int64(c->st, 0);
    const int64_t tick = sqlite3_column_int64(c->st, 1);
    memcpy((char *)s + t->tick_off, &tick, sizeof tick);
    if (t->fom->craft_offset != REC_NONE) {
        const int32_t craft = sqlite3_column_int(c->st, 2);
        memcpy((char *)s + t->fom->craft_offset, &craft, sizeof craft);
        /* InitialConditions' state names its craft too: the sample's own,
         * kept once in the row (the scenario writes them equal) */
        if (t == &rec_topics[T_INITIAL])
            ((lcac_fom_InitialConditions *)s)->state.craft_id = craft;
    }
    char why[256];
    if (rec_row_read(c->st, 3, t, s, why, sizeof why) != 0) {
        lcac_fed_fail(err, err_size, "the recording's %s row %lld: %s", t->fom->name, *rowid, why);
        return -1;
    }
    return 1;
}

void rec_cursor_close(rec_cursor *c)
{
    sqlite3_finalize(c->st);
    c->st = NULL;
}
