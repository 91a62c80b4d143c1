/*
 * fed_run.c - a run's course in logical time (fed_run.h): START, the frame
 * boundaries where FREEZE, RUN and RESET apply, the end.
 */
#include "fed_run.h"
#include "fed_snapshots.h"

#include <errno.h>
#include <inttypes.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "fom.h"

#define RUN_FROZEN_POLL_NS 1000000L /* the frozen wait's poll period */
#define RUN_START_POLL_NS 1000000L
#define RUN_MAX_LEAD_NS 10000000000LL /* a START or RUN at most 10 s ahead (or behind) */

const char *lcac_fed_command_name(int command)
{
    static const char *const names[] = {"START",   "FREEZE", "RUN",    "RESET", "SAVE",
                                        "RESTORE", "STOP",   "REWIND", "SEEK"};
    return command >= 0 && command < (int)(sizeof names / sizeof names[0]) ? names[command] : "?";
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
    long long ahead_ns = wall_ns - lcac_fed_wall_ns();
    if (ahead_ns > RUN_MAX_LEAD_NS || ahead_ns < -RUN_MAX_LEAD_NS) {
        /* a command's wall time is data like any other: one that would
         * hold the federate for hours (a rogue, a host's clock far off) is
         * not believed; the tick is released now */
        lcac_fed_log_at(r->fed, LCAC_LOG_WARNING,
                        "tick %lld: wall time %.1f s from now, beyond +-%.0f s: released now",
                        tick, (double)ahead_ns / 1e9, (double)RUN_MAX_LEAD_NS / 1e9);
        ahead_ns = 0;
    }
    const long long mono_at = (long long)lcac_fed_monotonic_ns() + ahead_ns;
    lcac_fed_set_epoch_ns(r->fed, mono_at - tick * (1000000000LL / LCAC_FED_TICKS_PER_S));
}

/* c after the pending commands; 0, or -1 when LCAC_FED_RUN_PENDING are held. */
static int pend(lcac_fed_run *r, const lcac_fom_FederationControl *c)
{
    if (r->npending == LCAC_FED_RUN_PENDING)
        return -1;
    r->pending[r->npending++] = *c;
    return 0;
}

/* Move the commands the runtime holds into pending (they come in serial
 * order); the number dropped because pending was full. */
static int take_new(lcac_fed_run *r)
{
    lcac_fom_FederationControl c;
    int dropped = 0;
    while (lcac_fed_next_control(r->fed, &c)) {
        if (c.command == lcac_fom_START)
            continue; /* a repeat of the start, e.g. from a restarted instructor */
        if (pend(r, &c) != 0) {
            lcac_fed_log_at(r->fed, LCAC_LOG_WARNING,
                            "%d commands pending: %s for tick %lld (serial %d) dropped",
                            LCAC_FED_RUN_PENDING, lcac_fed_command_name(c.command),
                            (long long)c.tick, (int)c.serial);
            dropped++;
        }
    }
    return dropped;
}

int lcac_fed_run_take_commands(lcac_fed_run *r)
{
    return take_new(r);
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
    lcac_fed_set_run_end(f, r->end);
    const long long deadline = (long long)lcac_fed_monotonic_ns() + (long long)(timeout_s * 1e9);
    const long long polls = (long long)(timeout_s * 1e9 / RUN_START_POLL_NS) + 1;
    for (long long k = 0; k < polls; k++) {
        lcac_fom_FederationControl c;
        while (lcac_fed_next_control(f, &c)) {
            if (c.command == lcac_fom_START) {
                epoch_from_wall(r, c.tick, c.wall_time_ns);
                lcac_fed_log(f, "START (serial %d)", (int)c.serial);
                return 0;
            }
            (void)pend(r, &c); /* full: the oldest commands are the run's */
        }
        if (lcac_fed_should_stop(f)) {
            snprintf(err, err_size, "stopped before START");
            return -1;
        }
        if ((long long)lcac_fed_monotonic_ns() > deadline)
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

int lcac_fed_save_put(FILE *f, const void *p, size_t size)
{
    return size == 0 || fwrite(p, size, 1, f) == 1 ? 0 : -1;
}

int lcac_fed_save_get(FILE *f, void *p, size_t size)
{
    return size == 0 || fread(p, size, 1, f) == 1 ? 0 : -1;
}

void lcac_fed_run_set_hooks(lcac_fed_run *r, const lcac_fed_run_hooks *h, void *ctx)
{
    r->hooks = h;
    r->hooks_ctx = ctx;
}

int lcac_fed_parse_restore(const char *arg, char *name, size_t name_size, long long *save_tick,
                           long long *save_origin)
{
    const char *c1 = strchr(arg, ':');
    if (!c1 || c1 == arg || (size_t)(c1 - arg) >= name_size)
        return -1;
    char tail;
    if (sscanf(c1 + 1, "%lld:%lld%c", save_tick, save_origin, &tail) != 2 || *save_tick < 0 ||
        *save_origin < 0 || *save_origin > *save_tick)
        return -1;
    memcpy(name, arg, (size_t)(c1 - arg));
    name[c1 - arg] = '\0';
    return 0;
}

/* A save's name is a file name: letters, digits, '-', '_', '.' (no '..'). */
static int save_name_ok(const char *name)
{
    if (!name[0] || strcmp(name, ".") == 0 || strstr(name, ".."))
        return 0;
    for (const char *p = name; *p; p++)
        if (!((*p >= 'a' && *p <= 'z') || (*p >= 'A' && *p <= 'Z') || (*p >= '0' && *p <= '9') ||
              *p == '-' || *p == '_' || *p == '.'))
            return 0;
    return 1;
}

/* SAVE_DIR/NAME/FEDERATE.save; the folders made when writing. */
static FILE *open_save(const lcac_fed_run *r, const char *name, int write, char *path,
                       size_t size)
{
    const lcac_fed_options *o = lcac_fed_options_of(r->fed);
    if (!save_name_ok(name)) {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "save name '%s': letters, digits, '-', '_' and '.' only", name);
        return NULL;
    }
    snprintf(path, size, "%s/%s", o->save_dir, name);
    if (write && ((mkdir(o->save_dir, 0755) != 0 && errno != EEXIST) ||
                  (mkdir(path, 0755) != 0 && errno != EEXIST))) {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "cannot make the save folder %s: %s", path, strerror(errno));
        return NULL;
    }
    snprintf(path, size, "%s/%s/%s.save", o->save_dir, name, o->name);
    FILE *f = fopen(path, write ? "wb" : "rb");
    if (!f)
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "cannot %s %s: %s", write ? "write" : "read", path, strerror(errno));
    return f;
}

