/*
 * foreign_writer - a participant that is not part of the federation (it
 * publishes no status of its own) writing on every topic of a running
 * exercise, for the foreign-writer test (test_foreign_writer.sh):
 *
 *   foreign_writer --domain N --exercise NAME [--timeout S]
 *
 * It waits (bounded) until the federation runs (a CraftState of craft 1
 * at tick 50 or later), then writes, once each, every case a shared
 * training network can bring, and prints one line per case ("case NAME
 * SAMPLES"):
 *
 *   values     on every data topic, every double of the type set in turn
 *              to NaN, +Inf, 1e308 and -1e308 (the field ranges' table,
 *              fom_ranges.h, enumerates them), at frame ticks ahead of
 *              the federation, craft 1
 *   ticks      craft 77, a negative tick, a tick off the topic's
 *              schedule, a tick of 4.6e18
 *   duplicate  valid-looking samples at the next ticks the federation
 *              will use, so that a reader taking them would change the run
 *   flood      70 samples per topic at ticks far in the future
 *   statuses   a newcomer of another object model as "overland", a
 *              second "recorder" at tick 0, a "pilot" while the scenario
 *              flies, 100 names of role "media", a role the federation
 *              does not have; each left standing, RUNNING, until the end
 *   control    STOP now, FREEZE at a past tick, FREEZE off the command
 *              grid, RESET, and a console request to STOP
 *   malformed  from a participant of its own, a FederationControl whose
 *              command is 99, one whose argument is 100 characters, and a
 *              FederateStatus whose state is 99 (forged.idl's types under
 *              lcac.idl's type names, announced without type information,
 *              as a vendor without XTypes does): every reader's DDS fails
 *              to deserialise them
 *
 * The topics with exclusive ownership (states, overland forces, bag
 * pressure) are written with the standby's profile, the lower strength:
 * DDS then delivers the primary's samples and drops these, which is what
 * ownership promises; a writer of higher strength could take an instance
 * over, and only DDS Security's permissions keep such a writer out.
 *
 * It stops when motion has resigned, on SIGINT or SIGTERM, or after
 * --timeout seconds (default 120).  Exit 0 when it wrote its cases, 1 on
 * a DDS failure or when the federation never ran.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fom.h"
#include "forged.h"
#include "fom_ranges.h"
#include "lcac.h"
#include "qos.h"

#define FW_CRAFT 1
#define FW_RUNNING_TICK 50
#define FW_AHEAD_TICKS 300 /* the value cases' frame ticks, ahead of the newest state */
#define FW_FLOOD 70
#define FW_STATUS_FLOOD 100
#define FW_SAMPLE_MAX 4096 /* bytes: every type of lcac.idl fits */
#define FW_FORGERS 5

typedef struct fw_topic {
    const char *name, *profile;
    const dds_topic_descriptor_t *desc;
    size_t size;
    long long step; /* the schedule of its tick; 0: no tick field */
    dds_entity_t writer;
} fw_topic;

