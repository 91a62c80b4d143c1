/*
 * replay_control.c - the replay's commands and the requests it answers
 * (replay_control.h).
 */
#include "replay_control.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_run.h"
#include "world.h" /* LCAC_FRAME_TICKS */

#define RUN_LEAD_S 0.1           /* real time: the frozen tick this long after RUN */
#define HOLD_POLL_NS 1000000L    /* the pause's poll period */

void replay_control_init(replay_control *c, lcac_fed *f, double ack_timeout_s)
{
    memset(c, 0, sizeof *c);
    c->fed = f;
    c->ack_timeout_s = ack_timeout_s;
    c->freeze_at = -1;
    c->seek_to = -1;
    c->last_tick = 0;
}

static int realtime(const replay_control *c)
{
    return lcac_fed_options_of(c->fed)->mode == LCAC_FED_REALTIME;
}

int replay_control_issue(replay_control *c, lcac_fom_ControlCommand command, long long tick,
                         double lead_s, char *err, size_t err_size)
{
    lcac_fom_FederationControl m;
    memset(&m, 0, sizeof m);
    m.serial = ++c->serial;
    m.command = command;
    m.tick = tick;
    m.wall_time_ns =
        realtime(c) && lead_s > 0.0 ? lcac_fed_wall_ns() + (long long)(lead_s * 1e9) : 0;
    lcac_fed_log(c->fed, "replay: %s at tick %lld (serial %d)", lcac_fed_command_name(command),
                 tick, (int)m.serial);
    if (command != lcac_fom_STOP)
        c->last_tick = tick;
    return lcac_fed_publish_control(c->fed, &m, c->ack_timeout_s, err, err_size);
}

/* SEEK's argument: a tick >= 0, rounded down to its frame; -1 when the
 * argument is no tick. */
static long long seek_tick(const char *arg)
{
    char *end;
    errno = 0;
    const long long t = strtoll(arg, &end, 10);
    if (errno || end == arg || *end != '\0' || t < 0)
        return -1;
    return t - t % LCAC_FRAME_TICKS;
}

/* SEEK requested: noted for the replay's next tick. */
static void note_seek(replay_control *c, const lcac_fom_FederationControl *r)
{
    const long long to = seek_tick(r->argument);
    if (to < 0) {
        lcac_fed_log_at(c->fed, LCAC_LOG_WARNING,
                        "replay: SEEK '%s' ignored: its argument is no tick (an integer >= 0)",
                        r->argument);
        return;
    }
    c->seek_to = to;
}

int replay_control_poll(replay_control *c, long long tick, char *err, size_t err_size)
{
    lcac_fom_FederationControl r;
    while (lcac_fed_next_request(c->fed, &r)) {
        switch (r.command) {
        case lcac_fom_FREEZE:
            if (c->freeze_at >= 0)
                break; /* a pause already on its way */
            /* every federate refuses a command of a tick before the last
             * one's (fed_control.c): after a seek back the pause waits for
             * that tick */
            c->freeze_at = lcac_fed_command_tick(tick + LCAC_FED_COMMAND_LEAD);
            if (c->freeze_at < c->last_tick)
                c->freeze_at = c->last_tick;
            c->run_asked = 0;
            if (replay_control_issue(c, lcac_fom_FREEZE, c->freeze_at, 0.0, err, err_size) != 0)
                return -1;
            break;
        case lcac_fom_RUN:
            c->run_asked = c->freeze_at >= 0;
            break;
        case lcac_fom_SEEK:
            note_seek(c, &r);
            break;
        case lcac_fom_STOP:
            c->stop_asked = 1;
            break;
        default:
            lcac_fed_log_at(c->fed, LCAC_LOG_WARNING, "replay: request %s ignored",
                            lcac_fed_command_name(r.command));
            break;
        }
    }
    return 0;
}

/* The requests while paused: 1 when RUN came, 0 else (STOP, SEEK noted). */
static int run_requested(replay_control *c)
{
    int run = c->run_asked;
    lcac_fom_FederationControl r;
    while (lcac_fed_next_request(c->fed, &r)) {
        if (r.command == lcac_fom_RUN)
            run = 1;
        else if (r.command == lcac_fom_STOP)
            c->stop_asked = 1;
        else if (r.command == lcac_fom_SEEK)
            note_seek(c, &r);
        else if (r.command != lcac_fom_FREEZE) /* FREEZE: paused already */
            lcac_fed_log_at(c->fed, LCAC_LOG_WARNING, "replay: request %s ignored while paused",
                            lcac_fed_command_name(r.command));
    }
    return run;
}

int replay_control_hold(replay_control *c, long long tick, int64_t *resume_ns, char *err,
                        size_t err_size)
{
    lcac_fed_set_state(c->fed, lcac_fom_FROZEN, tick);
    lcac_fed_log(c->fed, "replay: paused at tick %lld", tick);
    const double paused_at_s = lcac_fed_monotonic_s();
    while (!run_requested(c)) {
        if (c->stop_asked || lcac_fed_should_stop(c->fed))
            return 1;
        char ignored[256];
        (void)lcac_fed_poll_peers(c->fed, ignored, sizeof ignored); /* the heartbeat */
        const struct timespec pause = {0, HOLD_POLL_NS};
        nanosleep(&pause, NULL);
    }
    c->freeze_at = -1;
    c->run_asked = 0;
    /* taken with the RUN's wall time, before the wait for its
     * acknowledgements: the federates release the tick then */
    *resume_ns = lcac_fed_monotonic_ns() + (realtime(c) ? (int64_t)(RUN_LEAD_S * 1e9) : 0);
    if (replay_control_issue(c, lcac_fom_RUN, tick, RUN_LEAD_S, err, err_size) != 0)
        return -1;
    lcac_fed_log(c->fed, "replay: resumed at tick %lld after %.2f s paused", tick,
                 lcac_fed_monotonic_s() - paused_at_s);
    lcac_fed_set_state(c->fed, lcac_fom_RUNNING, tick);
    lcac_fed_note_resumed(c->fed, lcac_fed_monotonic_s() - paused_at_s);
    return 0;
}
