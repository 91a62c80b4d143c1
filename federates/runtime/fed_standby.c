/*
 * fed_standby.c - a hot standby's outputs kept and republished (fed_standby.h).
 */
#include "fed_standby.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fed_args.h"
#include "lcac/exit_codes.h"

void lcac_fed_standby_init(lcac_fed_standby *sb, lcac_fed *f, int is_standby,
                           const char *primary_name)
{
    memset(sb, 0, sizeof *sb);
    sb->fed = f;
    sb->is_standby = is_standby;
    const lcac_fed_options *o = lcac_fed_options_of(f);
    sb->realtime = o && o->mode == LCAC_FED_REALTIME;
    snprintf(sb->primary, sizeof sb->primary, "%s", primary_name ? primary_name : "");
    sb->delivered = -1;
    sb->delivered_at_republish = -1;
    sb->republished_s = -1.0;
    sb->takeover_tick = -1;
}

/* The watch readers and the waitset belong to the participant (deleted
 * when the federate resigns). */
void lcac_fed_standby_destroy(lcac_fed_standby *sb)
{
    for (int i = 0; i < sb->nw; i++) {
        free(sb->w[i].ring);
        free(sb->w[i].scratch);
    }
    sb->nw = 0;
}

static int add_fail(char *err, size_t err_size, const char *what, dds_return_t rc)
{
    snprintf(err, err_size, "hot standby: %s%s%s", what, rc < 0 ? ": " : "",
             rc < 0 ? dds_strretcode(rc) : "");
    return -1;
}

int lcac_fed_standby_add_writer(lcac_fed_standby *sb, dds_entity_t writer, const char *profile,
                                size_t sample_size, size_t tick_offset, char *err,
                                size_t err_size)
{
    if (!sb->is_standby)
        return 0;
    if (sb->nw == LCAC_FED_STANDBY_WRITERS)
        return add_fail(err, err_size, "too many writers to keep", 0);
    lcac_fed_standby_writer *w = &sb->w[sb->nw];
    memset(w, 0, sizeof *w);
    w->ring = calloc(LCAC_FED_STANDBY_FRAMES, sample_size);
    w->scratch = calloc(1, sample_size);
    if (!w->ring || !w->scratch) {
        free(w->ring);
        free(w->scratch);
        return add_fail(err, err_size, "out of memory", 0);
    }
    w->writer = writer;
    w->sample_size = sample_size;
    w->tick_offset = tick_offset;
    w->seen = -1;
    w->newest = 0;
    w->from = -1;
    for (int k = 0; k < LCAC_FED_STANDBY_FRAMES; k++)
        w->tick[k] = -1;
    sb->nw++; /* freed by fini from here on */
    dds_return_t rc = dds_get_instance_handle(writer, &w->self);
    if (rc < 0)
        return add_fail(err, err_size, "the writer's handle", rc);
    const dds_entity_t topic = dds_get_topic(writer);
    w->watch = topic < 0 ? topic : lcac_fed_reader(sb->fed, topic, profile);
    if (w->watch < 0)
        return add_fail(err, err_size, "the reader watching the primary", w->watch);
    /* matched now, long before it writes: no discovery in the way of a takeover */
    w->takeover = lcac_fed_writer(sb->fed, topic, LCAC_FED_STANDBY_TAKEOVER_PROFILE);
    if (w->takeover < 0)
        return add_fail(err, err_size, "the takeover writer (" LCAC_FED_STANDBY_TAKEOVER_PROFILE ")",
                        w->takeover);
    rc = dds_get_instance_handle(w->takeover, &w->self_takeover);
    if (rc < 0)
        return add_fail(err, err_size, "the takeover writer's handle", rc);
    if (!sb->waitset) {
        sb->waitset = dds_create_waitset(dds_get_participant(writer));
        if (sb->waitset < 0)
            return add_fail(err, err_size, "waitset", sb->waitset);
    }
    const dds_entity_t cond = dds_create_readcondition(w->watch, DDS_ANY_STATE);
    rc = cond < 0 ? cond : dds_waitset_attach(sb->waitset, cond, 0);
    return rc < 0 ? add_fail(err, err_size, "the watch's read condition", rc) : 0;
}

