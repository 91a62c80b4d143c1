/*
 * rec_schema.h - the recording's schema: one table per topic of the object
 * model, each described once, field by field (name, kind, offset in the
 * C sample), so creating the tables, inserting a sample and reading a row
 * back are one loop each (rec_schema.c the tables, rec_row.c the rows;
 * the layout is in recorder.h).  A field is one SQL column, an array one
 * column per element (rec_col_name).  Also the SQLite helpers every part
 * of the recorder uses: the error message, a statement run for its effect
 * and a statement's text written piece by piece.
 */
#ifndef LCAC_REC_SCHEMA_H
#define LCAC_REC_SCHEMA_H

#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <dds/dds.h>

#include "fom_topics.h"
#include <sqlite3.h>

#include "fed.h"
#include "fom.h"
#include "lcac.h"

enum col_kind { C_I32, C_I64, C_U64, C_F64, C_BOOL, C_STR, C_F64A, C_I32A, C_I64A, C_FEATURES };

typedef struct rec_col {
    const char *name;
    enum col_kind kind;
    size_t off;
    size_t n; /* an array's elements; a string's buffer (its bound and the NUL); else 1 */
} rec_col;

#define REC_NONE ((size_t)-1)

/* A recorded topic: the object model's (fom_topics.h: its name, also the
 * table's, its type, its readers' profile, its craft_id's place, REC_NONE
 * when it has none), where the recording finds its tick (InitialConditions':
 * its state's), and its columns. */
typedef struct rec_topic {
    const lcac_fom_topic *fom;
    size_t tick_off;
    const rec_col *cols;
    size_t ncols;
} rec_topic;

enum { T_STATE, T_POINTS, T_MEDIA, T_FAN, T_BAG, T_PROP, T_WEIGHT, T_OVERLAND, T_CONTROLS,
       T_COLLISION, T_INITIAL, T_STATUS, T_CONTROL, T_ENTITY, T_COUNT };

/* Every topic the recorder reads, indexed by T_*. */
extern const rec_topic rec_topics[T_COUNT];
_Static_assert((int)T_COUNT == (int)LCAC_FOM_TOPIC_COUNT,
               "every topic of the object model is recorded");
_Static_assert(REC_NONE == LCAC_FOM_NO_OFFSET, "one value for a field a type does not have");

/* The five topics a CSV row is made of. */
#define REC_ROW_TOPICS 5
extern const int rec_row_topics[REC_ROW_TOPICS];

/* A sample's integer fields by offset (the tick, the craft, a column). */
static inline int64_t rec_get_i64(const void *s, size_t off)
{
    int64_t v;
    memcpy(&v, (const char *)s + off, sizeof v);
    return v;
}

static inline int32_t rec_get_i32(const void *s, size_t off)
{
    int32_t v;
    memcpy(&v, (const char *)s + off, sizeof v);
    return v;
}

/* An array field: one SQL column per element. */
static inline int rec_col_is_array(const rec_col *c)
{
    return c->kind == C_F64A || c->kind == C_I32A || c->kind == C_I64A;
}

/* The SQL columns of field c: its elements for an array, else 1. */
static inline size_t rec_col_width(const rec_col *c)
{
    return rec_col_is_array(c) ? c->n : 1;
}

/* The longest SQL column name the schema makes (a field's name and
 * "_" and an element's index), with its NUL. */
#define REC_NAME_LEN 64

/* The SQL name of element i of field c: "FIELD_I" for an array (I from
 * 0: pos_ned_ft_0 .. pos_ned_ft_2), the field's name for a scalar (i 0).
 * 0, or -1 when it does not fit in size (rec_table_create refuses such a
 * field, so no other caller meets one). */
int rec_col_name(const rec_col *c, size_t i, char *buf, size_t size);

/* The result columns rec_select_list gives for t: its fields' SQL columns
 * and the row's negative_zeros. */
size_t rec_topic_width(const rec_topic *t);

/* An SQL statement written piece by piece into a caller's buffer; full
 * once a piece did not fit (the text is then cut short, never run). */
typedef struct rec_sql {
    char *text;
    size_t size, len;
    int full;
} rec_sql;

static inline rec_sql rec_sql_on(char *buf, size_t size)
{
    rec_sql q = {buf, size, 0, size == 0};
    if (size > 0)
        buf[0] = '\0';
    return q;
}

/* Append printf's text to q, or mark it full. */
void rec_sql_add(rec_sql *q, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The SELECT list of t's columns for rec_row_read: ", ALIAS.COLUMN" for
 * each SQL column of its fields and for negative_zeros. */
void rec_select_list(rec_sql *q, const rec_topic *t, const char *alias);

/* sqlite3_exec of sql with no result rows wanted; 0, or -1 with
 * "sqlite: SQL: why" in err. */
int rec_exec_sql(sqlite3 *db, const char *sql, char *err, size_t err_size);

/* A table: its CREATE run and its INSERT prepared into *ins.  0, or -1
 * with a message. */
int rec_table_make(sqlite3 *db, const char *create, const char *insert, sqlite3_stmt **ins,
                   char *err, size_t err_size);

/* CREATE TABLE and the prepared INSERT of one topic; 0, or -1 with a
 * message in err. */
int rec_table_create(sqlite3 *db, const rec_topic *t, sqlite3_stmt **ins, char *err,
                     size_t err_size);

/* Insert one sample of t with the writer's timestamp ts_ns (rec_row.c);
 * 0 or -1 (message in err). */
int rec_row_insert(sqlite3_stmt *st, const rec_topic *t, const void *s, int64_t ts_ns, char *err,
                   size_t err_size);

/* Read t's columns of one row, rec_select_list's from result column first
 * on, back into a sample: the inverse of rec_row_insert, every field bit
 * for bit (rec_row.c).  The tick and craft_id are not among them.  A
 * feature sequence is filled only when the caller gave it a buffer
 * (_buffer, _maximum; the CSV needs none, and leaves it NULL).  0, or -1
 * with a message in err when a column holds what its field cannot (no
 * number, no text, a BLOB not of whole features or longer than the
 * buffer) or negative_zeros names a column that is not a zero of t's. */
int rec_row_read(sqlite3_stmt *st, int first, const rec_topic *t, void *s, char *err,
                 size_t err_size);

#endif
