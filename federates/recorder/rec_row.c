/*
 * rec_row.c - a sample as its table's row and a row back as a sample
 * (rec_schema.h): each field bound to its SQL column, an array's elements
 * to a column each, and every field read back.
 *
 * Doubles go in REAL columns, which keep every finite double exactly but
 * for the sign of zero: SQLite writes a REAL that is a whole number as an
 * integer, so -0.0 reads back as 0.0 (and -0.0 is published: weight's
 * gc_offset_body_ft, the cushion's centre straight over the CG).  So the
 * row's negative_zeros names the columns that held -0.0, a space between,
 * NULL when none did (almost every row), and reading a row back gives
 * those zeros their sign again: a recording holds the federates' doubles
 * bit for bit, and the CSV made from it is theirs.  NaN and infinities
 * never reach a row: a sample's check wants every double finite
 * (fom_ranges.h).
 */
#include <math.h>
#include <stdbool.h>
#include <stdio.h>

#include "rec_schema.h"

#define REC_FEATURE_BYTES 48
#define REC_NEG_ZEROS_LEN 2048 /* every REAL column of the widest table, named */

/* The names of a row's negative zeros, as they are met; full when they
 * outgrow the text. */
typedef struct neg_zeros {
    char text[REC_NEG_ZEROS_LEN];
    size_t len;
    int full;
} neg_zeros;