static fw_topic topics[] = {
    {LCAC_TOPIC_CRAFT_STATE, "lcac::forces_owned_standby", &lcac_fom_CraftState_desc,
     sizeof(lcac_fom_CraftState), 5, 0},
    {LCAC_TOPIC_TERRAIN_POINTS, "lcac::points_50hz", &lcac_fom_TerrainPoints_desc,
     sizeof(lcac_fom_TerrainPoints), 3, 0},
    {LCAC_TOPIC_TERRAIN_MEDIA, "lcac::state_30hz", &lcac_fom_TerrainMedia_desc,
     sizeof(lcac_fom_TerrainMedia), 5, 0},
    {LCAC_TOPIC_FAN_FLOW, "lcac::state_30hz", &lcac_fom_FanFlow_desc, sizeof(lcac_fom_FanFlow), 5,
     0},
    {LCAC_TOPIC_BAG_PRESSURE, "lcac::forces_owned_standby", &lcac_fom_BagPressure_desc,
     sizeof(lcac_fom_BagPressure), 5, 0},
    {LCAC_TOPIC_PROPULSION_FORCES, "lcac::state_30hz", &lcac_fom_PropulsionForces_desc,
     sizeof(lcac_fom_PropulsionForces), 5, 0},
    {LCAC_TOPIC_WEIGHT_BALANCE, "lcac::static_data", &lcac_fom_WeightBalance_desc,
     sizeof(lcac_fom_WeightBalance), 1, 0},
    {LCAC_TOPIC_OVERLAND_FORCES, "lcac::forces_owned_standby", &lcac_fom_OverlandForces_desc,
     sizeof(lcac_fom_OverlandForces), 5, 0},
    {LCAC_TOPIC_PILOT_CONTROLS, "lcac::state_30hz", &lcac_fom_PilotControls_desc,
     sizeof(lcac_fom_PilotControls), 5, 0},
    {LCAC_TOPIC_COLLISION_EVENT, "lcac::control", &lcac_fom_CollisionEvent_desc,
     sizeof(lcac_fom_CollisionEvent), 5, 0},
    {LCAC_TOPIC_INITIAL_CONDITIONS, "lcac::static_data", &lcac_fom_InitialConditions_desc,
     sizeof(lcac_fom_InitialConditions), 0, 0},
};
enum { FW_TOPICS = sizeof topics / sizeof topics[0] };

typedef struct fw {
    int domain;
    char exercise[64];
    double timeout_s;
    lcac_qos_library *qos;
    dds_entity_t pp, pub, sub, state_reader, status_reader;
    /* the forged statuses: one participant per claimant, since a refused
     * participant is not heard again, whatever it says next */
    dds_entity_t status_pp[FW_FORGERS], status_writer[FW_FORGERS];
    dds_entity_t control_writer;
    dds_entity_t forged_pp, forged_control, forged_status;
    long long newest; /* the newest CraftState tick of craft 1 seen */
} fw;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static void nap_ms(long ms)
{
    nanosleep(&(struct timespec){ms / 1000, (ms % 1000) * 1000000L}, NULL);
}

/* The craft_id and tick of a sample of t, where its type has them. */
static void set_key(const fw_topic *t, unsigned char *s, int craft, long long tick)
{
    size_t n = 0;
    const lcac_fom_range *r = lcac_fom_ranges(&n);
    for (size_t i = 0; i < n; i++) {
        if (r[i].type != t->desc)
            continue;
        if (strcmp(r[i].field, "craft_id") == 0)
            memcpy(s + r[i].offset, &(int32_t){craft}, sizeof(int32_t));
        else if (strcmp(r[i].field, "tick") == 0)
            memcpy(s + r[i].offset, &tick, sizeof tick);
    }
}

static int write_sample(const fw_topic *t, const void *s)
{
    const dds_return_t rc = dds_write(t->writer, s);
    if (rc < 0)
        fprintf(stderr, "foreign_writer: write %s: %s\n", t->name, dds_strretcode(rc));
    return rc < 0 ? -1 : 1;
}

/* Every double of every data topic to NaN, +Inf, 1e308 and -1e308. */
static long long case_values(fw *w)
{
    static const double bad[] = {NAN, INFINITY, 1e308, -1e308};
    size_t n = 0;
    const lcac_fom_range *r = lcac_fom_ranges(&n);
    long long written = 0, tick = (w->newest + FW_AHEAD_TICKS) / 15 * 15;
    for (int k = 0; k < FW_TOPICS; k++)
        for (size_t i = 0; i < n; i++) {
            if (r[i].type != topics[k].desc || r[i].kind != LCAC_FOM_F64)
                continue;
            for (size_t b = 0; b < sizeof bad / sizeof bad[0]; b++) {
                unsigned char s[FW_SAMPLE_MAX] = {0};
                set_key(&topics[k], s, FW_CRAFT, tick);
                memcpy(s + r[i].offset + (b % r[i].count) * sizeof(double), &bad[b],
                       sizeof(double));
                written += write_sample(&topics[k], s);
            }
        }
    return written;
}

