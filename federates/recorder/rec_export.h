/*
 * rec_export.h - the run's trajectory CSV from a recording: for every
 * frame that has all five of its samples (CraftState, OverlandForces,
 * PropulsionForces, FanFlow, TerrainMedia), the last of each, one row with
 * lcac-sim's columns and bytes.  The federate writes it at the end of a
 * run; `lcac-recorder --export` (lcac_recorder_export, recorder.h) the
 * same from a recording alone.
 */
#ifndef LCAC_REC_EXPORT_H
#define LCAC_REC_EXPORT_H

#include <stddef.h>

#include <sqlite3.h>

#include "fed.h"

/* The CSVs of craft first .. first + count - 1 from db: csv_path itself
 * for count 1, else one per craft with "-craft-ID" before its extension
 * (trajectory-craft-3.csv), after indexing the row tables by craft and
 * tick.  What was written goes to fed's log.  0, or -1 with a message in
 * err. */
int rec_write_csvs(lcac_fed *fed, sqlite3 *db, int first, int count, const char *csv_path,
                   char *err, size_t err_size);

#endif
