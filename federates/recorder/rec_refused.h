/*
 * rec_refused.h - the recording's table of refused samples: a sample the
 * recorder took but that failed its type's check (fom_checks.h) or belongs
 * to no craft of its set goes here instead of its topic's table, so it
 * reaches neither the CSV nor an export, and the recording still shows
 * what came and why it was refused.
 *
 *   refused(topic TEXT, tick INTEGER, craft_id INTEGER, reason TEXT,
 *           received_ns INTEGER)
 *
 * tick and craft_id as the sample carried them (NULL where the type has
 * none, or where DDS failed to deserialise the sample, fed_ddslog.h, so
 * that nothing of it is known but its topic); received_ns the recorder's
 * CLOCK_REALTIME (lcac_fed_wall_ns) when it took the sample.
 */
#ifndef LCAC_REC_REFUSED_H
#define LCAC_REC_REFUSED_H

#include <stddef.h>

#include <sqlite3.h>

/* CREATE TABLE refused and its prepared INSERT; 0, or -1 with a message. */
int rec_refused_create(sqlite3 *db, sqlite3_stmt **ins, char *err, size_t err_size);

/* One refused sample; tick NULL: tick NULL (DDS could not decode the
 * sample); has_craft 0: craft_id NULL.  0, or -1 with a message. */
int rec_refused_insert(sqlite3_stmt *ins, const char *topic, const long long *tick, int has_craft,
                       int craft_id, const char *reason, char *err, size_t err_size);

/* "TOPIC N, TOPIC N" (N refused samples of each topic, by topic name) or
 * "none" for the recording db_path; -1 when it cannot be read (then buf
 * says why), else the number refused in all. */
long long rec_refused_counts(const char *db_path, char *buf, size_t size);

#endif
