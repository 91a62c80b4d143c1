/*
 * rec_refused.c - the recording's table of refused samples (rec_refused.h).
 */
#include "rec_refused.h"

#include <stdio.h>

#include "fed_clock.h"
#include "rec_schema.h"

int rec_refused_create(sqlite3 *db, sqlite3_stmt **ins, char *err, size_t err_size)
{
    static const char create[] =
        "CREATE TABLE IF NOT EXISTS refused (topic TEXT, tick INTEGER, craft_id INTEGER, "
        "reason TEXT, received_ns INTEGER)";
    static const char insert[] = "INSERT INTO refused VALUES (?,?,?,?,?)";
    return rec_table_make(db, create, insert, ins, err, err_size);
}

int rec_refused_insert(sqlite3_stmt *ins, const char *topic, const long long *tick, int has_craft,
                       int craft_id, const char *reason, char *err, size_t err_size)
{
    sqlite3_reset(ins);
    sqlite3_bind_text(ins, 1, topic, -1, SQLITE_TRANSIENT);
    if (tick)
        sqlite3_bind_int64(ins, 2, *tick);
    else
        sqlite3_bind_null(ins, 2);
    if (has_craft)
        sqlite3_bind_int(ins, 3, craft_id);
    else
        sqlite3_bind_null(ins, 3);
    sqlite3_bind_text(ins, 4, reason, -1, SQLITE_TRANSIENT);
    sqlite3_bind_int64(ins, 5, lcac_fed_wall_ns());
    if (sqlite3_step(ins) != SQLITE_DONE) {
        lcac_fed_fail(err, err_size, "sqlite: insert into refused: %s",
                 sqlite3_errmsg(sqlite3_db_handle(ins)));
        return -1;
    }
    return 0;
}

long long rec_refused_counts(const char *db_path, char *buf, size_t size)
{
    sqlite3 *db = NULL;
    sqlite3_stmt *st = NULL;
    long long total = -1;
    if (sqlite3_open_v2(db_path, &db, SQLITE_OPEN_READONLY, NULL) != SQLITE_OK ||
        sqlite3_prepare_v2(db, "SELECT topic, count(*) FROM refused GROUP BY topic ORDER BY topic",
                           -1, &st, NULL) != SQLITE_OK) {
        snprintf(buf, size, "%s", db ? sqlite3_errmsg(db) : "out of memory");
        sqlite3_close(db);
        return -1;
    }
    size_t n = 0;
    buf[0] = '\0';
    total = 0;
    while (sqlite3_step(st) == SQLITE_ROW && n < size) {
        const long long c = sqlite3_column_int64(st, 1);
        const int w = snprintf(buf + n, size - n, "%s%s %lld", n ? ", " : "",
                               (const char *)sqlite3_column_text(st, 0), c);
        n += w > 0 ? (size_t)w : 0;
        total += c;
    }
    if (total == 0)
        snprintf(buf, size, "none");
    sqlite3_finalize(st);
    sqlite3_close(db);
    return total;
}