dds_return_t lcac_fed_standby_write(lcac_fed_standby *sb, dds_entity_t writer, const void *sample)
{
    for (int i = 0; sb->is_standby && i < sb->nw; i++) {
        lcac_fed_standby_writer *w = &sb->w[i];
        if (w->writer != writer)
            continue;
        const dds_return_t rc = dds_write(sb->owner ? w->takeover : writer, sample);
        long long tick;
        memcpy(&tick, (const unsigned char *)sample + w->tick_offset, sizeof tick);
        const int k = (int)((unsigned long long)tick % LCAC_FED_STANDBY_FRAMES);
        memcpy(w->ring + (size_t)k * w->sample_size, sample, w->sample_size);
        w->tick[k] = tick;
        if (tick > w->newest)
            w->newest = tick;
        return rc;
    }
    return dds_write(writer, sample);
}

void lcac_fed_standby_delivered(lcac_fed_standby *sb, long long tick)
{
    if (!sb->realtime && tick > sb->delivered)
        sb->delivered = tick;
}

/* Take what each watch holds: the newest tick another writer (the
 * primary) delivered.  Only the tick is used, and it is range-checked: a
 * negative one or one beyond what this standby's ring could hold of its
 * own newest (a rogue's far future tick would stop every takeover) is
 * ignored; the readers' own checks refuse such samples. */
static void poll_watches(lcac_fed_standby *sb)
{
    for (int i = 0; i < sb->nw; i++) {
        lcac_fed_standby_writer *w = &sb->w[i];
        for (int guard = 0; guard < 1000; guard++) {
            void *samples[1] = {w->scratch};
            dds_sample_info_t info;
            if (dds_take(w->watch, samples, &info, 1, 1) <= 0)
                break;
            if (!info.valid_data || info.publication_handle == w->self ||
                info.publication_handle == w->self_takeover)
                continue; /* this standby's own */
            long long tick;
            memcpy(&tick, w->scratch + w->tick_offset, sizeof tick);
            if (tick > w->seen && tick <= w->newest + LCAC_FED_STANDBY_HORIZON)
                w->seen = tick;
        }
    }
}

/* Every kept sample after w->from, oldest first. */
static void republish(lcac_fed_standby *sb)
{
    for (int i = 0; i < sb->nw; i++) {
        lcac_fed_standby_writer *w = &sb->w[i];
        int order[LCAC_FED_STANDBY_FRAMES], n = 0;
        for (int k = 0; k < LCAC_FED_STANDBY_FRAMES; k++)
            if (w->tick[k] > w->from)
                order[n++] = k;
        for (int a = 1; a < n; a++) /* insertion sort by tick: at most 64 */
            for (int b = a; b > 0 && w->tick[order[b]] < w->tick[order[b - 1]]; b--) {
                const int t = order[b];
                order[b] = order[b - 1];
                order[b - 1] = t;
            }
        for (int k = 0; k < n; k++) {
            (void)dds_write(w->takeover, w->ring + (size_t)order[k] * w->sample_size);
            sb->republished++;
        }
    }
    sb->republished_s = lcac_fed_monotonic_s();
}

/* The primary is gone (why): this standby's writers become the strongest
 * and what it computed after the primary's last delivered tick goes out. */
static void take_over(lcac_fed_standby *sb, const char *why)
{
    poll_watches(sb);
    /* from the last tick the watch saw, that one included: the primary may
     * have died between sending it to this process and to another reader
     * (a reader keeps one sample per tick).  Not the federate's word of
     * what was used: state(T) proves forces(T - 5) used, not the bag
     * pressure of T - 5 that propulsion reads in frame T. */
    for (int i = 0; i < sb->nw; i++)
        sb->w[i].from = sb->w[i].seen - 1;
    sb->owner = 1;
    sb->delivered_at_republish = sb->delivered;
    const long long before = sb->republished;
    republish(sb);
    if (sb->takeovers++ < 10)
        lcac_fed_log_at(sb->fed, LCAC_LOG_WARNING,
                        "took over from '%s' (%s): writing with %s, republished %lld samples "
                 "from tick %lld", sb->primary, why, LCAC_FED_STANDBY_TAKEOVER_PROFILE,
                 sb->republished - before, sb->w[0].from + 1);
}

/* After a takeover: lockstep republishes until delivery moves on, real
 * time once more (a reader that applied the new strength late). */
