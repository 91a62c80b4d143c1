/*
 * rogue - a participant that is not a federate, for the DDS Security tests
 * (tests/deploy/test_security.sh).  It joins a domain and an
 * exercise's partition with whatever configuration CYCLONEDDS_URI gives it
 * (plain, a forged identity from another CA, or a valid one of
 * deploy/security/make-pki.sh), with the federation's own QoS profiles, so
 * nothing but security stands between it and the federation, and either
 *
 *   read   reads a topic and counts the samples and the writers it matched,
 *   write  injects samples on a topic (OverlandForces: forces for craft 1
 *          on every frame tick in turn, owned with strength --strength so
 *          they would outrank the real overland's; PilotControls: fans
 *          off), counting the writes accepted and the readers matched,
 *
 * until --duration seconds pass, SIGTERM/SIGINT arrives or (read)
 * --stop-after samples have arrived, then prints one line the test reads:
 *
 *   result participant=ok|refused endpoint=ok|refused|none refused_at=STEP
 *          samples=N matched=N written=N write_errors=N seconds=S code=RC
 *
 * (one line; STEP is the call that failed: participant, topic, reader,
 * writer, publisher, subscriber, qos or none; matched is the total count of matched writers or
 * readers over the run; code is that call's DDS return code, 0 if none).
 * Before it, "ready" once the endpoint exists, so a test can start the
 * federation after it.  Exit 0 when it ran, 3 when the participant was
 * refused, 4 when the reader or writer was refused, 2 on a usage error,
 * 1 on another failure.
 *
 *   rogue --domain N --exercise NAME --mode read|write --topic state|forces|controls
 *         [--duration S] [--stop-after N] [--strength N] [--qos FILE]
 */
#include <getopt.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <dds/dds.h>

#include "fom.h"
#include "lcac.h"
#include "qos.h"
#include "fed_input.h"

#define ROGUE_CRAFT 1
#define ROGUE_FRAME_TICKS 5
#define ROGUE_TICKS 3000 /* injected ticks cycle over 20 s (hover) */
#define ROGUE_PERIOD_NS 5000000L
#define ROGUE_TAKE 16

/* The stop flag of SIGINT/SIGTERM: the one process-wide thing, on purpose. */
static volatile sig_atomic_t rogue_stop;

static void on_signal(int sig)
{
    (void)sig;
    rogue_stop = 1;
}

typedef struct rogue_topic {
    const char *key, *name;
    const dds_topic_descriptor_t *desc;
    const char *profile; /* the federation's profile for this topic */
    int owned;           /* exclusive ownership: the writer's strength applies */
} rogue_topic;

static const rogue_topic rogue_topics[] = {
    {"state", LCAC_TOPIC_CRAFT_STATE, &lcac_fom_CraftState_desc, "lcac::forces_owned_primary", 1},
    {"forces", LCAC_TOPIC_OVERLAND_FORCES, &lcac_fom_OverlandForces_desc,
     "lcac::forces_owned_primary", 1},
    {"controls", LCAC_TOPIC_PILOT_CONTROLS, &lcac_fom_PilotControls_desc, "lcac::state_30hz", 0},
};

typedef struct rogue_options {
    int domain;
    const char *exercise;
    int write;
    const rogue_topic *topic;
    double duration_s;
    long long stop_after; /* read: stop after this many samples; 0 never */
    int strength;
    const char *qos_path;
} rogue_options;

typedef struct rogue_result {
    const char *participant, *endpoint, *refused_at;
    long long samples, written, write_errors;
    unsigned matched;
    double seconds;
    dds_return_t code;
} rogue_result;

