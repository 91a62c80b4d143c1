/*
 * fed_rejoin.c - a restarted federate's place in the run (fed_rejoin.h).
 */
#include "fed_rejoin.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "fed_input.h"
#include "fom.h"
#include "world.h"

#define REJOIN_POLL_NS 10000000L /* 10 ms between looks at the peers */

/* Take what the control reader holds into the run's pending commands
 * (START repeats dropped), for LCAC_FED_REJOIN_SETTLE_S, polling the peers
 * meanwhile (heartbeat). */
static int take_controls(lcac_fed_run *r, lcac_fed *f, char *err, size_t err_size)
{
    const double until = lcac_fed_monotonic_s() + LCAC_FED_REJOIN_SETTLE_S;
    const long polls = (long)(LCAC_FED_REJOIN_SETTLE_S * 1e9 / REJOIN_POLL_NS) + 1;
    for (long k = 0; k < polls && lcac_fed_monotonic_s() < until; k++) {
        if (lcac_fed_run_take_commands(r) > 0) {
            snprintf(err, err_size, "more than %d commands in the control history",
                     LCAC_FED_RUN_PENDING);
            return -1;
        }
        if (lcac_fed_should_stop(f)) {
            snprintf(err, err_size, "stopped while rejoining");
            return -1;
        }
        char ignored[256];
        (void)lcac_fed_poll_peers(f, ignored, sizeof ignored);
        const struct timespec pause = {0, REJOIN_POLL_NS};
        nanosleep(&pause, NULL);
    }
    return 0;
}

/* The smallest tick any live reader of readers[0..n) needs next, or -1
 * while a role has no live reader in a state that says where it is;
 * who names the reader that needs it. */
static long long smallest_need(const lcac_fed *f, const lcac_fed_rejoin_reader *readers, size_t n,
                               char *who, size_t who_size, char *missing, size_t missing_size)
{
    long long S = -1;
    missing[0] = '\0';
    for (size_t k = 0; k < n; k++) {
        int seen = 0;
        lcac_fed_peer_view p;
        for (size_t i = 0; lcac_fed_peer_at(f, i, &p) == 0; i++) {
            if (!p.alive || strcmp(p.role, readers[k].role) != 0 ||
                (p.state != lcac_fom_READY && p.state != lcac_fom_RUNNING &&
                 p.state != lcac_fom_FROZEN))
                continue;
            /* FROZEN names the tick it stopped before, not the last done */
            const long long done = p.state == lcac_fom_FROZEN ? p.tick - LCAC_FRAME_TICKS : p.tick;
            long long need = readers[k].next_need(done);
            need = need < 0 ? 0 : need;
            if (S < 0 || need < S) {
                S = need;
                snprintf(who, who_size, "'%s' (%s, tick %lld)", p.name, p.role, p.tick);
            }
            seen = 1;
        }
        if (!seen) {
            snprintf(missing, missing_size, "%s", readers[k].role);
            return -1;
        }
    }
    return S;
}

int lcac_fed_rejoin_start(lcac_fed_run *r, lcac_fed *f, long long run_ticks,
                          const lcac_fed_rejoin_reader *readers, size_t n, double timeout_s,
                          lcac_fed_rejoin_place *place, char *err, size_t err_size)
{
    const double t0 = lcac_fed_monotonic_s();
    if (lcac_fed_run_start(r, f, run_ticks, timeout_s, err, err_size) != 0)
        return -1;
    if (take_controls(r, f, err, err_size) != 0)
        return -1;
    char who[128] = "", missing[64] = "";
    long long S = -1;
    const long polls = (long)(timeout_s * 1e9 / REJOIN_POLL_NS) + 1;
    for (long k = 0; k < polls; k++) {
        char perr[256];
        if (lcac_fed_poll_peers(f, perr, sizeof perr) != 0) {
            snprintf(err, err_size, "%s", perr);
            return -1;
        }
        S = smallest_need(f, readers, n, who, sizeof who, missing, sizeof missing);
        if (S >= 0 || lcac_fed_should_stop(f) || lcac_fed_monotonic_s() - t0 > timeout_s)
            break;
        const struct timespec pause = {0, REJOIN_POLL_NS};
        nanosleep(&pause, NULL);
    }
    if (S < 0) {
        snprintf(err, err_size, "rejoin: no live %s federate seen within %.1f s: nothing says "
                 "where the run is", missing, timeout_s);
        return -1;
    }
    lcac_fed_run_replay_past(r, S, &place->fresh, &place->fresh_is_restore);
    if (S < r->origin)
        S = r->origin;
    place->tick = S;
    lcac_fed_log(f, "rejoin: the run is at tick %lld: %s needs this federate's output of tick "
                 "%lld first (run from %lld to %lld)", S, who, S, r->origin, r->end);
    return 0;
}
