/*
 * replay_control.h - the replay as its exercise's instructor: the commands
 * it gives (FederationControl, serial > 0, fed_run.h) and the requests it
 * answers (serial < 0, from lcac-instructor or any instructor's console).
 *
 *   START    before the first tick; in real time for a wall time 0.5 s
 *            ahead, every federate's tick 0 then, as the scenario's.
 *   FREEZE   a request: the replay pauses.  It gives FREEZE at the
 *            first tick of the command grid at least LCAC_FED_COMMAND_LEAD
 *            ticks ahead, acknowledged by every reader before any sample of
 *            a later tick goes out, publishes up to that tick and holds
 *            there (status FROZEN), so the federates of its exercise (the
 *            recorder, lcac-dis) freeze at the same tick and none waits
 *            out its input timeout meanwhile.
 *   RUN      a request: resumes (RUN for the frozen tick; in real time its
 *            wall time 0.1 s ahead, when the replay releases it too).
 *   SEEK     a request, argument the tick: the replay goes on from the
 *            first sample at or after that tick's frame (the tick rounded
 *            down to a multiple of 5), paused or not.  The other federates
 *            are not told: they see the samples of those ticks again (a
 *            seek back; the recorder records them again, its CSV keeps the
 *            last of each tick, the same values) or never (a seek ahead).
 *   STOP     a request: the replay ends; and at its end, STOP for everyone.
 */
#ifndef LCAC_REPLAY_CONTROL_H
#define LCAC_REPLAY_CONTROL_H

#include <stddef.h>
#include <stdint.h>

#include "fed.h"

typedef struct replay_control {
    lcac_fed *fed;
    double ack_timeout_s;
    int serial;          /* the last command's */
    long long last_tick; /* the last command's tick but STOP's: none may come before it */
    long long freeze_at; /* the tick of the FREEZE given, -1 none */
    int run_asked;       /* a RUN request came before the FREEZE's tick */
    long long seek_to;   /* a SEEK asked: the tick to go on from; -1 none */
    int stop_asked;      /* a STOP request */
} replay_control;

void replay_control_init(replay_control *c, lcac_fed *f, double ack_timeout_s);

/* Give command at tick, in real time with a wall time lead_s ahead (0:
 * none), and wait until every reader acknowledged it: 0, or -1 with a
 * message in err. */
int replay_control_issue(replay_control *c, lcac_fom_ControlCommand command, long long tick,
                         double lead_s, char *err, size_t err_size);

/* The requests come in, before the replay releases tick: FREEZE given,
 * SEEK and STOP noted.  0, or -1 with a message (a command not given). */
int replay_control_poll(replay_control *c, long long tick, char *err, size_t err_size);

/* Paused at tick (the FREEZE's): hold, status FROZEN, until a RUN request
 * (RUN given; *resume_ns the CLOCK_MONOTONIC time tick goes out), a STOP
 * request or a stop.  0 resumed, 1 to end, -1 with a message. */
int replay_control_hold(replay_control *c, long long tick, int64_t *resume_ns, char *err,
                        size_t err_size);

#endif
