/*
 * replay_pace.h - when the replay releases a tick.
 *
 *   realtime   tick t at the epoch + t / 150 s: a 30 Hz frame every 1/30 s
 *              of the wall clock (CLOCK_MONOTONIC, as the federates'
 *              releases, fed_clock.h);
 *   N          N times as fast: the epoch + t / (150 N) s;
 *   lockstep   no clock at all: a tick as soon as the readers took the
 *              ticks before it (replay.c holds a frame for them, as the
 *              scenario federate holds one for a lagging recorder).
 *
 * A pause, a seek or a loop re-anchors the clock (replay_pace_anchor): the
 * tick it goes on from is released at the time given, so that the ticks
 * after it keep their spacing and the time paused is not made up for.
 */
#ifndef LCAC_REPLAY_PACE_H
#define LCAC_REPLAY_PACE_H

#include <stdint.h>

typedef struct replay_pace {
    double speed;        /* times real time; 0: lockstep */
    long long anchor_tick;
    int64_t anchor_ns;   /* CLOCK_MONOTONIC ns at which anchor_tick is released */
} replay_pace;

/* "realtime", "lockstep" or a speed N (0 < N <= 1000) into *speed (0 for
 * lockstep): 0, or -1 when text is none of them. */
int replay_pace_parse(const char *text, double *speed);

/* From now on tick is released at the CLOCK_MONOTONIC time at_ns. */
void replay_pace_anchor(replay_pace *p, long long tick, int64_t at_ns);

/* Sleep until tick's release, at most max_ns (so that the caller sees a
 * stop or a request meanwhile): 1 when tick is due, 0 when it is not yet.
 * Lockstep: 1 at once. */
int replay_pace_wait(const replay_pace *p, long long tick, int64_t max_ns);

#endif