/* Craft 77, a negative tick, a tick off the schedule, a tick of 4.6e18. */
static long long case_ticks(fw *w)
{
    long long written = 0;
    const long long base = (w->newest + FW_AHEAD_TICKS) / 15 * 15;
    for (int k = 0; k < FW_TOPICS; k++) {
        const struct { int craft; long long tick; } cases[] = {
            /* off the schedule: one tick past a frame of a scheduled topic */
            {77, base}, {FW_CRAFT, -base}, {FW_CRAFT, base + (topics[k].step > 1)},
            {FW_CRAFT, 4600000000000000000LL},
        };
        for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
            unsigned char s[FW_SAMPLE_MAX] = {0};
            set_key(&topics[k], s, cases[c].craft, cases[c].tick);
            written += write_sample(&topics[k], s);
        }
    }
    return written;
}

/* Plausible samples at the next ticks the federation reads: a reader that
 * took them would run on values that are not its owner's. */
static long long case_duplicate(fw *w)
{
    long long written = 0;
    for (long long tick = (w->newest + 15) / 15 * 15; tick <= w->newest + 150; tick += 15)
        for (int k = 0; k < FW_TOPICS; k++) {
            unsigned char s[FW_SAMPLE_MAX] = {0};
            set_key(&topics[k], s, FW_CRAFT, tick);
            if (topics[k].desc == &lcac_fom_FanFlow_desc) {
                lcac_fom_FanFlow *f = (lcac_fom_FanFlow *)s;
                f->q_cfs = 30000.0;
                f->dq_dp_cfs_per_psf = -100.0;
                f->p_ref_psf = 100.0;
                f->fan_speed_rpm = 1500.0;
            } else if (topics[k].desc == &lcac_fom_PilotControls_desc) {
                lcac_fom_PilotControls *c = (lcac_fom_PilotControls *)s;
                c->lift_throttle = 0.5;
                c->prop_pitch[0] = c->prop_pitch[1] = 1.0;
            } else if (topics[k].desc == &lcac_fom_PropulsionForces_desc) {
                ((lcac_fom_PropulsionForces *)s)->force_body_lbf[0] = 50000.0;
            }
            written += write_sample(&topics[k], s);
        }
    return written;
}

static long long case_flood(void)
{
    long long written = 0;
    for (int k = 0; k < FW_TOPICS; k++)
        for (long long j = 0; j < FW_FLOOD; j++) {
            unsigned char s[FW_SAMPLE_MAX] = {0};
            set_key(&topics[k], s, FW_CRAFT, 1000000000LL + 15 * j);
            written += write_sample(&topics[k], s);
        }
    return written;
}

static int forge(fw *w, int who, const char *name, const char *role, uint64_t fom_hash,
                 long long tick)
{
    lcac_fom_FederateStatus s;
    memset(&s, 0, sizeof s);
    snprintf(s.federate, sizeof s.federate, "%s", name);
    snprintf(s.role, sizeof s.role, "%s", role);
    s.state = lcac_fom_RUNNING;
    s.tick = tick;
    s.fom_hash = fom_hash;
    s.first_late_tick = -1;
    return dds_write(w->status_writer[who], &s) < 0 ? -1 : 1;
}

static long long case_statuses(fw *w)
{
    const uint64_t ours = lcac_fom_hash();
    long long written = forge(w, 0, "overland-stale", "overland", ours ^ 0x5a5a5a5aULL, w->newest);
    written += forge(w, 1, "recorder2", "recorder", ours, 0);
    written += forge(w, 2, "pilot", "pilot", ours, 0);
    written += forge(w, 3, "visitor", "observer", ours, 0);
    for (int i = FW_STATUS_FLOOD - 1; i >= 0; i--) { /* media-099 first: refused for its role */
        char name[32];
        snprintf(name, sizeof name, "media-%03d", i);
        written += forge(w, 4, name, "media", ours, w->newest);
    }
    return written;
}