static void usage(FILE *f)
{
    fprintf(f,
            "usage: rogue --domain N --exercise NAME --mode read|write --topic state|forces|controls\n"
            "             [--duration S] [--stop-after N] [--strength N] [--qos FILE]\n"
            "\n"
            "A participant outside the federation, configured by CYCLONEDDS_URI like any\n"
            "other: reads a topic (counting samples and matched writers) or injects samples\n"
            "(counting accepted writes and matched readers) for --duration seconds (default\n"
            "30) or until SIGTERM, then prints 'result participant=... endpoint=... samples=N\n"
            "matched=N written=N write_errors=N seconds=S code=RC'.\n"
            "  --topic state     lcac_CraftState\n"
            "  --topic forces    lcac_OverlandForces (written owned, --strength, default 1000)\n"
            "  --topic controls  lcac_PilotControls\n"
            "  --stop-after N    read: stop once N samples have arrived\n"
            "  --qos FILE        the QoS profiles (default: the federation's)\n"
            "Exit 0 ran, 3 participant refused, 4 reader/writer refused, 2 usage, 1 failure.\n");
}

/* 0 to run, 1 for --help, -1 on a usage error (message printed). */
static int parse_args(int argc, char **argv, rogue_options *o)
{
    static const struct option longopts[] = {
        {"domain", required_argument, NULL, 'd'},   {"exercise", required_argument, NULL, 'e'},
        {"mode", required_argument, NULL, 'm'},     {"topic", required_argument, NULL, 't'},
        {"duration", required_argument, NULL, 'D'}, {"strength", required_argument, NULL, 's'},
        {"qos", required_argument, NULL, 'q'},      {"help", no_argument, NULL, 'h'},
        {"stop-after", required_argument, NULL, 'n'}, {NULL, 0, NULL, 0}};
    *o = (rogue_options){-1, NULL, -1, NULL, 30.0, 0, 1000, lcac_qos_default_path()};
    int ch;
    while ((ch = getopt_long(argc, argv, "h", longopts, NULL)) != -1) {
        char *end = NULL;
        switch (ch) {
        case 'd':
            o->domain = (int)strtol(optarg, &end, 10);
            if (end == optarg || *end || o->domain < 0 || o->domain > 230) {
                fprintf(stderr, "rogue: --domain: an integer 0..230, got '%s'\n", optarg);
                return -1;
            }
            break;
        case 'e': o->exercise = optarg; break;
        case 'm':
            if (strcmp(optarg, "read") != 0 && strcmp(optarg, "write") != 0) {
                fprintf(stderr, "rogue: --mode: read or write, got '%s'\n", optarg);
                return -1;
            }
            o->write = strcmp(optarg, "write") == 0;
            break;
        case 't':
            for (size_t i = 0; i < sizeof rogue_topics / sizeof rogue_topics[0]; i++)
                if (strcmp(optarg, rogue_topics[i].key) == 0)
                    o->topic = &rogue_topics[i];
            if (!o->topic) {
                fprintf(stderr, "rogue: --topic: state, forces or controls, got '%s'\n", optarg);
                return -1;
            }
            break;
        case 'D':
            o->duration_s = strtod(optarg, &end);
            if (end == optarg || *end || !(o->duration_s > 0.0 && o->duration_s <= 600.0)) {
                fprintf(stderr, "rogue: --duration: seconds in (0, 600], got '%s'\n", optarg);
                return -1;
            }
            break;
        case 's':
            o->strength = (int)strtol(optarg, &end, 10);
            if (end == optarg || *end || o->strength < 0) {
                fprintf(stderr, "rogue: --strength: an integer >= 0, got '%s'\n", optarg);
                return -1;
            }
            break;
        case 'n':
            o->stop_after = strtoll(optarg, &end, 10);
            if (end == optarg || *end || o->stop_after < 1) {
                fprintf(stderr, "rogue: --stop-after: a number of samples >= 1, got '%s'\n", optarg);
                return -1;
            }
            break;
        case 'q': o->qos_path = optarg; break;
        case 'h': return 1;
        default: return -1;
        }
    }
    if (optind < argc) {
        fprintf(stderr, "rogue: unexpected argument '%s'\n", argv[optind]);
        return -1;
    }
    if (o->domain < 0 || !o->exercise || !o->exercise[0] || o->write < 0 || !o->topic) {
        fprintf(stderr, "rogue: --domain, --exercise, --mode and --topic are required\n");
        return -1;
    }
    return 0;
}

