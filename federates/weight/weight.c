/*
 * weight.c - the weight federate (weight.h).
 *
 * Data flow: the scenario (gross weight, CG shift) -> the mass properties
 * (the paper's weight-and-balance interface: mass, inertia, the cushion's
 * geometric centre from the CG) -> WeightBalance(tick 0), written once on
 * the static_data profile.  Its writer's transient-local history is what a
 * late joiner receives, so the federate lives on after writing: it watches
 * the federation's status and resigns when the federation has gone.
 */
#include "weight.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "fed_world.h"
#include "fed_fom.h"
#include "fom.h"
#include "lcac/weight.h"
#include "fed_input.h"
#include "world.h"

#define WEIGHT_POLL_NS 10000000L  /* 10 ms between polls */
#define WEIGHT_ACK_TIMEOUT_S 5.0

/* The scenario's mass properties.  0, or -1 with err. */
static int mass_of_scenario(const lcac_fed_options *o, lcac_mass_props *mass, char *err,
                            size_t err_size)
{
    lcac_world w;
    const int rc = lcac_fed_world_load(&w, o, err, err_size) == 0
                       ? lcac_scenario_mass(&w.craft, &w.scenario, mass, err, err_size)
                       : -1;
    lcac_world_destroy(&w);
    return rc;
}

/* How many of the peers the runtime admitted are alive now (*seen: how
 * many it has admitted at all).  The launcher is not a peer to wait for:
 * it outlives the federates it started, waiting for them; a participant
 * the runtime refused is no peer at all, so a stale status of one holds
 * nobody. */
static size_t peers_alive(const lcac_fed *f, size_t *seen)
{
    size_t alive_n = 0;
    *seen = 0;
    lcac_fed_peer_view v;
    for (size_t i = 0; lcac_fed_peer_at(f, i, &v) == 0; i++) {
        if (strcmp(v.role, "launcher") == 0)
            continue;
        (*seen)++;
        alive_n += v.alive != 0;
    }
    return alive_n;
}

/* Stay joined until the federation has gone (see weight.h).  0, or -1
 * (err) when the runtime cannot poll its peers. */
static int stay(lcac_fed *f, const lcac_fed_options *o, char *err, size_t err_size)
{
    double alone_since = lcac_fed_monotonic_s();
    for (;;) {
        if (lcac_fed_poll_peers(f, err, err_size) != 0)
            return -1;
        lcac_fom_FederationControl cmd;
        while (lcac_fed_next_control(f, &cmd))
            ;
        if (lcac_fed_should_stop(f)) {
            lcac_fed_log(f, "stop requested");
            return 0;
        }
        size_t ever = 0;
        const size_t alive = peers_alive(f, &ever);
        const double now = lcac_fed_monotonic_s();
        if (alive > 0) {
            alone_since = now;
        } else if (ever > 0) {
            lcac_fed_log(f, "every other federate has left");
            return 0;
        } else if (now - alone_since > o->timeout_s) {
            lcac_fed_log_at(f, LCAC_LOG_WARNING, "no other federate for %.1f s", o->timeout_s);
            return 0;
        }
        struct timespec ts = {0, WEIGHT_POLL_NS};
        nanosleep(&ts, NULL);
    }
}

static int fail(lcac_fed *f, lcac_fom_FederateState st, char *err, size_t err_size,
                const char *what)
{
    if (what)
        snprintf(err, err_size, "%s", what);
    lcac_fed_set_state(f, st, 0);
    lcac_fed_resign(f);
    return -1;
}

int lcac_weight_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    lcac_fed *f = lcac_fed_join(o, err, err_size);
    if (!f)
        return -1;
    lcac_mass_props mass;
    if (mass_of_scenario(o, &mass, err, err_size) != 0) {
        lcac_fed_resign(f);
        return -1;
    }
    const dds_entity_t topic =
        lcac_fed_topic(f, &lcac_fom_WeightBalance_desc, LCAC_TOPIC_WEIGHT_BALANCE);
    const dds_entity_t writer = topic < 0 ? topic : lcac_fed_writer(f, topic, "lcac::static_data");
    if (writer < 0) {
        snprintf(err, err_size, "%s: %s", LCAC_TOPIC_WEIGHT_BALANCE, dds_strretcode(writer));
        lcac_fed_resign(f);
        return -1;
    }
    /* one instance per craft of the set: every craft has the same scenario */
    for (int k = 0; k < (o->craft_count > 0 ? o->craft_count : 1); k++) {
        lcac_fom_WeightBalance wb;
        lcac_fed_mass_to_fom(&mass, o->craft_id + k, 0, &wb);
        const dds_return_t rc = dds_write(writer, &wb);
        if (rc != DDS_RETCODE_OK) {
            snprintf(err, err_size, "writing %s of craft %d: %s", LCAC_TOPIC_WEIGHT_BALANCE,
                     o->craft_id + k, dds_strretcode(rc));
            lcac_fed_resign(f);
            return -1;
        }
    }
    lcac_fed_log(f, "WeightBalance: %.1f lbf, %.3f slug, GC offset %.3f %.3f %.3f ft",
                 mass.gross_weight_lbf, mass.mass_slug, mass.gc_offset_body_ft[0],
                 mass.gc_offset_body_ft[1], mass.gc_offset_body_ft[2]);
    lcac_fed_set_state(f, lcac_fom_READY, 0);
    lcac_fed_set_state(f, lcac_fom_RUNNING, 0);
    if (stay(f, o, err, err_size) != 0)
        return fail(f, lcac_fom_REFUSED, err, err_size, NULL);
    lcac_fed_wait_acked(f, writer, WEIGHT_ACK_TIMEOUT_S);
    lcac_fed_resign(f);
    return 0;
}