static long long case_control(fw *w)
{
    const struct { int32_t serial; lcac_fom_ControlCommand cmd; long long tick; } cases[] = {
        {1000, lcac_fom_STOP, w->newest + 45},          /* stop it */
        {1001, lcac_fom_FREEZE, 45},                    /* a past tick */
        {1002, lcac_fom_FREEZE, (w->newest / 45 + 4) * 45 + 1}, /* off the grid */
        {1003, lcac_fom_RESET, (w->newest / 45 + 4) * 45},
        {-1000, lcac_fom_STOP, -1},                     /* a console's request */
    };
    long long written = 0;
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        lcac_fom_FederationControl c;
        memset(&c, 0, sizeof c);
        c.serial = cases[i].serial;
        c.command = cases[i].cmd;
        c.tick = cases[i].tick;
        written += dds_write(w->control_writer, &c) < 0 ? -1 : 1;
    }
    return written;
}

/* A FederationControl whose command is no ControlCommand, one whose argument
 * is over its bound, and a FederateStatus whose state is no FederateState. */
static long long case_malformed(fw *w)
{
    char argument[101];
    memset(argument, 'x', sizeof argument - 1);
    argument[sizeof argument - 1] = '\0';
    forged_FederationControl bad_command = {2000, 99, (w->newest / 45 + 4) * 45, 0, "save"};
    forged_FederationControl long_argument = {2001, (uint32_t)lcac_fom_SAVE,
                                              (w->newest / 45 + 4) * 45, 0, argument};
    forged_FederateStatus bad_state;
    memset(&bad_state, 0, sizeof bad_state);
    snprintf(bad_state.federate, sizeof bad_state.federate, "malformed");
    snprintf(bad_state.role, sizeof bad_state.role, "media");
    bad_state.state = 99;
    bad_state.fom_hash = lcac_fom_hash();
    long long written = 0;
    written += dds_write(w->forged_control, &bad_command) < 0 ? -1 : 1;
    written += dds_write(w->forged_control, &long_argument) < 0 ? -1 : 1;
    written += dds_write(w->forged_status, &bad_state) < 0 ? -1 : 1;
    return written;
}

/* forged.idl's type d under the name of lcac.idl's type, without the XTypes
 * type information idlc generates, so that readers match it by name. */
static dds_topic_descriptor_t as_lcac_type(const dds_topic_descriptor_t *d,
                                           const dds_topic_descriptor_t *lcac)
{
    const dds_topic_descriptor_t t = {
        d->m_size,  d->m_align, d->m_flagset & ~(uint32_t)DDS_TOPIC_XTYPES_METADATA,
        d->m_nkeys, lcac->m_typename, d->m_keys, d->m_nops, d->m_ops, d->m_meta,
        {NULL, 0},  {NULL, 0},  d->restrict_data_representation};
    return t;
}

/* An entity of kind on topic with the QoS profile's, in the exercise's
 * partition (pub_or_sub is the publisher or subscriber). */
static dds_entity_t endpoint(fw *w, dds_entity_t pp, dds_entity_t pub_or_sub,
                             const dds_topic_descriptor_t *desc, const char *name,
                             const char *profile, enum lcac_qos_entity kind)
{
    char err[256];
    dds_qos_t *tq = lcac_qos_create(w->qos, profile, LCAC_QOS_TOPIC, err, sizeof err);
    dds_qos_t *eq = lcac_qos_create(w->qos, profile, kind, err, sizeof err);
    dds_entity_t t = tq ? dds_create_topic(pp, desc, name, tq, NULL) : -1;
    dds_entity_t e = t < 0 || !eq ? -1
                     : kind == LCAC_QOS_WRITER ? dds_create_writer(pub_or_sub, t, eq, NULL)
                                               : dds_create_reader(pub_or_sub, t, eq, NULL);
    dds_delete_qos(tq);
    dds_delete_qos(eq);
    if (e < 0)
        fprintf(stderr, "foreign_writer: %s (%s): %s\n", name, profile,
                tq && eq ? dds_strretcode(e) : err);
    return e;
}

