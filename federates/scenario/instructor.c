/*
 * instructor.c - the instructor's commands (instructor.h).
 */
#include "instructor.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_input.h"
#include "fed_run.h"

#define START_LEAD_S 0.5 /* real time: tick 0 this long after START is published */
#define RUN_LEAD_S 0.1   /* real time: the frozen tick this long after RUN */

void lcac_instructor_init(lcac_instructor *in, lcac_fed *f, const lcac_scenario *sc,
                          const lcac_fed_run *run, double ack_timeout_s, double snapshot_every_s)
{
    memset(in, 0, sizeof *in);
    in->fed = f;
    in->sc = sc;
    in->run = run;
    in->ack_timeout_s = ack_timeout_s;
    in->hold_tick = -1;
    in->run_at_s = -1.0;
    in->snapshot_ticks = (long long)llround(snapshot_every_s * LCAC_FED_TICKS_PER_S);
    in->next_snapshot = in->snapshot_ticks;
    in->jump_tick = -1;
}

/* The run's origin at tick: the last RESET or RESTORE issued applies from
 * its tick on, before the instructor's own run has reached it. */
static long long origin_at(const lcac_instructor *in, long long tick)
{
    if (in->jump_tick >= 0 && tick >= in->jump_tick)
        return in->jump_origin;
    return in->run ? in->run->origin : 0;
}

/* A RESET or a RESTORE issued at tick: the origin from then on. */
static void note_jump(lcac_instructor *in, long long tick, long long origin)
{
    in->jump_tick = tick;
    in->jump_origin = origin;
}

static int realtime(const lcac_instructor *in)
{
    return lcac_fed_options_of(in->fed)->mode == LCAC_FED_REALTIME;
}

static int issue_arg(lcac_instructor *in, lcac_fom_ControlCommand command, long long tick,
                     double lead_s, const char *argument, char *err, size_t err_size)
{
    lcac_fom_FederationControl c;
    memset(&c, 0, sizeof c);
    snprintf(c.argument, sizeof c.argument, "%s", argument ? argument : "");
    c.serial = ++in->serial;
    c.command = command;
    c.tick = tick;
    c.wall_time_ns = realtime(in) && lead_s > 0.0 ? lcac_fed_wall_ns() + (long long)(lead_s * 1e9)
                                                  : 0;
    if (command == lcac_fom_RESET)
        note_jump(in, tick, tick);
    lcac_fed_log(in->fed, "instructor: %s%s%s at tick %lld (serial %d)",
                 lcac_fed_command_name(command), c.argument[0] ? " " : "", c.argument, tick,
                 (int)c.serial);
    return lcac_fed_publish_control(in->fed, &c, in->ack_timeout_s, err, err_size);
}

static int issue(lcac_instructor *in, lcac_fom_ControlCommand command, long long tick,
                 double lead_s, char *err, size_t err_size)
{
    return issue_arg(in, command, tick, lead_s, NULL, err, err_size);
}

/* SAVE name at tick, remembered for its RESTORE. */
static int issue_save(lcac_instructor *in, const char *name, long long tick, char *err,
                      size_t err_size)
{
    int k = 0;
    while (k < in->nsaves && strcmp(in->saves[k].name, name) != 0)
        k++;
    if (k == (int)(sizeof in->saves / sizeof in->saves[0])) {
        lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                        "instructor: 16 saves already: SAVE '%s' not issued", name);
        return 0;
    }
    snprintf(in->saves[k].name, sizeof in->saves[k].name, "%s", name);
    in->saves[k].tick = tick;
    in->saves[k].origin = origin_at(in, tick);
    if (k == in->nsaves)
        in->nsaves++;
    return issue_arg(in, lcac_fom_SAVE, tick, 0.0, name, err, err_size);
}

/* RESTORE of the save called name at tick, "NAME:S:O". */
static int issue_restore(lcac_instructor *in, const char *name, long long tick, char *err,
                         size_t err_size)
{
    for (int k = 0; k < in->nsaves; k++)
        if (strcmp(in->saves[k].name, name) == 0) {
            if (in->saves[k].tick >= tick) {
                lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                                "instructor: RESTORE '%s' at tick %lld before its SAVE at "
                                "tick %lld: not issued", name, tick, in->saves[k].tick);
                return 0;
            }
            char arg[96];
            snprintf(arg, sizeof arg, "%s:%lld:%lld", name, in->saves[k].tick,
                     in->saves[k].origin);
            note_jump(in, tick, tick - (in->saves[k].tick - in->saves[k].origin));
            return issue_arg(in, lcac_fom_RESTORE, tick, 0.0, arg, err, err_size);
        }
    lcac_fed_log_at(in->fed, LCAC_LOG_WARNING, "instructor: RESTORE '%s': no such save", name);
    return 0;
}

