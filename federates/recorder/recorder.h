/*
 * recorder.h - the recorder federate: every topic of the federation into a
 * SQLite file, and the run's trajectory CSV (the columns and bytes of
 * lcac-sim) assembled from it.
 *
 * The recording has one table per topic, named after the DDS topic
 * (lcac_CraftState, ...), with the columns tick and craft_id (NULL where
 * the type has none), source_ts_ns (the writer's timestamp), then the
 * type's fields by their IDL names, and last negative_zeros.  Nested
 * fields are joined with '_' (InitialConditions' state_pos_ned_ft).  A
 * fixed array is one column per element, FIELD_I with I from 0 in the
 * IDL's order: pos_ned_ft_0 .. pos_ned_ft_2 (North, East, Down), quat_bn_0
 * .. quat_bn_3 (w, x, y, z), c_bn_0 .. c_bn_8 (row-major), OverlandForces'
 * terrain_alt_ft_0 .. terrain_alt_ft_24, so any SQL tool reads every
 * number without decoding anything.  Doubles are REAL, integers (long,
 * long long, enum, boolean, an unsigned long long hash as its
 * two's-complement bits) INTEGER, strings TEXT.  A REAL column keeps
 * every double but the sign of zero, so negative_zeros names the row's
 * columns that held -0.0, a space between (NULL, on almost every row,
 * when none did): the recording holds the federates' doubles bit for bit
 * (rec_row.c).  TerrainMedia's feature sequence alone is a BLOB, of 48
 * bytes per feature (base_ned_ft[3], radius_ft, height_ft as doubles in
 * host byte order, type as a 4-byte int, 4 bytes zero).
 *
 * Every sample taken that passes its type's check (fom_checks.h, the
 * federates' own) and belongs to a craft of the set is a row, in the
 * order taken (the rowid); a frame's rows are committed in one
 * transaction.  The others go to the table refused (rec_refused.h)
 * instead, with the reason, so neither the CSV nor an export ever sees
 * them; the log and the status's rejected_samples count them.
 *
 * The CSV row of frame T is built from CraftState(T), OverlandForces(T),
 * PropulsionForces(T), FanFlow(T) and TerrainMedia(T) (collision_count),
 * taking the last sample of each (craft, tick), and written with
 * lcac_csv_write_row, so it is lcac-sim's row when the federates computed
 * the same numbers.
 */
#ifndef LCAC_RECORDER_H
#define LCAC_RECORDER_H

#include <stddef.h>

#include "fed.h"

/* Where the recorder writes.  NULL db_path: an in-memory database (the CSV
 * is still made from it); NULL csv_path: no CSV.  frames: the run's
 * frames when they are known without the scenario (a replay's, from its
 * recording); 0: the scenario's (lcac_sim_frame_count). */
typedef struct lcac_recorder_files {
    const char *db_path;
    const char *csv_path;
    long long frames;
} lcac_recorder_files;

/*
 * Join, record every topic until every frame of o->scenario
 * (lcac_sim_frame_count) has its five samples for craft o->craft_id, then
 * write the CSV and resign.  Gives up when no sample arrives for
 * o->timeout_s seconds, or on a stop request; the CSV then holds the
 * frames that were complete.  0, or -1 with a message in err.
 */
int lcac_recorder_run(const lcac_fed_options *o, const lcac_recorder_files *files, char *err,
                      size_t err_size);

/* The federate's entry point with the default files lcac-recording.sqlite
 * and lcac-recorder.csv in the working directory. */
int lcac_recorder_federate(const lcac_fed_options *o, char *err, size_t err_size);

/* Rebuild the CSV of craft_id from a recording alone.  Returns the number
 * of rows written, or -1 with a message in err. */
long long lcac_recorder_export(const char *db_path, int craft_id, const char *csv_path, char *err,
                               size_t err_size);

#endif