static dds_entity_t partitioned(dds_entity_t pp, const char *exercise, int publisher)
{
    dds_qos_t *q = dds_create_qos();
    dds_qset_partition1(q, exercise);
    const dds_entity_t e = publisher ? dds_create_publisher(pp, q, NULL)
                                     : dds_create_subscriber(pp, q, NULL);
    dds_delete_qos(q);
    return e;
}

static int open_all(fw *w)
{
    char err[256];
    if (lcac_qos_library_load(lcac_qos_default_path(), &w->qos, err, sizeof err) != 0) {
        fprintf(stderr, "foreign_writer: %s\n", err);
        return -1;
    }
    w->pp = dds_create_participant((dds_domainid_t)w->domain, NULL, NULL);
    if (w->pp < 0)
        return -1;
    w->pub = partitioned(w->pp, w->exercise, 1);
    w->sub = partitioned(w->pp, w->exercise, 0);
    for (int i = 0; i < FW_FORGERS; i++) {
        w->status_pp[i] = dds_create_participant((dds_domainid_t)w->domain, NULL, NULL);
        if (w->status_pp[i] < 0)
            return -1;
        w->status_writer[i] =
            endpoint(w, w->status_pp[i], partitioned(w->status_pp[i], w->exercise, 1),
                     &lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS, "lcac::status",
                     LCAC_QOS_WRITER);
        if (w->status_writer[i] < 0)
            return -1;
    }
    for (int k = 0; k < FW_TOPICS; k++)
        if (topics[k].size > FW_SAMPLE_MAX) { /* the cases' samples live in FW_SAMPLE_MAX bytes */
            fprintf(stderr, "foreign_writer: %s needs %zu bytes\n", topics[k].name, topics[k].size);
            return -1;
        }
    for (int k = 0; k < FW_TOPICS; k++)
        if ((topics[k].writer = endpoint(w, w->pp, w->pub, topics[k].desc, topics[k].name,
                                         topics[k].profile, LCAC_QOS_WRITER)) < 0)
            return -1;
    w->control_writer = endpoint(w, w->pp, w->pub, &lcac_fom_FederationControl_desc,
                                 LCAC_TOPIC_FEDERATION_CONTROL, "lcac::control", LCAC_QOS_WRITER);
    const dds_topic_descriptor_t forged_control =
        as_lcac_type(&forged_FederationControl_desc, &lcac_fom_FederationControl_desc);
    const dds_topic_descriptor_t forged_status =
        as_lcac_type(&forged_FederateStatus_desc, &lcac_fom_FederateStatus_desc);
    if ((w->forged_pp = dds_create_participant((dds_domainid_t)w->domain, NULL, NULL)) < 0)
        return -1;
    const dds_entity_t forged_pub = partitioned(w->forged_pp, w->exercise, 1);
    w->forged_control = endpoint(w, w->forged_pp, forged_pub, &forged_control,
                                 LCAC_TOPIC_FEDERATION_CONTROL, "lcac::control", LCAC_QOS_WRITER);
    w->forged_status = endpoint(w, w->forged_pp, forged_pub, &forged_status,
                                LCAC_TOPIC_FEDERATE_STATUS, "lcac::status", LCAC_QOS_WRITER);
    if (w->forged_control < 0 || w->forged_status < 0)
        return -1;
    w->state_reader = endpoint(w, w->pp, w->sub, &lcac_fom_CraftState_desc,
                               LCAC_TOPIC_CRAFT_STATE, "lcac::forces_owned_primary",
                               LCAC_QOS_READER);
    w->status_reader = endpoint(w, w->pp, w->sub, &lcac_fom_FederateStatus_desc,
                                LCAC_TOPIC_FEDERATE_STATUS, "lcac::status", LCAC_QOS_READER);
    return w->control_writer < 0 || w->state_reader < 0 || w->status_reader < 0
               ? -1
               : 0;
}