/* The snapshot due by the frame whose earliest command tick is earliest:
 * SAVE "snapshot-TICK" at the first grid tick at or after its due time. */
static int snapshot_if_due(lcac_instructor *in, long long earliest, char *err, size_t err_size)
{
    if (in->snapshot_ticks <= 0 || earliest < in->next_snapshot)
        return 0;
    const long long due = lcac_fed_command_tick(in->next_snapshot);
    const long long at = due > earliest ? due : earliest;
    while (in->next_snapshot <= at)
        in->next_snapshot += in->snapshot_ticks;
    char name[LCAC_FED_NAME_LEN];
    lcac_fed_snapshot_name(at, name, sizeof name);
    lcac_fed_snapshot_note(&in->snapshots, at, origin_at(in, at));
    return issue_arg(in, lcac_fom_SAVE, at, 0.0, name, err, err_size);
}

/* Back to run time to_s, at tick: the RESTORE of the latest snapshot at
 * or before it, a RESET when there is none (the run at time 0).  now is
 * the instructor's frame: to_s must be behind the run's present. */
static int issue_rewind(lcac_instructor *in, double to_s, long long tick, long long now,
                        char *err, size_t err_size)
{
    const long long origin = origin_at(in, now);
    const long long target = (long long)llround(to_s * LCAC_FED_TICKS_PER_S);
    if (!(to_s >= 0.0) || target > now - origin) {
        lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                        "instructor: REWIND to %.3f s: the run is at %.3f s; not issued", to_s,
                        (double)(now - origin) / LCAC_FED_TICKS_PER_S);
        return 0;
    }
    const int k = lcac_fed_snapshot_find(&in->snapshots, target, tick);
    if (k < 0) {
        lcac_fed_log(in->fed, "instructor: REWIND to %.3f s: no snapshot at or before it, the "
                     "initial conditions", to_s);
        return issue(in, lcac_fom_RESET, tick, 0.0, err, err_size);
    }
    char name[LCAC_FED_NAME_LEN], arg[96];
    lcac_fed_snapshot_name(in->snapshots.kept[k].tick, name, sizeof name);
    snprintf(arg, sizeof arg, "%s:%lld:%lld", name, in->snapshots.kept[k].tick,
             in->snapshots.kept[k].origin);
    const long long snap_run = in->snapshots.kept[k].tick - in->snapshots.kept[k].origin;
    lcac_fed_log(in->fed, "instructor: REWIND to %.3f s: the snapshot of run time %.3f s", to_s,
                 (double)snap_run / LCAC_FED_TICKS_PER_S);
    note_jump(in, tick, tick - snap_run);
    return issue_arg(in, lcac_fom_RESTORE, tick, 0.0, arg, err, err_size);
}

/* A REWIND request's argument, the run time in seconds: 0, or -1. */
static int rewind_seconds(const char *argument, double *to_s)
{
    char *end;
    *to_s = strtod(argument, &end);
    return end != argument && *end == '\0' && isfinite(*to_s) ? 0 : -1;
}

int lcac_instructor_start(lcac_instructor *in, char *err, size_t err_size)
{
    /* every federate's control reader (the roles; the launcher's may add one) */
    if (issue(in, lcac_fom_START, 0, START_LEAD_S, err, err_size) != 0)
        return -1;
    return 0;
}

/* The tick of the timeline's event: on the command grid. */
static long long event_tick(const lcac_instructor_event *e)
{
    return lcac_fed_command_tick((long long)llround(e->at_s * LCAC_FED_TICKS_PER_S));
}

/* A request at the instructor's frame T (not frozen). */
static int request(lcac_instructor *in, const lcac_fom_FederationControl *r, long long T,
                   char *err, size_t err_size)
{
    const long long at = lcac_fed_command_tick(T + LCAC_FED_COMMAND_LEAD);
    switch (r->command) {
    case lcac_fom_FREEZE:
    case lcac_fom_RESET:
        return issue(in, r->command, at, 0.0, err, err_size);
    case lcac_fom_STOP:
        return issue(in, lcac_fom_STOP, T, 0.0, err, err_size);
    case lcac_fom_SAVE:
        return issue_save(in, r->argument, at, err, err_size);
    case lcac_fom_RESTORE:
        return issue_restore(in, r->argument, at, err, err_size);
    case lcac_fom_REWIND: {
        double to_s;
        if (rewind_seconds(r->argument, &to_s) == 0)
            return issue_rewind(in, to_s, at, T, err, err_size);
        lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                        "instructor: REWIND '%s': not a time in seconds; ignored", r->argument);
        return 0;
    }
    default:
        lcac_fed_log_at(in->fed, LCAC_LOG_WARNING, "instructor: request %s ignored while running",
                        lcac_fed_command_name(r->command));
        return 0;
    }
}

