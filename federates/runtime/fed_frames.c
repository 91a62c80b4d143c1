/*
 * fed_frames.c - the frame loop of every frame federate (fed_frames.h).
 */
#include "fed_frames.h"

#include <stdio.h>

typedef int (*craft_fn)(void *ctx, int k, long long T, double budget_end_s, char *err,
                        size_t err_size);

/* The craft one after the other in frame T, between the batch's begin and end. */
static int every_craft(const lcac_fed_frames *fr, craft_fn step, long long T, double budget_end_s,
                       char *err, size_t err_size)
{
    if (fr->batch)
        lcac_fed_batch_begin(fr->batch);
    int rc = 0;
    for (int k = 0; k < fr->ncraft && rc == 0; k++) {
        rc = step(fr->ctx, k, T, budget_end_s, err, err_size);
        if (rc == 0 && fr->batch)
            lcac_fed_batch_craft_done(fr->batch);
    }
    if (fr->batch)
        lcac_fed_batch_end(fr->batch);
    return rc;
}

/* One frame T after its gate: release, the steps, the checks after, the
 * report and the status.  0 to go on, > 0 to stop, -1 with a message. */
static int one_frame(const lcac_fed_frames *fr, long long T, char *err, size_t err_size)
{
    int rc = fr->before ? fr->before(fr->ctx, T, err, err_size) : 0;
    if (rc < 0 && lcac_fed_should_stop(fr->fed))
        rc = 1;
    if (rc != 0)
        return rc;
    lcac_fed_release_tick(fr->fed, T);
    const double release_s = lcac_fed_monotonic_s();
    const double period_s = (double)fr->period_ticks / (double)LCAC_FED_TICKS_PER_S;
    rc = fr->frame ? fr->frame(fr->ctx, T, release_s, err, err_size)
                       : every_craft(fr, fr->craft, T, release_s + fr->budget * period_s, err,
                                     err_size);
    if (rc == 0 && !fr->frame && fr->craft_then)
        rc = every_craft(fr, fr->craft_then, T, release_s + fr->budget_then * period_s, err,
                         err_size);
    if (rc < 0 && lcac_fed_should_stop(fr->fed))
        rc = 1; /* an input given up because the federate was asked to stop */
    if (rc != 0)
        return rc;
    if (fr->after)
        fr->after(fr->ctx, T, release_s);
    if (fr->report)
        fr->report(fr->ctx, 0);
    lcac_fed_set_state(fr->fed, lcac_fom_RUNNING, T);
    if (lcac_fed_poll_peers(fr->fed, err, err_size) != 0) {
        lcac_fed_set_state(fr->fed, lcac_fom_REFUSED, T);
        return -1;
    }
    return 0;
}

/* The frames' end: what a frame left early wrote goes out, the counters
 * as they are now, and the last samples acknowledged by their readers. */
static void frames_end(const lcac_fed_frames *fr)
{
    if (fr->batch)
        lcac_fed_batch_end(fr->batch);
    if (fr->report)
        fr->report(fr->ctx, 1); /* before the waits: deadlines run on once the frames end */
    for (int i = 0; i < fr->nack && i < LCAC_FED_FRAMES_ACK_WRITERS; i++)
        lcac_fed_wait_acked(fr->fed, fr->ack[i], LCAC_FED_FRAMES_ACK_S);
}

int lcac_fed_frames_run(const lcac_fed_frames *fr, char *err, size_t err_size)
{
    int rc = 0;
    for (long long T = fr->first;; T += fr->period_ticks) {
        const enum lcac_fed_gate g = lcac_fed_run_gate(fr->run, T, fr->frozen, fr->ctx);
        if (g == LCAC_FED_END)
            break;
        if (g == LCAC_FED_RESET && fr->reset)
            fr->reset(fr->ctx, T);
        rc = one_frame(fr, T, err, err_size);
        if (rc != 0)
            break;
    }
    frames_end(fr);
    return rc < 0 ? -1 : 0;
}