static void confirm(lcac_fed_standby *sb, double now)
{
    if (sb->confirmed)
        return;
    if (sb->realtime) {
        republish(sb);
        sb->confirmed = 1;
        return;
    }
    if (sb->delivered > sb->delivered_at_republish) {
        sb->confirmed = 1;
        lcac_fed_log(sb->fed, "delivery went on past tick %lld after %lld samples republished",
                     sb->delivered_at_republish, sb->republished);
        return;
    }
    if (now - sb->republished_s >= LCAC_FED_STANDBY_RETRY_S)
        republish(sb);
}

/* The peers' table, at most every 50 ms (the primary's status and tick). */
static void poll_peers(lcac_fed_standby *sb, double now)
{
    if (now - sb->peers_polled_s < 0.05)
        return;
    char ignored[256];
    (void)lcac_fed_poll_peers(sb->fed, ignored, sizeof ignored);
    sb->peers_polled_s = now;
}

void lcac_fed_standby_check(lcac_fed_standby *sb, long long tick, double deadline_s)
{
    if (!sb || !sb->is_standby || !sb->realtime || sb->nw == 0)
        return;
    if (sb->owner) {
        const double now = lcac_fed_monotonic_s();
        poll_watches(sb); /* drained (keep-all) */
        confirm(sb, now);
        return;
    }
    for (int guard = 0; guard < 10000; guard++) {
        poll_watches(sb);
        int missing = -1;
        for (int i = 0; i < sb->nw && missing < 0; i++)
            if (sb->w[i].seen < tick)
                missing = i;
        if (missing < 0)
            return;
        const double left = deadline_s - lcac_fed_monotonic_s();
        if (left <= 0.0 || lcac_fed_should_stop(sb->fed))
            break;
        (void)dds_waitset_wait(sb->waitset, NULL, 0, (dds_duration_t)(left * 1e9) + 1);
    }
    if (lcac_fed_should_stop(sb->fed))
        return;
    char why[96];
    snprintf(why, sizeof why, "its tick %lld missing at this standby's deadline", tick);
    sb->takeover_tick = tick;
    take_over(sb, why);
}

void lcac_fed_standby_idle(void *ctx)
{
    lcac_fed_standby *sb = ctx;
    if (!sb || !sb->is_standby)
        return;
    const double now = lcac_fed_monotonic_s();
    poll_watches(sb); /* keeps the watch readers (keep-all) short */
    if (sb->owner) {
        if (!sb->realtime)
            confirm(sb, now);
        return;
    }
    poll_peers(sb, now); /* learn of the primary's loss soon */
    int alive = 0;
    const int st = lcac_fed_peer_state(sb->fed, sb->primary, &alive);
    if (st < 0 || alive || st == lcac_fom_RESIGNED)
        return; /* the primary is there (or finished cleanly) */
    sb->takeover_tick = sb->w[0].newest;
    take_over(sb, "its status lost liveliness");
}

void lcac_fed_standby_report(const lcac_fed_standby *sb)
{
    if (!sb || !sb->is_standby)
        return;
    lcac_fed_log(sb->fed, "hot standby of '%s': %lld takeovers, %s at the end "
                 "(last takeover at tick %lld), %lld samples republished", sb->primary,
                 sb->takeovers, sb->owner ? "the owner" : "not the owner",
                 sb->takeovers > 0 ? sb->takeover_tick : -1LL, sb->republished);
}

int lcac_fed_take_standby_options(int *argc, char **argv, const char *prog, const char *role,
                                  lcac_fed_standby_options *out)
{
    memset(out, 0, sizeof *out);
    snprintf(out->primary, sizeof out->primary, "%s", role);
    const char *primary = NULL;
    if (lcac_fed_take_option(argc, argv, "--primary", &primary) < 0) {
        lcac_usage_error(prog, "--primary needs the primary's name");
        return -1;
    }
    if (primary)
        snprintf(out->primary, sizeof out->primary, "%s", primary);
    for (int i = 1; i < *argc; i++)
        if (strcmp(argv[i], "--standby") == 0) { /* a flag: taken out here */
            out->standby = 1;
            memmove(&argv[i], &argv[i + 1], (size_t)(*argc - i) * sizeof argv[0]);
            (*argc)--;
            break;
        }
    return 0;
}