/* SAVE before tick: the header line, then the federate's part. */
static void save(lcac_fed_run *r, const char *name, long long tick)
{
    char path[512];
    if (!r->hooks) {
        lcac_fed_log_at(r->fed, LCAC_LOG_WARNING,
                        "SAVE '%s' at tick %lld: this federate has no state to save", name,
                        tick);
        return;
    }
    FILE *f = open_save(r, name, 1, path, sizeof path);
    if (!f)
        return;
    fprintf(f, "lcac-save 1 fom %016" PRIx64 " tick %lld origin %lld federate %s\n", lcac_fom_hash(),
            tick, r->origin, lcac_fed_options_of(r->fed)->name);
    const int rc = r->hooks->save(r->hooks_ctx, f, tick);
    if (fclose(f) != 0 || rc != 0)
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "SAVE '%s' at tick %lld: writing %s failed", name, tick, path);
    else
        lcac_fed_log(r->fed, "SAVE '%s': the state before tick %lld in %s", name, tick, path);
    if (rc == 0 && lcac_fed_snapshot_tick(name) >= 0) {
        const lcac_fed_options *o = lcac_fed_options_of(r->fed);
        const int pruned = lcac_fed_snapshot_prune(o->save_dir, o->name);
        if (pruned > 0)
            lcac_fed_log_at(r->fed, LCAC_LOG_DEBUG, "snapshots: %d older one%s deleted", pruned,
                            pruned == 1 ? "" : "s");
    }
}

/* The save of NAME for this federate, past its header, checked against the
 * object model and the tick the RESTORE names; NULL (logged) else. */
static FILE *open_restore(lcac_fed_run *r, const char *name, long long save_tick)
{
    char path[512], fed[LCAC_FED_NAME_LEN];
    FILE *f = open_save(r, name, 0, path, sizeof path);
    if (!f)
        return NULL;
    unsigned long long fom = 0;
    long long tick = -1, origin = -1;
    if (fscanf(f, "lcac-save 1 fom %llx tick %lld origin %lld federate %47s", &fom, &tick, &origin,
               fed) != 4 || fgetc(f) != '\n') {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR, "%s:1: not an lcac-save 1 header", path);
    } else if (fom != lcac_fom_hash()) {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "%s: saved by a federate of object model %016llx, this is %016" PRIx64,
                        path, fom, lcac_fom_hash());
    } else if (tick != save_tick) {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "%s: saved at tick %lld, the RESTORE names tick %lld", path, tick,
                        save_tick);
    } else {
        return f;
    }
    fclose(f);
    return NULL;
}

/* The run's course after a RESET at tick: it repeats from its origin. */
static void course_reset(lcac_fed_run *r, long long tick)
{
    r->origin = tick;
    r->end = tick + r->run_ticks;
    lcac_fed_set_run_end(r->fed, r->end);
    r->resets++;
}

/* The run's course after a RESTORE at tick of the save of tick s_tick, made
 * when the origin was s_origin: the run from tick goes on as from s_tick. */
static void course_restored(lcac_fed_run *r, long long tick, long long s_tick, long long s_origin)
{
    r->origin = tick - (s_tick - s_origin);
    r->end = r->origin + r->run_ticks;
    lcac_fed_set_run_end(r->fed, r->end);
}

/* RESTORE at tick: the federate's part loaded, its frames from here on as
 * from the save's tick.  0, or -1 (logged: the run cannot go on). */
