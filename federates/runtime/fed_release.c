/*
 * fed_release.c - a federate's frame release and its statistics (fed.h).
 *
 * Time (federates/README.md, the schedule): logical ticks of 1/150 s.  In
 * real time the federate releases each frame at the absolute CLOCK_MONOTONIC time
 * epoch + tick / 150 s (clock_nanosleep with TIMER_ABSTIME, so errors do not
 * accumulate) and records |release - schedule| of the last 4096 frames;
 * in lockstep lcac_fed_release_tick returns at once and the federate's
 * progress is paced by its inputs alone.
 */
#include "fed_private.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* ---- time ----------------------------------------------------------------- */

void lcac_fed_set_epoch_ns(lcac_fed *f, int64_t epoch_ns)
{
    if (!f)
        return;
    if (f->epoch_set && f->frames > 0)
        f->epoch_shift_ns += epoch_ns - f->epoch_ns;
    f->epoch_ns = epoch_ns;
    f->epoch_set = 1;
}

void lcac_fed_release_tick(lcac_fed *f, long long tick)
{
    if (!f || f->opts.mode != LCAC_FED_REALTIME)
        return;
    if (!f->epoch_set) /* no epoch agreed: this tick is released now */
        lcac_fed_set_epoch_ns(f, lcac_fed_monotonic_ns() - lcac_fed_tick_ns(tick));
    const int64_t scheduled = f->epoch_ns + lcac_fed_tick_ns(tick);
    struct timespec ts = {(time_t)(scheduled / LCAC_FED_NS_PER_S),
                          (long)(scheduled % LCAC_FED_NS_PER_S)};
    if (scheduled < 0)
        ts.tv_sec = 0, ts.tv_nsec = 0;
    /* with a spin, sleep to US before the release and spin the rest: the
     * timer's wake-up latency (tens of us, ms on a loaded host without
     * SCHED_FIFO) falls inside the spin instead of after the release */
    const int64_t wake = scheduled - (int64_t)f->opts.spin_us * 1000;
    if (wake > 0) {
        ts.tv_sec = (time_t)(wake / LCAC_FED_NS_PER_S);
        ts.tv_nsec = (long)(wake % LCAC_FED_NS_PER_S);
    }
    int rc;
    while ((rc = clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, NULL)) == EINTR)
        if (lcac_fed_should_stop(f))
            return;
    if (rc != 0)
        lcac_fed_log_at(f, LCAC_LOG_ERROR, "clock_nanosleep: %s", strerror(rc));
    int64_t now = lcac_fed_monotonic_ns();
    /* bounded: the spin ends at the release, at most spin_us after the wake */
    for (long k = 0; f->opts.spin_us > 0 && now < scheduled && k < 100000000L; k++)
        now = lcac_fed_monotonic_ns();
    const int64_t e = now > scheduled ? now - scheduled : scheduled - now;
    f->error_ns[f->frames % FED_STATS_FRAMES] = e;
    if (f->frames == 0)
        f->first_release_ns = now;
    f->last_release_ns = now;
    f->frames++;
}

static int cmp_i64(const void *a, const void *b)
{
    int64_t x = *(const int64_t *)a, y = *(const int64_t *)b;
    return (x > y) - (x < y);
}

/* Nearest rank: the smallest value with at least p of the values <= it. */
static double rank_s(const int64_t *sorted, size_t n, double p)
{
    size_t k = (size_t)ceil(p * (double)n);
    k = k == 0 ? 0 : k - 1;
    if (k >= n)
        k = n - 1;
    return (double)sorted[k] / 1e9;
}

/* The status's period fields, from the statistics (at most once a second). */
void fed_fill_period_stats(lcac_fed *f)
{
    lcac_fed_period_stats ps;
    lcac_fed_period_stats_get(f, &ps);
    f->status.mean_period_s = ps.mean_period_s;
    f->status.period_p50_error_s = ps.p50_error_s;
    f->status.period_p99_error_s = ps.p99_error_s;
    f->status.period_max_error_s = ps.max_error_s;
    f->stats_ns = lcac_fed_monotonic_ns();
}

void lcac_fed_period_stats_get(const lcac_fed *f, lcac_fed_period_stats *out)
{
    if (!out)
        return;
    memset(out, 0, sizeof *out);
    if (!f || f->frames == 0)
        return;
    out->frames = f->frames;
    if (f->frames > 1)
        out->mean_period_s = (double)(f->last_release_ns - f->first_release_ns - f->epoch_shift_ns) /
                             1e9 / (double)(f->frames - 1);
    size_t n = f->frames < FED_STATS_FRAMES ? (size_t)f->frames : FED_STATS_FRAMES;
    int64_t *v = malloc(n * sizeof *v);
    if (!v) { /* no percentiles without memory; the maximum needs none */
        for (size_t i = 0; i < n; i++)
            if ((double)f->error_ns[i] / 1e9 > out->max_error_s)
                out->max_error_s = (double)f->error_ns[i] / 1e9;
        return;
    }
    memcpy(v, f->error_ns, n * sizeof *v);
    qsort(v, n, sizeof *v, cmp_i64);
    out->p50_error_s = rank_s(v, n, 0.50);
    out->p99_error_s = rank_s(v, n, 0.99);
    out->max_error_s = (double)v[n - 1] / 1e9;
    free(v);
}