/* Element i of field c holds d: named in z when d is -0.0. */
static void note_negative_zero(neg_zeros *z, const rec_col *c, size_t i, double d)
{
    if (d != 0.0 || !signbit(d))
        return;
    char name[REC_NAME_LEN];
    rec_col_name(c, i, name, sizeof name);
    const int w =
        snprintf(z->text + z->len, sizeof z->text - z->len, "%s%s", z->len ? " " : "", name);
    if (w < 0 || (size_t)w >= sizeof z->text - z->len)
        z->full = 1;
    else
        z->len += (size_t)w;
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

/* An array field's elements, parameter k on. */
static void bind_array(sqlite3_stmt *st, int k, const rec_col *c, const char *p, neg_zeros *z)
{
    for (size_t i = 0; i < c->n; i++) {
        const int at = k + (int)i;
        if (c->kind == C_F64A) {
            double d;
            memcpy(&d, p + i * sizeof d, sizeof d);
            note_negative_zero(z, c, i, d);
            sqlite3_bind_double(st, at, d);
        } else if (c->kind == C_I32A) {
            int32_t v;
            memcpy(&v, p + i * sizeof v, sizeof v);
            sqlite3_bind_int(st, at, v);
        } else {
            int64_t v;
            memcpy(&v, p + i * sizeof v, sizeof v);
            sqlite3_bind_int64(st, at, v);
        }
    }
}

/* Field c of sample s bound from parameter k on. */
static void bind_field(sqlite3_stmt *st, int k, const rec_col *c, const void *s, neg_zeros *z)
{
    const char *p = (const char *)s + c->off;
    double d;
    uint64_t u;
    unsigned char feat[lcac_fom_MAX_FEATURES * REC_FEATURE_BYTES];
    switch (c->kind) {
    case C_I32: sqlite3_bind_int(st, k, rec_get_i32(s, c->off)); break;
    case C_I64: sqlite3_bind_int64(st, k, rec_get_i64(s, c->off)); break;
    case C_U64: /* stored as its two's-complement bits */
        memcpy(&u, p, sizeof u);
        sqlite3_bind_int64(st, k, (sqlite3_int64)u);
        break;
    case C_F64:
        memcpy(&d, p, sizeof d);
        note_negative_zero(z, c, 0, d);
        sqlite3_bind_double(st, k, d);
        break;
    case C_BOOL: sqlite3_bind_int(st, k, *(const bool *)p ? 1 : 0); break;
    case C_STR: sqlite3_bind_text(st, k, p, -1, SQLITE_TRANSIENT); break;
    case C_F64A: case C_I32A: case C_I64A: bind_array(st, k, c, p, z); break;
    case C_FEATURES: {
        size_t n = features_pack((const dds_sequence_lcac_fom_Feature *)(const void *)p, feat);
        sqlite3_bind_blob(st, k, feat, (int)n, SQLITE_TRANSIENT);
        break;
    }
    }
}

int rec_row_insert(sqlite3_stmt *st, const rec_topic *t, const void *s, int64_t ts_ns, char *err,
                   size_t err_size)
{
    sqlite3_reset(st);
    sqlite3_bind_int64(st, 1, rec_get_i64(s, t->tick_off));
    if (t->fom->craft_offset == REC_NONE)
        sqlite3_bind_null(st, 2);
    else
        sqlite3_bind_int(st, 2, rec_get_i32(s, t->fom->craft_offset));
    sqlite3_bind_int64(st, 3, ts_ns);
    neg_zeros z;
    z.len = 0;
    z.full = 0;
    int k = 4;
    for (size_t i = 0; i < t->ncols; i++) {
        bind_field(st, k, &t->cols[i], s, &z);
        k += (int)rec_col_width(&t->cols[i]);
    }
    if (z.full) {
        lcac_fed_fail(err, err_size, "%s: more negative zeros than negative_zeros holds",
                      t->fom->name);
        return -1;
    }
    if (z.len > 0)
        sqlite3_bind_text(st, k, z.text, (int)z.len, SQLITE_TRANSIENT);
    else
        sqlite3_bind_null(st, k);
    if (sqlite3_step(st) != SQLITE_DONE) {
        lcac_fed_fail(err, err_size, "sqlite: insert into %s: %s", t->fom->name,
                      sqlite3_errmsg(sqlite3_db_handle(st)));
        return -1;
    }
    return 0;
}

/* Column at of the row holds a number (an INTEGER, or a REAL for a
 * double): 0, or -1 with the column's name (element i of c) in err. */
static int want_number(sqlite3_stmt *st, int at, const rec_col *c, size_t i, int real_ok,
                       char *err, size_t err_size)
{
    const int type = sqlite3_column_type(st, at);
    if (type == SQLITE_INTEGER || (real_ok && type == SQLITE_FLOAT))
        return 0;
    char name[REC_NAME_LEN];
    rec_col_name(c, i, name, sizeof name);
    lcac_fed_fail(err, err_size, "its column %s holds no %s", name, real_ok ? "number" : "integer");
    return -1;
}

/* A number field (a scalar, or an array's elements) from column k on. */
static int read_numbers(sqlite3_stmt *st, int k, const rec_col *c, char *p, char *err,
                        size_t err_size)
{
    const enum col_kind kind = c->kind;
    const int real = kind == C_F64 || kind == C_F64A;
    for (size_t i = 0; i < rec_col_width(c); i++) {
        const int at = k + (int)i;
        if (want_number(st, at, c, i, real, err, err_size) != 0)
            return -1;
        if (real) {
            const double v = sqlite3_column_double(st, at);
            memcpy(p + i * sizeof v, &v, sizeof v);
        } else if (kind == C_I64A || kind == C_I64 || kind == C_U64) {
            const int64_t v = sqlite3_column_int64(st, at); /* a u64: its bits */
            memcpy(p + i * sizeof v, &v, sizeof v);
        } else if (kind == C_BOOL) {
            *(bool *)(void *)p = sqlite3_column_int64(st, at) != 0;
        } else {
            const int32_t v = sqlite3_column_int(st, at);
            memcpy(p + i * sizeof v, &v, sizeof v);
        }
    }
    return 0;
}

/* A string field (c->n the buffer's bytes) from column k. */
static int read_text(sqlite3_stmt *st, int k, const rec_col *c, char *p, char *err,
                     size_t err_size)
{
    const unsigned char *text = sqlite3_column_text(st, k);
    const size_t len = text ? (size_t)sqlite3_column_bytes(st, k) : 0;
    if (!text || len >= c->n) {
        lcac_fed_fail(err, err_size, "its column %s holds %s", c->name,
                      text ? "a text longer than its field" : "no text");
        return -1;
    }
    memcpy(p, text, len);
    memset(p + len, 0, c->n - len);
    return 0;
}

/* The feature sequence from its BLOB (features_pack's layout) into the
 * buffer the caller gave it; none given: left as it is. */
static int read_features(sqlite3_stmt *st, int k, const rec_col *c, char *p, char *err,
                         size_t err_size)
{
    dds_sequence_lcac_fom_Feature *seq = (dds_sequence_lcac_fom_Feature *)(void *)p;
    if (!seq->_buffer)
        return 0;
    const unsigned char *blob = sqlite3_column_blob(st, k);
    const size_t bytes = (size_t)sqlite3_column_bytes(st, k);
    if (bytes % REC_FEATURE_BYTES != 0 || bytes / REC_FEATURE_BYTES > seq->_maximum ||
        (bytes > 0 && !blob)) {
        lcac_fed_fail(err, err_size, "its column %s holds %zu bytes, not up to %u features of %d",
                      c->name, bytes, (unsigned)seq->_maximum, REC_FEATURE_BYTES);
        return -1;
    }
    seq->_length = (uint32_t)(bytes / REC_FEATURE_BYTES);
    for (size_t i = 0; i < seq->_length; i++) {
        lcac_fom_Feature *ft = &seq->_buffer[i];
        const unsigned char *q = blob + i * REC_FEATURE_BYTES;
        memcpy(ft->base_ned_ft, q, 3 * sizeof(double));
        memcpy(&ft->radius_ft, q + 24, sizeof(double));
        memcpy(&ft->height_ft, q + 32, sizeof(double));
        memcpy(&ft->type, q + 40, sizeof(int32_t));
    }
    return 0;
}

/* Field c of the row, result column k on, into sample s; 0, or -1 with
 * the column's name in err when it holds what the field cannot. */
static int read_field(sqlite3_stmt *st, int k, const rec_col *c, void *s, char *err,
                      size_t err_size)
{
    char *p = (char *)s + c->off;
    if (c->kind == C_STR)
        return read_text(st, k, c, p, err, err_size);
    if (c->kind == C_FEATURES)
        return read_features(st, k, c, p, err, err_size);
    return read_numbers(st, k, c, p, err, err_size);
}

/* The double of t's column named name[0 .. len) in sample s made -0.0;
 * 0, or -1 when t has no such REAL column or it does not hold a zero. */
static int set_negative_zero(const rec_topic *t, void *s, const char *name, size_t len)
{
    char col[REC_NAME_LEN];
    for (size_t i = 0; i < t->ncols; i++) {
        const rec_col *c = &t->cols[i];
        if (c->kind != C_F64 && c->kind != C_F64A)
            continue;
        for (size_t e = 0; e < rec_col_width(c); e++) {
            rec_col_name(c, e, col, sizeof col);
            if (strlen(col) != len || memcmp(col, name, len) != 0)
                continue;
            char *p = (char *)s + c->off + e * sizeof(double);
            double d;
            memcpy(&d, p, sizeof d);
            if (d != 0.0)
                return -1;
            d = -0.0;
            memcpy(p, &d, sizeof d);
            return 0;
        }
    }
    return -1;
}

/* The zeros the row's negative_zeros (result column k) names given their
 * sign in sample s; 0, or -1 with a message in err. */
static int restore_negative_zeros(sqlite3_stmt *st, int k, const rec_topic *t, void *s,
                                  char *err, size_t err_size)
{
    const char *list = (const char *)sqlite3_column_text(st, k);
    while (list && *list) {
        const size_t len = strcspn(list, " ");
        if (len > 0 && set_negative_zero(t, s, list, len) != 0) {
            lcac_fed_fail(err, err_size, "its negative_zeros names '%.*s', not a zero of it",
                          (int)len, list);
            return -1;
        }
        list += len;
        list += strspn(list, " ");
    }
    return 0;
}

int rec_row_read(sqlite3_stmt *st, int first, const rec_topic *t, void *s, char *err,
                 size_t err_size)
{
    int k = first;
    for (size_t i = 0; i < t->ncols; i++) {
        if (read_field(st, k, &t->cols[i], s, err, err_size) != 0)
            return -1;
        k += (int)rec_col_width(&t->cols[i]);
    }
    return restore_negative_zeros(st, k, t, s, err, err_size);
}
