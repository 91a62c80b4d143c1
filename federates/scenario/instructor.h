/*
 * instructor.h - the instructor's part of the scenario federate: it alone
 * issues the federation's control commands (fed_run.h).
 *
 *   START    once every federate has joined and every control reader is
 *            matched; in real time for a wall time START_LEAD ahead.
 *   FREEZE   from the scenario's timeline (instructor: at_s, hold_s) or a
 *            request; RUN after hold_s, or on a RUN request.
 *   RESET    from the timeline or a request.
 *   SAVE     from the timeline or a request (argument: the save's name).
 *   RESTORE  of an earlier SAVE, argument "NAME:S:O" (fed_run.h).
 *   STOP     on a request, at once.
 *   SAVE "snapshot-TICK" every snapshot_every_s of logical time, and for
 *            a REWIND request or the timeline's rewind to run time T, the
 *            RESTORE of the latest snapshot at or before T, or a RESET
 *            before the first (fed_snapshots.h).
 * Requests come from lcac-instructor (FederationControl with serial < 0).
 * Each command is scheduled at a tick at least LCAC_FED_COMMAND_LEAD after
 * the instructor's current frame, on the LCAC_FED_COMMAND_GRID, and every
 * federate's reader has acknowledged it before the frame's pilot controls
 * go out.
 */
#ifndef LCAC_FED_INSTRUCTOR_H
#define LCAC_FED_INSTRUCTOR_H

#include <stddef.h>

#include "fed.h"
#include "fed_run.h"
#include "fed_snapshots.h"
#include "lcac/scenario.h"

typedef struct lcac_instructor {
    lcac_fed *fed;
    const lcac_scenario *sc;
    double ack_timeout_s;
    int serial;             /* the last command's */
    size_t next_event;      /* the timeline's first event not issued */
    long long hold_tick;    /* the FREEZE whose RUN the timeline issues; -1 none */
    double hold_s;
    double run_at_s;        /* CLOCK_MONOTONIC s of that RUN; < 0 not yet timed */
    int failed;             /* a command could not be published (logged) */
    const lcac_fed_run *run; /* the instructor's own run: its origin for a SAVE */
    struct {
        char name[LCAC_FED_NAME_LEN];
        long long tick, origin;
    } saves[16];            /* the SAVEs issued, for their RESTOREs */
    int nsaves;
    long long snapshot_ticks; /* the snapshots' period in ticks; 0 none */
    long long next_snapshot;  /* the tick at or after which the next is due */
    lcac_fed_snapshot_book snapshots;
    long long jump_tick;      /* the last RESET or RESTORE issued; -1 none */
    long long jump_origin;    /* the run's origin from then on */
} lcac_instructor;

/* snapshot_every_s: the snapshots' period in logical time, s (0: none). */
void lcac_instructor_init(lcac_instructor *in, lcac_fed *f, const lcac_scenario *sc,
                          const lcac_fed_run *run, double ack_timeout_s, double snapshot_every_s);

/* START: 0, or -1 with a message. */
int lcac_instructor_start(lcac_instructor *in, char *err, size_t err_size);

/* At the instructor's frame T, before its pilot controls: the timeline's
 * events and the requests now due, published and acknowledged.  0, or -1
 * with a message. */
int lcac_instructor_frame(lcac_instructor *in, long long T, char *err, size_t err_size);

/* While frozen at tick (an lcac_fed_frozen_fn, ctx the instructor): the
 * timeline's RUN when its hold is over, and the requests. */
void lcac_instructor_frozen(void *ctx, long long tick);

#endif
