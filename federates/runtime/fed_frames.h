/*
 * fed_frames.h - the frame loop every frame federate runs, owned by the
 * runtime: a federate describes its frame (period, craft, its step) and
 * lcac_fed_frames_run runs the frames from the first to the run's end.
 *
 * One frame T, in this order:
 *
 *   gate       lcac_fed_run_gate: the commands of tick T (FREEZE waits
 *              here, RESET calls reset, STOP and the run's end leave)
 *   before     the federate's wait before the release (the instructor's
 *              for a recorder that lags behind)
 *   release    lcac_fed_release_tick (real time: T's absolute time; lockstep
 *              at once), and the frame's budget: the steps wait for their
 *              inputs until budget x the period after the release
 *   frame      the federate's frame, or its craft one after the other
 *              between lcac_fed_batch_begin and _end (a craft's samples
 *              flushed as fed_batch.h says), and again for a second pass
 *              when the federate has one (every craft's fan flow before
 *              any craft's thrust, so that overland need not wait for the
 *              thrust)
 *   after      the federate's checks after its craft (a hot standby's)
 *   report     the federate's counters into its status, then RUNNING at T
 *              and a poll of the peers
 *
 * A step returns 0 to go on, > 0 when it stopped because the federate was
 * asked to (lcac_fed_should_stop) and -1 with a message.  When the frames
 * end, whatever a frame left in the batch goes out, report runs once more
 * and every writer listed is waited on until its readers acknowledged it
 * (at most 5 s each): the last samples reach their readers before the
 * federate resigns and its writers go.
 */
#ifndef LCAC_FED_FRAMES_H
#define LCAC_FED_FRAMES_H

#include "fed.h"
#include "fed_batch.h"
#include "fed_run.h"

#define LCAC_FED_FRAMES_ACK_WRITERS 4
#define LCAC_FED_FRAMES_ACK_S 5.0 /* the last acknowledgements waited for, at most */

typedef struct lcac_fed_frames {
    lcac_fed *fed;
    lcac_fed_run *run;        /* started (lcac_fed_run_start or a rejoin) */
    long long first;          /* the first tick: 0, or where a rejoin resumes */
    long long period_ticks;   /* 5 (30 Hz) or 3 (the visual's 50 Hz) */
    double budget;            /* LCAC_FED_BUDGET_*: of the period, for the steps' waits */
    int ncraft;
    lcac_fed_batch *batch;    /* NULL: the federate writes unbatched */
    void *ctx;                /* every callback's first argument */

    /* FREEZE: called about every millisecond while frozen; may be NULL */
    lcac_fed_frozen_fn frozen;
    /* RESET at T: the federate forgets what frame 0 must not know; may be NULL */
    void (*reset)(void *ctx, long long T);
    /* before frame T's release; 0 to go on, else as a step; may be NULL */
    int (*before)(void *ctx, long long T, char *err, size_t err_size);
    /* the frame after its release (at release_s, CLOCK_MONOTONIC s), when
     * the federate runs its craft itself; NULL: craft below */
    int (*frame)(void *ctx, long long T, double release_s, char *err, size_t err_size);
    /* craft k's step in frame T, its inputs waited for until budget_end_s
     * (CLOCK_MONOTONIC s); used when frame is NULL */
    int (*craft)(void *ctx, int k, long long T, double budget_end_s, char *err, size_t err_size);
    /* a second pass over the craft after the first, with its own budget; may be NULL */
    int (*craft_then)(void *ctx, int k, long long T, double budget_end_s, char *err,
                      size_t err_size);
    double budget_then;
    /* after the craft, with the frame's release time (s); may be NULL */
    void (*after)(void *ctx, long long T, double release_s);
    /* the counters into the status (lcac_fed_set_counters); last 1 when
     * the frames have ended; may be NULL */
    void (*report)(void *ctx, int last);

    /* waited on for their readers' acknowledgements when the frames end
     * (an entry <= 0 is skipped: a writer the federate did not make) */
    dds_entity_t ack[LCAC_FED_FRAMES_ACK_WRITERS];
    int nack;
} lcac_fed_frames;

/* The frames from fr->first to the run's end.  0 at the end or when the
 * federate is asked to stop; -1 with a message in err (a step's; after a
 * refusal by the peers the status is REFUSED). */
int lcac_fed_frames_run(const lcac_fed_frames *fr, char *err, size_t err_size);

#endif