int lcac_instructor_frame(lcac_instructor *in, long long T, char *err, size_t err_size)
{
    const long long earliest = lcac_fed_command_tick(T + LCAC_FED_COMMAND_LEAD);
    while (in->next_event < in->sc->n_instructor) {
        const lcac_instructor_event *e = &in->sc->instructor[in->next_event];
        const long long want = event_tick(e);
        if (want >= earliest + LCAC_FED_COMMAND_GRID)
            break; /* not due yet: issued LCAC_FED_COMMAND_LEAD ahead, not more */
        const long long at = want > earliest ? want : earliest;
        if (at != want)
            lcac_fed_log(in->fed, "instructor: event at %.3f s applies at tick %lld, the earliest "
                         "tick a command can reach every federate in time", e->at_s, at);
        lcac_fom_ControlCommand c = lcac_fom_RESET;
        int rc;
        if (e->command == LCAC_INSTRUCT_SAVE) {
            c = lcac_fom_SAVE;
            rc = issue_save(in, e->name, at, err, err_size);
        } else if (e->command == LCAC_INSTRUCT_RESTORE) {
            c = lcac_fom_RESTORE;
            rc = issue_restore(in, e->name, at, err, err_size);
        } else if (e->command == LCAC_INSTRUCT_REWIND) {
            c = lcac_fom_RESTORE;
            rc = issue_rewind(in, e->to_s, at, T, err, err_size);
        } else {
            c = e->command == LCAC_INSTRUCT_FREEZE ? lcac_fom_FREEZE : lcac_fom_RESET;
            rc = issue(in, c, at, 0.0, err, err_size);
        }
        if (rc != 0)
            return -1;
        if (c == lcac_fom_FREEZE) {
            in->hold_tick = at;
            in->hold_s = e->hold_s;
            in->run_at_s = -1.0;
        }
        in->next_event++;
    }
    if (snapshot_if_due(in, earliest, err, err_size) != 0)
        return -1;
    lcac_fom_FederationControl r;
    while (lcac_fed_next_request(in->fed, &r))
        if (request(in, &r, T, err, err_size) != 0)
            return -1;
    return 0;
}

void lcac_instructor_frozen(void *ctx, long long tick)
{
    lcac_instructor *in = ctx;
    char err[256];
    int run = 0;
    if (in->hold_tick == tick) {
        const double now = lcac_fed_monotonic_s();
        if (in->run_at_s < 0.0)
            in->run_at_s = now + in->hold_s;
        run = now >= in->run_at_s;
    }
    lcac_fom_FederationControl r;
    while (lcac_fed_next_request(in->fed, &r)) {
        if (r.command == lcac_fom_RUN) {
            run = 1;
        } else if (r.command == lcac_fom_STOP) {
            if (issue(in, lcac_fom_STOP, tick, 0.0, err, sizeof err) != 0)
                lcac_fed_log_at(in->fed, LCAC_LOG_WARNING, "instructor: %s", err);
        } else if (r.command == lcac_fom_RESET || r.command == lcac_fom_REWIND) {
            /* after the RUN: the frozen tick itself has been reached by some */
            const long long at = lcac_fed_command_tick(tick + LCAC_FED_COMMAND_LEAD);
            double to_s = 0.0;
            int rc = 0;
            if (r.command == lcac_fom_RESET)
                rc = issue(in, lcac_fom_RESET, at, 0.0, err, sizeof err);
            else if (rewind_seconds(r.argument, &to_s) == 0)
                rc = issue_rewind(in, to_s, at, tick, err, sizeof err);
            if (rc != 0)
                lcac_fed_log_at(in->fed, LCAC_LOG_WARNING, "instructor: %s", err);
        } else {
            lcac_fed_log_at(in->fed, LCAC_LOG_WARNING,
                            "instructor: request %s ignored while frozen",
                            lcac_fed_command_name(r.command));
        }
    }
    if (!run)
        return;
    in->hold_tick = -1;
    if (issue(in, lcac_fom_RUN, tick, RUN_LEAD_S, err, sizeof err) != 0) {
        lcac_fed_log_at(in->fed, LCAC_LOG_ERROR, "instructor: %s", err);
        in->failed = 1;
    }
}