static int restore(lcac_fed_run *r, const char *arg, long long tick)
{
    char name[LCAC_FED_NAME_LEN];
    long long s_tick, s_origin;
    if (lcac_fed_parse_restore(arg, name, sizeof name, &s_tick, &s_origin) != 0) {
        lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                        "RESTORE at tick %lld: argument '%s' is not NAME:TICK:ORIGIN", tick,
                        arg);
        return -1;
    }
    if (r->hooks) {
        FILE *f = open_restore(r, name, s_tick);
        if (!f)
            return -1;
        const int rc = r->hooks->restore(r->hooks_ctx, f, s_tick, tick);
        fclose(f);
        if (rc != 0) {
            lcac_fed_log_at(r->fed, LCAC_LOG_ERROR,
                            "RESTORE '%s': its state could not be read", name);
            return -1;
        }
    }
    course_restored(r, tick, s_tick, s_origin);
    lcac_fed_log(r->fed, "RESTORE '%s' at tick %lld: the run goes on as from tick %lld and ends at "
                 "tick %lld", name, tick, s_tick, r->end);
    return 0;
}

FILE *lcac_fed_run_restore_at(lcac_fed_run *r, long long tick, long long *from_tick)
{
    take_new(r);
    for (int i = 0; i < r->npending; i++) {
        const lcac_fom_FederationControl *c = &r->pending[i];
        char name[LCAC_FED_NAME_LEN];
        long long s_tick, s_origin;
        if (c->command == lcac_fom_RESTORE && c->tick == tick &&
            lcac_fed_parse_restore(c->argument, name, sizeof name, &s_tick, &s_origin) == 0) {
            *from_tick = s_tick;
            return open_restore(r, name, s_tick);
        }
    }
    return NULL;
}

/* FREEZE at tick: hold until RUN (0) or a stop (-1). */
static int freeze_wait(lcac_fed_run *r, long long tick, lcac_fed_frozen_fn frozen, void *ctx)
{
    r->freezes++;
    lcac_fed_note_commands(r->fed, r->freezes, r->resets);
    lcac_fed_set_state(r->fed, lcac_fom_FROZEN, tick);
    const double frozen_at_s = lcac_fed_monotonic_s();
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
            const double held_s = lcac_fed_monotonic_s() - frozen_at_s;
            lcac_fed_log(r->fed, "RUN at tick %lld (serial %d) after %.2f s frozen", tick,
                         (int)c.serial, held_s);
            lcac_fed_set_state(r->fed, lcac_fom_RUNNING, tick);
            lcac_fed_note_resumed(r->fed, held_s);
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
            lcac_fed_log_at(r->fed, LCAC_LOG_WARNING,
                            "%s for tick %lld reached this federate at tick %lld, too late: "
                            "applied now, so this run is not reproducible",
                            lcac_fed_command_name(c.command), (long long)c.tick, tick);
        switch (c.command) {
        case lcac_fom_FREEZE:
            lcac_fed_log(r->fed, "FREEZE at tick %lld (serial %d)", tick, (int)c.serial);
            if (freeze_wait(r, tick, frozen, ctx) != 0)
                return LCAC_FED_END;
            break;
        case lcac_fom_RESET:
            course_reset(r, tick);
            reset = 1;
            lcac_fed_note_commands(r->fed, r->freezes, r->resets);
            lcac_fed_log(r->fed, "RESET at tick %lld (serial %d): the run restarts from the initial "
                         "conditions and ends at tick %lld", tick, (int)c.serial, r->end);
            break;
        case lcac_fom_STOP:
            return LCAC_FED_END;
        case lcac_fom_RUN:
            break; /* not frozen: nothing to resume */
        case lcac_fom_SAVE:
            save(r, c.argument, tick);
            break;
        case lcac_fom_RESTORE:
            if (restore(r, c.argument, tick) != 0)
                return LCAC_FED_END;
            break;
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

void lcac_fed_run_replay_past(lcac_fed_run *r, long long tick, long long *fresh,
                              int *fresh_is_restore)
{
    *fresh = 0;
    *fresh_is_restore = 0;
    for (int i = 0; i < r->npending;) {
        const lcac_fom_FederationControl c = r->pending[i];
        if (c.tick >= tick) {
            i++;
            continue;
        }
        char name[LCAC_FED_NAME_LEN];
        long long s_tick, s_origin;
        if (c.command == lcac_fom_RESET) {
            course_reset(r, c.tick);
            *fresh = c.tick;
            *fresh_is_restore = 0;
        } else if (c.command == lcac_fom_RESTORE &&
                   lcac_fed_parse_restore(c.argument, name, sizeof name, &s_tick, &s_origin) == 0) {
            course_restored(r, c.tick, s_tick, s_origin);
            *fresh = c.tick;
            *fresh_is_restore = 1;
        } else if (c.command == lcac_fom_FREEZE) {
            r->freezes++;
        }
        lcac_fed_log(r->fed, "rejoin: %s of tick %lld (serial %d) is past: replayed for the run's "
                     "course (origin %lld, end %lld)", lcac_fed_command_name(c.command),
                     (long long)c.tick, (int)c.serial, r->origin, r->end);
        drop_pending(r, i);
    }
    lcac_fed_note_commands(r->fed, r->freezes, r->resets);
}