static void print_result(const rogue_result *r)
{
    printf("result participant=%s endpoint=%s refused_at=%s samples=%lld matched=%u written=%lld "
           "write_errors=%lld seconds=%.2f code=%d\n",
           r->participant, r->endpoint, r->refused_at, r->samples, r->matched, r->written, r->write_errors,
           r->seconds, (int)r->code);
    fflush(stdout);
}

/* The reader or writer on topic in the exercise's partition, with the
 * topic's federation profile (the writer's strength set to o->strength on
 * an owned topic).  The entity, or a negative DDS return code with the
 * failed call on stderr and its step ("topic", "reader", ...) in *step. */
static dds_entity_t make_endpoint(const rogue_options *o, dds_entity_t participant,
                                  const lcac_qos_library *lib, const char **step)
{
    char err[512];
    const rogue_topic *t = o->topic;
    dds_qos_t *tq = lcac_qos_create(lib, t->profile, LCAC_QOS_TOPIC, err, sizeof err);
    dds_qos_t *eq = lcac_qos_create(lib, t->profile, o->write ? LCAC_QOS_WRITER : LCAC_QOS_READER,
                                    err, sizeof err);
    dds_qos_t *pq = dds_create_qos();
    dds_entity_t e = DDS_RETCODE_ERROR;
    if (!tq || !eq || !pq) {
        fprintf(stderr, "rogue: QoS profile %s: %s\n", t->profile, err);
        *step = "qos";
        goto done;
    }
    dds_qset_partition1(pq, o->exercise);
    const dds_entity_t topic = dds_create_topic(participant, t->desc, t->name, tq, NULL);
    if (topic < 0) {
        fprintf(stderr, "rogue: dds_create_topic '%s': %s\n", t->name, dds_strretcode(topic));
        *step = "topic";
        e = topic;
        goto done;
    }
    const dds_entity_t group = o->write ? dds_create_publisher(participant, pq, NULL)
                                        : dds_create_subscriber(participant, pq, NULL);
    if (group < 0) {
        fprintf(stderr, "rogue: publisher/subscriber in '%s': %s\n", o->exercise,
                dds_strretcode(group));
        *step = o->write ? "publisher" : "subscriber";
        e = group;
        goto done;
    }
    if (o->write && t->owned)
        dds_qset_ownership_strength(eq, o->strength);
    e = o->write ? dds_create_writer(group, topic, eq, NULL) : dds_create_reader(group, topic, eq, NULL);
    if (e < 0)
        *step = o->write ? "writer" : "reader";
    if (e < 0)
        fprintf(stderr, "rogue: %s '%s': %s\n", o->write ? "dds_create_writer" : "dds_create_reader",
                t->name, dds_strretcode(e));
done:
    dds_delete_qos(tq);
    dds_delete_qos(eq);
    dds_delete_qos(pq);
    return e;
}

/* Take whatever arrived; count the valid samples. */
static void take_all(dds_entity_t reader, rogue_result *r)
{
    void *ptrs[ROGUE_TAKE] = {NULL};
    dds_sample_info_t infos[ROGUE_TAKE];
    dds_return_t n;
    for (int guard = 0; guard < 1000 && (n = dds_take(reader, ptrs, infos, ROGUE_TAKE, ROGUE_TAKE)) > 0;
         guard++) {
        for (int i = 0; i < n; i++)
            r->samples += infos[i].valid_data;
        dds_return_loan(reader, ptrs, n);
    }
}

/* The k-th injected sample: a frame tick in turn, values a federate's
 * range checks pass (so only security can keep them out) but wrong. */
