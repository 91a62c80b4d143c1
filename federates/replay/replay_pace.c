/*
 * replay_pace.c - when the replay releases a tick (replay_pace.h).
 */
#include "replay_pace.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_clock.h"

#define PACE_MAX_SPEED 1000.0

int replay_pace_parse(const char *text, double *speed)
{
    if (strcmp(text, "realtime") == 0) {
        *speed = 1.0;
        return 0;
    }
    if (strcmp(text, "lockstep") == 0) {
        *speed = 0.0;
        return 0;
    }
    char *end;
    errno = 0;
    const double n = strtod(text, &end);
    if (errno || end == text || *end != '\0' || !(n > 0.0 && n <= PACE_MAX_SPEED))
        return -1;
    *speed = n;
    return 0;
}

void replay_pace_anchor(replay_pace *p, long long tick, int64_t at_ns)
{
    p->anchor_tick = tick;
    p->anchor_ns = at_ns;
}

/* The CLOCK_MONOTONIC time of tick's release. */
static int64_t release_ns(const replay_pace *p, long long tick)
{
    const int64_t at_speed_1 = lcac_fed_tick_ns(tick - p->anchor_tick);
    return p->anchor_ns + (p->speed == 1.0 ? at_speed_1 : (int64_t)((double)at_speed_1 / p->speed));
}

int replay_pace_wait(const replay_pace *p, long long tick, int64_t max_ns)
{
    if (p->speed <= 0.0)
        return 1;
    const int64_t due = release_ns(p, tick), now = lcac_fed_monotonic_ns();
    if (due <= now)
        return 1;
    const int64_t until = due - now > max_ns ? now + max_ns : due;
    const struct timespec at = {(time_t)(until / 1000000000), (long)(until % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, NULL) == EINTR)
        ;
    return until == due;
}
