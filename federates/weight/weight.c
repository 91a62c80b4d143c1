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

#include "fed_fom.h"
#include "fom.h"
#include "lcac/weight.h"
#include "load.h"
#include "fed_input.h"

#define WEIGHT_MAX_PEERS 64
#define WEIGHT_POLL_NS 10000000L  /* 10 ms between polls */
#define WEIGHT_ACK_TIMEOUT DDS_SECS(5)

typedef struct weight_peers {
    char name[WEIGHT_MAX_PEERS][sizeof(((lcac_fom_FederateStatus *)0)->federate)];
    int ever_alive[WEIGHT_MAX_PEERS];
    size_t n;
} weight_peers;

/* The scenario's mass properties.  0, or -1 with err. */
static int mass_of_scenario(const lcac_fed_options *o, lcac_mass_props *mass, char *err,
                            size_t err_size)
{
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario sc;
    if (lcac_load_craft(NULL, &craft, err, err_size) != 0 ||
        lcac_load_types(NULL, &types, err, err_size) != 0 ||
        lcac_load_scenario(o->scenario, &types, &sc, err, err_size) != 0)
        return -1;
    int rc = lcac_mass_props_from_weight(&craft, sc.gross_weight_lbf, sc.cg_shift_body_ft, mass);
    if (rc != 0)
        snprintf(err, err_size, "scenario '%s': bad weight %g lbf", sc.name, sc.gross_weight_lbf);
    lcac_scenario_free(&sc);
    return rc;
}

/* Add the names in the status topic (our own reader, read not taken, so
 * the runtime's table is not disturbed) to peers.  The launcher is not a
 * peer to wait for: it outlives the federates it started, waiting for them. */
static void learn_peers(dds_entity_t reader, const char *self, weight_peers *peers)
{
    enum { BATCH = 16 };
    void *ptrs[BATCH] = {NULL};
    dds_sample_info_t infos[BATCH];
    const dds_return_t n = dds_read(reader, ptrs, infos, BATCH, BATCH);
    for (dds_return_t i = 0; i < n; i++) {
        const lcac_fom_FederateStatus *s = ptrs[i];
        if (!infos[i].valid_data || lcac_fed_status_check(s, NULL) != 0 || /* counted by the runtime */
            strcmp(s->federate, self) == 0 ||
            strcmp(s->role, "launcher") == 0)
            continue;
        size_t k = 0;
        while (k < peers->n && strcmp(peers->name[k], s->federate) != 0)
            k++;
        if (k == peers->n && peers->n < WEIGHT_MAX_PEERS)
            snprintf(peers->name[peers->n++], sizeof peers->name[0], "%s", s->federate);
    }
    if (n > 0)
        dds_return_loan(reader, ptrs, n);
}

/* How many known peers are alive now; a name the runtime has not yet
 * filed counts as alive (it is joining). */
static size_t peers_alive(const lcac_fed *f, weight_peers *peers, size_t *ever)
{
    size_t alive_n = 0;
    *ever = 0;
    for (size_t k = 0; k < peers->n; k++) {
        int alive = 0;
        const int st = lcac_fed_peer_state(f, peers->name[k], &alive);
        if (st < 0 || alive) {
            alive_n++;
            if (st >= 0)
                peers->ever_alive[k] = 1;
        }
        *ever += (size_t)peers->ever_alive[k];
    }
    return alive_n;
}

/* Stay joined until the federation has gone (see weight.h).  0, or -1
 * when a peer is refused (err). */
static int stay(lcac_fed *f, const lcac_fed_options *o, dds_entity_t status_reader, char *err,
                size_t err_size)
{
    weight_peers peers;
    memset(&peers, 0, sizeof peers);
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
        learn_peers(status_reader, o->name, &peers);
        size_t ever = 0;
        const size_t alive = peers_alive(f, &peers, &ever);
        const double now = lcac_fed_monotonic_s();
        if (alive > 0) {
            alone_since = now;
        } else if (ever > 0) {
            lcac_fed_log(f, "every other federate has left");
            return 0;
        } else if (now - alone_since > o->timeout_s) {
            lcac_fed_log(f, "no other federate for %.1f s", o->timeout_s);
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
    const dds_entity_t st_topic =
        lcac_fed_topic(f, &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS);
    const dds_entity_t st_reader = st_topic < 0 ? st_topic : lcac_fed_reader(f, st_topic, "lcac::status");
    if (writer < 0 || st_reader < 0) {
        snprintf(err, err_size, "%s: %s", writer < 0 ? LCAC_TOPIC_WEIGHT_BALANCE : "status reader",
                 dds_strretcode(writer < 0 ? writer : st_reader));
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
    if (stay(f, o, st_reader, err, err_size) != 0)
        return fail(f, lcac_fom_REFUSED, err, err_size, NULL);
    const dds_return_t ack = dds_wait_for_acks(writer, WEIGHT_ACK_TIMEOUT);
    if (ack != DDS_RETCODE_OK)
        lcac_fed_log(f, "%s: not every reader acknowledged: %s", LCAC_TOPIC_WEIGHT_BALANCE,
                     dds_strretcode(ack));
    lcac_fed_resign(f);
    return 0;
}