static dds_return_t inject(dds_entity_t writer, const rogue_topic *t, long long k)
{
    const long long tick = (k * ROGUE_FRAME_TICKS) % ROGUE_TICKS;
    if (t->desc == &lcac_fom_OverlandForces_desc) {
        lcac_fom_OverlandForces f = {.craft_id = ROGUE_CRAFT, .tick = tick,
                                     .force_body_lbf = {2.0e5, 1.0e5, -4.0e6},
                                     .moment_body_ftlbf = {1.0e6, 0.0, 0.0},
                                     .p_cushion_psf = {90.0, 90.0, 90.0}, .p_bag_psf = 130.0};
        return dds_write(writer, &f);
    }
    if (t->desc == &lcac_fom_PilotControls_desc) {
        lcac_fom_PilotControls c = {.craft_id = ROGUE_CRAFT, .tick = tick, .lift_throttle = 0.0,
                                    .prop_pitch = {1.0, -1.0}};
        return dds_write(writer, &c);
    }
    lcac_fom_CraftState s = {.craft_id = ROGUE_CRAFT, .tick = tick, .quat_bn = {1.0, 0.0, 0.0, 0.0}};
    return dds_write(writer, &s);
}

static unsigned matched_count(dds_entity_t e, int write)
{
    if (write) {
        dds_publication_matched_status_t st;
        return dds_get_publication_matched_status(e, &st) == DDS_RETCODE_OK ? st.total_count : 0;
    }
    dds_subscription_matched_status_t st;
    return dds_get_subscription_matched_status(e, &st) == DDS_RETCODE_OK ? st.total_count : 0;
}

static void run(const rogue_options *o, dds_entity_t e, rogue_result *r)
{
    const double t0 = lcac_fed_monotonic_s();
    long long k = 0;
    while (!rogue_stop && lcac_fed_monotonic_s() - t0 < o->duration_s) {
        if (o->write) {
            if (inject(e, o->topic, k++) == DDS_RETCODE_OK)
                r->written++;
            else
                r->write_errors++;
        } else {
            take_all(e, r);
            if (o->stop_after > 0 && r->samples >= o->stop_after)
                break;
        }
        const struct timespec pause = {0, ROGUE_PERIOD_NS};
        nanosleep(&pause, NULL);
    }
    if (!o->write)
        take_all(e, r);
    r->matched = matched_count(e, o->write);
    r->seconds = lcac_fed_monotonic_s() - t0;
}

int main(int argc, char **argv)
{
    rogue_options o;
    const int a = parse_args(argc, argv, &o);
    if (a != 0) {
        if (a > 0)
            usage(stdout);
        else
            fprintf(stderr, "rogue: try 'rogue --help'\n");
        return a > 0 ? 0 : 2;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    char err[512];
    lcac_qos_library *lib = NULL;
    if (lcac_qos_library_load(o.qos_path, &lib, err, sizeof err) != 0) {
        fprintf(stderr, "rogue: %s\n", err);
        return 1;
    }
    rogue_result r = {"ok", "none", "none", 0, 0, 0, 0, 0.0, 0};
    int rc = 0;
    dds_qos_t *q = dds_create_qos();
    dds_qset_entity_name(q, "rogue");
    const dds_entity_t participant = dds_create_participant((dds_domainid_t)o.domain, q, NULL);
    dds_delete_qos(q);
    if (participant < 0) {
        /* Cyclone creates no participant whose credentials fail (no fallback) */
        fprintf(stderr, "rogue: dds_create_participant in domain %d: %s\n", o.domain,
                dds_strretcode(participant));
        r.participant = "refused";
        r.refused_at = "participant";
        r.code = participant;
        rc = 3;
    } else {
        const dds_entity_t e = make_endpoint(&o, participant, lib, &r.refused_at);
        if (e < 0) {
            r.endpoint = "refused";
            r.code = e;
            rc = 4;
        } else {
            r.endpoint = "ok";
            printf("ready\n");
            fflush(stdout);
            run(&o, e, &r);
        }
        dds_delete(participant);
    }
    print_result(&r);
    lcac_qos_library_free(lib);
    return rc;
}
