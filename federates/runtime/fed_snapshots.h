/*
 * fed_snapshots.h - the exercise's snapshots, for rewinding it.
 *
 * The instructor (the scenario federate) issues a SAVE every
 * --snapshot-every seconds of logical time (default 10) named
 * "snapshot-TICK", the tick it applies at; every federate writes its
 * state to SAVE_DIR/snapshot-TICK/FEDERATE.save as for any SAVE
 * (fed_run.h).  A rewind to run time T (lcac-instructor rewind --to-s T,
 * or the timeline's `command: rewind, to_s: T`) is the RESTORE of the
 * latest snapshot whose run time, its tick less the run's origin then,
 * is at or before T; a RESET when T is before every snapshot kept (the
 * initial conditions are the run at time 0).
 *
 * Kept: the instructor remembers the newest LCAC_FED_SNAPSHOTS_KEPT
 * snapshots (5 minutes at the default period); every federate, after
 * writing a snapshot, deletes its own files of all but the newest
 * LCAC_FED_SNAPSHOTS_KEPT + 1, so the oldest one the instructor may still
 * choose is on disk even when the next snapshot is written before the
 * rewind's RESTORE applies.  Saves with other names are never deleted.
 */
#ifndef LCAC_FED_SNAPSHOTS_H
#define LCAC_FED_SNAPSHOTS_H

#include <stddef.h>

#define LCAC_FED_SNAPSHOTS_KEPT 30
#define LCAC_FED_SNAPSHOT_EVERY_S_DEFAULT 10.0
#define LCAC_FED_SNAPSHOT_PREFIX "snapshot-"

/* The snapshot taken at tick: its save name "snapshot-TICK" into name. */
void lcac_fed_snapshot_name(long long tick, char *name, size_t size);

/* The tick of a snapshot's save name, or -1 when name is not one. */
long long lcac_fed_snapshot_tick(const char *name);

/* The snapshots the instructor remembers, newest last. */
typedef struct lcac_fed_snapshot_book {
    struct {
        long long tick;   /* the SAVE's tick */
        long long origin; /* the run's origin then: run time = tick - origin */
    } kept[LCAC_FED_SNAPSHOTS_KEPT];
    int n;
} lcac_fed_snapshot_book;

/* Remember the snapshot at tick, forgetting the oldest beyond the kept. */
void lcac_fed_snapshot_note(lcac_fed_snapshot_book *b, long long tick, long long origin);

/* The snapshot to rewind to run time run_tick (ticks since the run's
 * start, the origin taken off) by a RESTORE at tick before_tick: the index
 * of the one taken before before_tick with the latest run time at or before
 * run_tick (the newest of equals), or -1 for none. */
int lcac_fed_snapshot_find(const lcac_fed_snapshot_book *b, long long run_tick,
                           long long before_tick);

/* After this federate wrote snapshot-TICK: delete its own files
 * (SAVE_DIR/snapshot-*\/FEDERATE.save) of all but the newest
 * LCAC_FED_SNAPSHOTS_KEPT + 1 snapshots, and the folders left empty.
 * Returns how many files it deleted; -1 when save_dir cannot be read. */
int lcac_fed_snapshot_prune(const char *save_dir, const char *federate);

#endif
