/*
 * fed_run.c - a run's course in logical time (fed_run.h): START, the frame
 * boundaries where FREEZE, RUN and RESET apply, the end.
 */
#include "fed_run.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#define RUN_FROZEN_POLL_NS 1000000L /* the frozen wait's poll period */
#define RUN_START_POLL_NS 1000000L

const char *lcac_fed_command_name(int command)
{
    static const char *const names[] = {"START", "FREEZE", "RUN", "RESET",
                                        "SAVE",  "RESTORE", "STOP"};
    return command >= 0 && command < (int)(sizeof names / sizeof names[0]) ? names[command] : "?";
}

long long lcac_fed_wall_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

static long long mono_now_ns(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (long long)ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

long long lcac_fed_command_tick(long long tick)
{
    if (tick <= 0)
        return 0;
    return (tick + LCAC_FED_COMMAND_GRID - 1) / LCAC_FED_COMMAND_GRID * LCAC_FED_COMMAND_GRID;
}

long long lcac_fed_run_scenario_tick(const lcac_fed_run *r, long long tick)
{
    return tick - r->origin;
}

/* Real time: tick is released at the wall time (UTC ns) wall_ns, turned
 * into this host's CLOCK_MONOTONIC, the clock frames are released by. */
static void epoch_from_wall(lcac_fed_run *r, long long tick, long long wall_ns)
{
    if (lcac_fed_options_of(r->fed)->mode != LCAC_FED_REALTIME || wall_ns <= 0)
        return;
    const long long mono_at = mono_now_ns() + (wall_ns - lcac_fed_wall_ns());
    lcac_fed_set_epoch_ns(r->fed, mono_at - tick * (1000000000LL / LCAC_FED_TICKS_PER_S));
}

/* Move the commands the runtime holds into pending (they come in serial order). */
static void take_new(lcac_fed_run *r)
{
    lcac_fom_FederationControl c;
    while (lcac_fed_next_control(r->fed, &c)) {
        if (c.command == lcac_fom_START)
            continue; /* a repeat of the start, e.g. from a restarted instructor */
        if (r->npending == LCAC_FED_RUN_PENDING) {
            lcac_fed_log(r->fed, "%d commands pending: %s for tick %lld (serial %d) dropped",
                         LCAC_FED_RUN_PENDING, lcac_fed_command_name(c.command),
                         (long long)c.tick, (int)c.serial);
            continue;
        }
        r->pending[r->npending++] = c;
    }
}

static void drop_pending(lcac_fed_run *r, int i)
{
    r->npending--;
    memmove(&r->pending[i], &r->pending[i + 1], (size_t)(r->npending - i) * sizeof r->pending[0]);
}

int lcac_fed_run_start(lcac_fed_run *r, lcac_fed *f, long long run_ticks, double timeout_s,
                       char *err, size_t err_size)
{
    memset(r, 0, sizeof *r);
    r->fed = f;
    r->run_ticks = run_ticks;
    r->end = run_ticks;
    const long long deadline = mono_now_ns() + (long long)(timeout_s * 1e9);
    const long long polls = (long long)(timeout_s * 1e9 / RUN_START_POLL_NS) + 1;
    for (long long k = 0; k < polls; k++) {
        lcac_fom_FederationControl c;
        while (lcac_fed_next_control(f, &c)) {
            if (c.command == lcac_fom_START) {
                epoch_from_wall(r, c.tick, c.wall_time_ns);
                lcac_fed_log(f, "START (serial %d)", (int)c.serial);
                return 0;
            }
            if (r->npending < LCAC_FED_RUN_PENDING)
                r->pending[r->npending++] = c;
        }
        if (lcac_fed_should_stop(f)) {
            snprintf(err, err_size, "stopped before START");
            return -1;
        }
        if (mono_now_ns() > deadline)
            break;
        char ignored[256];
        (void)lcac_fed_poll_peers(f, ignored, sizeof ignored); /* heartbeat, joins */
        const struct timespec pause = {0, RUN_START_POLL_NS};
        nanosleep(&pause, NULL);
    }
    snprintf(err, err_size, "no START from the instructor (the scenario federate) within %.1f s",
             timeout_s);
    return -1;
}

/* FREEZE at tick: hold until RUN (0) or a stop (-1). */
static int freeze_wait(lcac_fed_run *r, long long tick, lcac_fed_frozen_fn frozen, void *ctx)
{
    r->freezes++;
    lcac_fed_note_commands(r->fed, r->freezes, r->resets);
    lcac_fed_set_state(r->fed, lcac_fom_FROZEN, tick);
    for (;;) {
        if (lcac_fed_should_stop(r->fed))
            return -1;
        take_new(r);
        for (int i = 0; i < r->npending; i++) {
            const lcac_fom_FederationControl c = r->pending[i];
            if (c.command != lcac_fom_RUN)
                continue;
            drop_pending(r, i);
            epoch_from_wall(r, tick, c.wall_time_ns);
            lcac_fed_log(r->fed, "RUN at tick %lld (serial %d)", tick, (int)c.serial);
            lcac_fed_set_state(r->fed, lcac_fom_RUNNING, tick);
            return 0;
        }
        char ignored[256];
        (void)lcac_fed_poll_peers(r->fed, ignored, sizeof ignored); /* heartbeat while frozen */
        if (frozen)
            frozen(ctx, tick);
        const struct timespec pause = {0, RUN_FROZEN_POLL_NS};
        nanosleep(&pause, NULL);
    }
}

enum lcac_fed_gate lcac_fed_run_gate(lcac_fed_run *r, long long tick, lcac_fed_frozen_fn frozen,
                                     void *ctx)
{
    int reset = 0;
    take_new(r);
    for (;;) {
        if (lcac_fed_should_stop(r->fed))
            return LCAC_FED_END;
        int i = 0;
        while (i < r->npending && r->pending[i].tick > tick)
            i++;
        if (i == r->npending)
            break;
        const lcac_fom_FederationControl c = r->pending[i];
        drop_pending(r, i);
        if (c.tick < tick)
            lcac_fed_log(r->fed, "%s for tick %lld reached this federate at tick %lld, too late: "
                         "applied now, so this run is not reproducible",
                         lcac_fed_command_name(c.command), (long long)c.tick, tick);
        switch (c.command) {
        case lcac_fom_FREEZE:
            lcac_fed_log(r->fed, "FREEZE at tick %lld (serial %d)", tick, (int)c.serial);
            if (freeze_wait(r, tick, frozen, ctx) != 0)
                return LCAC_FED_END;
            break;
        case lcac_fom_RESET:
            r->origin = tick;
            r->end = tick + r->run_ticks;
            r->resets++;
            reset = 1;
            lcac_fed_note_commands(r->fed, r->freezes, r->resets);
            lcac_fed_log(r->fed, "RESET at tick %lld (serial %d): the run restarts from the initial "
                         "conditions and ends at tick %lld", tick, (int)c.serial, r->end);
            break;
        case lcac_fom_STOP:
            return LCAC_FED_END;
        case lcac_fom_RUN:
            break; /* not frozen: nothing to resume */
        default:
            lcac_fed_log(r->fed, "%s at tick %lld (serial %d) is not applied by this federate",
                         lcac_fed_command_name(c.command), (long long)c.tick, (int)c.serial);
            break;
        }
    }
    if (tick >= r->end)
        return LCAC_FED_END;
    return reset ? LCAC_FED_RESET : LCAC_FED_GO;
}

int lcac_fed_run_reset_at(lcac_fed_run *r, long long tick)
{
    take_new(r);
    for (int i = 0; i < r->npending; i++)
        if (r->pending[i].command == lcac_fom_RESET && r->pending[i].tick == tick)
            return 1;
    return 0;
}
