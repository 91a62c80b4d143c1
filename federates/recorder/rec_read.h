/*
 * rec_read.h - a recording read back: the one reading layer of the
 * recording's tables, shared by `lcac-recorder --export` (rec_export.c)
 * and by the replay (federates/replay/), so that a recording is checked
 * and decoded one way only.
 *
 *   rec_read_open      the file opened read-only and refused, with its
 *                      name, when it is no SQLite database, a damaged or
 *                      truncated one (SQLite's quick_check), or one without
 *                      the tables and columns of the CSV's five topics (a
 *                      reader of more finds each as its cursor opens);
 *   rec_read_fom_hash  the object model the recording was made with: the
 *                      fom_hash every FederateStatus row carries (the
 *                      recorder's own status first);
 *   rec_cursor         a topic's rows in the order they were recorded, each
 *                      back into its sample, every field bit for bit
 *                      (rec_row_read, the negative zeros given their sign).
 */
#ifndef LCAC_REC_READ_H
#define LCAC_REC_READ_H

#include <stddef.h>
#include <stdint.h>

#include <sqlite3.h>

#include "rec_schema.h"

/* The recording at path, open read-only and checked as above: the
 * connection, or NULL with a message naming path in err. */
sqlite3 *rec_read_open(const char *path, char *err, size_t err_size);

/* The object model hash the recording was made with, into *hash: 0, or -1
 * with a message naming path when no FederateStatus row holds one. */
int rec_read_fom_hash(sqlite3 *db, const char *path, uint64_t *hash, char *err, size_t err_size);

/* A topic's rows, oldest first. */
typedef struct rec_cursor {
    sqlite3_stmt *st;
    const rec_topic *t;
} rec_cursor;

/* Prepare the read of t's table: 0, or -1 with a message in err (the
 * table or one of its columns missing). */
int rec_cursor_open(rec_cursor *c, sqlite3 *db, const rec_topic *t, char *err, size_t err_size);

/* The next row into sample s (its size t->fom->size; a feature sequence
 * needs its buffer set by the caller, rec_row_read), its rowid into
 * *rowid: 1, 0 past the last row, or -1 with a message in err. */
int rec_cursor_next(rec_cursor *c, void *s, long long *rowid, char *err, size_t err_size);

void rec_cursor_close(rec_cursor *c);

#endif