/* The newest state of craft 1 (w->newest), and 1 once motion has resigned. */
static int watch(fw *w)
{
    void *ptrs[16] = {NULL};
    dds_sample_info_t infos[16];
    dds_return_t n;
    int motion_gone = 0;
    while ((n = dds_take(w->state_reader, ptrs, infos, 16, 16)) > 0) {
        for (int i = 0; i < n; i++) {
            const lcac_fom_CraftState *s = ptrs[i];
            if (infos[i].valid_data && s->craft_id == FW_CRAFT && s->tick > w->newest)
                w->newest = s->tick;
        }
        dds_return_loan(w->state_reader, ptrs, n);
    }
    while ((n = dds_take(w->status_reader, ptrs, infos, 16, 16)) > 0) {
        for (int i = 0; i < n; i++) {
            const lcac_fom_FederateStatus *s = ptrs[i];
            if (infos[i].valid_data && strcmp(s->federate, "motion") == 0 &&
                s->state == lcac_fom_RESIGNED)
                motion_gone = 1;
        }
        dds_return_loan(w->status_reader, ptrs, n);
    }
    return motion_gone;
}

static int run(fw *w)
{
    const double end = now_s() + w->timeout_s;
    w->newest = -1;
    int gone = 0;
    while (w->newest < FW_RUNNING_TICK && !gone && now_s() < end) {
        gone = watch(w);
        nap_ms(1);
    }
    if (w->newest < FW_RUNNING_TICK) {
        fprintf(stderr, "foreign_writer: the federation never ran (newest state tick %lld)\n",
                w->newest);
        return -1;
    }
    static const char *const names[] = {"values",   "ticks",   "duplicate", "flood",
                                        "statuses", "control", "malformed"};
    long long n[7];
    n[0] = case_values(w); /* in this order: each after the one before */
    n[1] = case_ticks(w);
    n[2] = case_duplicate(w);
    n[3] = case_flood();
    n[4] = case_statuses(w);
    n[5] = case_control(w);
    n[6] = case_malformed(w);
    int rc = 0;
    for (size_t i = 0; i < 7; i++) {
        printf("case %s %lld\n", names[i], n[i]);
        if (n[i] <= 0)
            rc = -1;
    }
    fflush(stdout);
    /* the statuses stay, RUNNING, until the federation has gone */
    while (!gone && now_s() < end) {
        gone = watch(w);
        nap_ms(20);
    }
    return rc;
}

static int parse(int argc, char **argv, fw *w)
{
    static const struct option opts[] = {{"domain", required_argument, NULL, 'd'},
                                          {"exercise", required_argument, NULL, 'e'},
                                          {"timeout", required_argument, NULL, 't'},
                                          {"help", no_argument, NULL, 'h'},
                                          {NULL, 0, NULL, 0}};
    int c;
    while ((c = getopt_long(argc, argv, "", opts, NULL)) != -1) {
        if (c == 'd')
            w->domain = atoi(optarg);
        else if (c == 'e')
            snprintf(w->exercise, sizeof w->exercise, "%s", optarg);
        else if (c == 't')
            w->timeout_s = atof(optarg);
        else {
            printf("usage: foreign_writer --domain N --exercise NAME [--timeout S]\n");
            return c == 'h' ? 1 : -1;
        }
    }
    return w->exercise[0] && w->timeout_s > 0.0 ? 0 : -1;
}

int main(int argc, char **argv)
{
    fw w;
    memset(&w, 0, sizeof w);
    w.timeout_s = 120.0;
    const int p = parse(argc, argv, &w);
    if (p != 0)
        return p > 0 ? 0 : 2;
    const int rc = open_all(&w) == 0 ? run(&w) : -1;
    if (w.pp > 0)
        dds_delete(w.pp);
    if (w.forged_pp > 0)
        dds_delete(w.forged_pp);
    for (int i = 0; i < FW_FORGERS; i++)
        if (w.status_pp[i] > 0)
            dds_delete(w.status_pp[i]);
    lcac_qos_library_free(w.qos);
    return rc == 0 ? 0 : 1;
}
