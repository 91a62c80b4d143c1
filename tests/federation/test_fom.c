/*
 * test_fom.c - the federation object model (idl/lcac.idl) through Cyclone
 * DDS, as another vendor's participant would meet it:
 *
 *  - every topic type makes a round trip through Cyclone's serializer
 *    (reliable keep-all writer to reader, each topic in its own partition)
 *    with every field set to a distinct value, bounded strings at their
 *    limit and the feature sequence full, and comes back field for field;
 *    a sequence over its bound is refused by the writer;
 *  - the key makes instances: two craft ids are two instances, the same
 *    craft id replaces under keep-last 1 (int key and string key);
 *  - writers put XCDR1 on the wire by default (encapsulation CDR_LE/BE,
 *    8-byte aligned long long), and a writer asked for XCDR2 does not;
 *  - lcac_fom_hash() is the 64-bit FNV-1a of the IDL file on disk;
 *  - the registered type names are the IDL's scoped names.
 *
 * Everything runs in domain 92 (ctest restricts Cyclone to loopback), each
 * test in partitions named after the process id, and every wait is bounded
 * (5 s per topic).
 */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <dds/dds.h>
/* ddsi_serdata.h (for the serialized bytes dds_takecdr hands back) pulls
 * in Cyclone's atomics, written with the GNU keyword "asm"; this project
 * compiles strict C11, where only the spelling __asm__ exists. */
#if !defined(asm)
#define asm __asm__
#define LCAC_TEST_DEFINED_ASM 1
#endif
#include <dds/ddsi/ddsi_serdata.h>
#if defined(LCAC_TEST_DEFINED_ASM)
#undef asm
#endif

#include "fom.h"
#include "lcac.h"

/* The object model's text as the build embedded it (fom_text.c). */
extern const char lcac_fom_text[];
extern const size_t lcac_fom_text_len;

#define TEST_DOMAIN 92
#define WAIT_LIMIT DDS_SECS(5)
#define NAME_LIMIT 48 /* the IDL's NAME_LEN: characters, without the NUL */
#define MAX_FEATURES 64

/* The IDL writes array and string bounds as literals, for Fast DDS-Gen,
 * with the constants declared beside them: they must stay equal. */
#define COUNT_OF(type, member) (sizeof(((type *)0)->member) / sizeof(((type *)0)->member[0]))
_Static_assert(COUNT_OF(lcac_fom_TerrainPoints, alt_ft) == lcac_fom_TERRAIN_POINTS &&
               COUNT_OF(lcac_fom_TerrainPoints, point_tick) == lcac_fom_TERRAIN_POINTS,
               "TerrainPoints bounds are TERRAIN_POINTS");
_Static_assert(COUNT_OF(lcac_fom_TerrainMedia, friction_coef) == lcac_fom_SKIRT_SEGMENTS &&
               COUNT_OF(lcac_fom_TerrainMedia, terrain_type) == lcac_fom_SKIRT_SEGMENTS,
               "TerrainMedia bounds are SKIRT_SEGMENTS");
_Static_assert(COUNT_OF(lcac_fom_OverlandForces, terrain_alt_ft) == lcac_fom_GRID_POINTS,
               "OverlandForces.terrain_alt_ft is GRID_POINTS");
_Static_assert(sizeof(((lcac_fom_CollisionEvent *)0)->volume) == lcac_fom_NAME_LEN + 1 &&
               sizeof(((lcac_fom_FederateStatus *)0)->federate) == lcac_fom_NAME_LEN + 1 &&
               sizeof(((lcac_fom_FederateStatus *)0)->role) == lcac_fom_NAME_LEN + 1 &&
               sizeof(((lcac_fom_FederationControl *)0)->argument) == lcac_fom_NAME_LEN + 1,
               "the strings are NAME_LEN");

static dds_entity_t participant;

/* ---- distinct values ------------------------------------------------------ */

/* Every call returns a value no other call in the test returns, with all
 * mantissa bits in use and both signs, so a field copied to the wrong
 * place, truncated to float or 32 bits, or byte-swapped shows. */
typedef struct gen {
    uint64_t k;
} gen;

static double gen_double(gen *g)
{
    const uint64_t k = g->k++;
    const double v = ((double)k + 1.0 / 7.0) * 1021.0;
    return (k & 1) ? -v : v;
}

static int32_t gen_i32(gen *g)
{
    const uint64_t k = g->k++;
    /* an odd multiplier is a bijection mod 2^31: distinct for distinct k */
    const int32_t v = (int32_t)((UINT32_C(0x01000193) * (uint32_t)(k + 1)) & INT32_MAX);
    return (k & 1) ? -v : v;
}

static int64_t gen_i64(gen *g)
{
    const uint64_t k = g->k++;
    const int64_t v = (int64_t)((UINT64_C(0x9E3779B97F4A7C15) * (k + 1)) & (uint64_t)INT64_MAX);
    return (k & 1) ? -v : v;
}

static void gen_doubles(gen *g, double *a, size_t n)
{
    for (size_t i = 0; i < n; i++)
        a[i] = gen_double(g);
}

/* A string of exactly NAME_LIMIT printable characters (its bound). */
static void gen_name(gen *g, char s[NAME_LIMIT + 1])
{
    const uint64_t k = g->k++;
    for (size_t i = 0; i < NAME_LIMIT; i++)
        s[i] = (char)(0x21 + (k * 7 + i * 13) % 94); /* '!' .. '~' */
    s[NAME_LIMIT] = '\0';
}

static gen gen_at(uint64_t start)
{
    return (gen){start};
}

/* ---- one sample of every topic type -------------------------------------- */

static void fill_craft_state(lcac_fom_CraftState *s, gen *g)
{
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_doubles(g, s->pos_ned_ft, 3);
    gen_doubles(g, s->quat_bn, 4);
    gen_doubles(g, s->vel_body_fps, 3);
    gen_doubles(g, s->rate_body_rps, 3);
    gen_doubles(g, s->c_bn, 9);
}

static void fill_CraftState(void *p, gen *g)
{
    fill_craft_state(p, g);
}

static void fill_TerrainPoints(void *p, gen *g)
{
    lcac_fom_TerrainPoints *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_doubles(g, s->alt_ft, 15);
    for (size_t i = 0; i < 15; i++)
        s->point_tick[i] = gen_i64(g);
}

static void fill_FanFlow(void *p, gen *g)
{
    lcac_fom_FanFlow *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    s->q_cfs = gen_double(g);
    s->dq_dp_cfs_per_psf = gen_double(g);
    s->p_ref_psf = gen_double(g);
    s->fan_speed_rpm = gen_double(g);
}

static void fill_BagPressure(void *p, gen *g)
{
    lcac_fom_BagPressure *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    s->p_bag_psf = gen_double(g);
}

static void fill_PropulsionForces(void *p, gen *g)
{
    lcac_fom_PropulsionForces *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_doubles(g, s->force_body_lbf, 3);
    gen_doubles(g, s->moment_body_ftlbf, 3);
    s->rudder_fy_lbf = gen_double(g);
}

static void fill_WeightBalance(void *p, gen *g)
{
    lcac_fom_WeightBalance *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    s->gross_weight_lbf = gen_double(g);
    s->mass_slug = gen_double(g);
    gen_doubles(g, s->inertia_slugft2, 3);
    s->ixz_slugft2 = gen_double(g);
    gen_doubles(g, s->gc_offset_body_ft, 3);
}

static void fill_OverlandForces(void *p, gen *g)
{
    lcac_fom_OverlandForces *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_doubles(g, s->force_body_lbf, 3);
    gen_doubles(g, s->moment_body_ftlbf, 3);
    gen_doubles(g, s->p_cushion_psf, 3);
    s->p_bag_psf = gen_double(g);
    gen_doubles(g, s->terrain_alt_ft, 25);
    s->cushion_fz_lbf = gen_double(g);
    gen_doubles(g, s->jet_force_lbf, 2);
    gen_doubles(g, s->friction_force_lbf, 2);
    s->hull_fz_lbf = gen_double(g);
    gen_doubles(g, s->drag_momentum_lbf, 2);
    gen_doubles(g, s->drag_profile_lbf, 2);
    gen_doubles(g, s->drag_skirt_lbf, 2);
    s->q_fan_cfs = gen_double(g);
    s->q_escape_cfs = gen_double(g);
    s->escape_area_ft2 = gen_double(g);
    s->volume_ft3 = gen_double(g);
    s->water_segments = gen_i32(g);
    s->status = gen_i32(g);
}

static void fill_PilotControls(void *p, gen *g)
{
    lcac_fom_PilotControls *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    s->lift_throttle = gen_double(g);
    gen_doubles(g, s->prop_pitch, 2);
    gen_doubles(g, s->bow_thrust, 2);
    gen_doubles(g, s->bow_azimuth_rad, 2);
    s->rudder_deg = gen_double(g);
}

static void fill_InitialConditions(void *p, gen *g)
{
    lcac_fom_InitialConditions *s = p;
    s->craft_id = gen_i32(g);
    fill_craft_state(&s->state, g);
    gen_doubles(g, s->p_cushion_psf, 3);
    s->p_bag_psf = gen_double(g);
    s->fan_speed_rpm = gen_double(g);
}

/* The three types below hold a sequence or bounded strings: filled here,
 * compared field by field by their check functions. */

static lcac_fom_Feature features_sent[MAX_FEATURES];

static void fill_TerrainMedia(void *p, gen *g)
{
    lcac_fom_TerrainMedia *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_doubles(g, s->friction_coef, 16);
    for (size_t i = 0; i < 16; i++)
        s->terrain_type[i] = gen_i32(g);
    s->water_segments = gen_i32(g);
    s->off_edges = gen_i32(g);
    for (size_t i = 0; i < MAX_FEATURES; i++) {
        lcac_fom_Feature *f = &features_sent[i];
        gen_doubles(g, f->base_ned_ft, 3);
        f->radius_ft = gen_double(g);
        f->height_ft = gen_double(g);
        f->type = gen_i32(g);
    }
    s->features._buffer = features_sent;
    s->features._length = MAX_FEATURES;
    s->features._maximum = MAX_FEATURES;
    s->features._release = false;
    s->features_total = gen_i32(g);
}

static void fill_CollisionEvent(void *p, gen *g)
{
    lcac_fom_CollisionEvent *s = p;
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    gen_name(g, s->volume);
    s->reached = true;
}

static void fill_FederateStatus(void *p, gen *g)
{
    lcac_fom_FederateStatus *s = p;
    gen_name(g, s->federate);
    gen_name(g, s->role);
    s->state = lcac_fom_REFUSED; /* the largest enumerator */
    s->tick = gen_i64(g);
    s->fom_hash = (uint64_t)gen_i64(g) | UINT64_C(0x8000000000000000); /* top bit set */
    s->terrain_hash = (uint64_t)gen_i64(g);
    s->late_inputs = gen_i64(g);
    s->missed_deadlines = gen_i64(g);
    s->rejected_samples = gen_i64(g);
    s->first_late_tick = gen_i64(g);
    s->mean_period_s = gen_double(g);
    s->period_p50_error_s = gen_double(g);
    s->period_p99_error_s = gen_double(g);
    s->period_max_error_s = gen_double(g);
    s->freezes = gen_i64(g);
    s->resets = gen_i64(g);
}

static void fill_FederationControl(void *p, gen *g)
{
    lcac_fom_FederationControl *s = p;
    s->serial = gen_i32(g);
    s->command = lcac_fom_SEEK; /* the largest enumerator */
    s->tick = gen_i64(g);
    s->wall_time_ns = gen_i64(g);
    gen_name(g, s->argument);
}

/* Every field distinct; the marking at its bound of 11 characters. */
static void fill_EntityState(void *p, gen *g)
{
    lcac_fom_EntityState *s = p;
    int32_t *const ids[] = {&s->site_id,          &s->application_id, &s->entity_number,
                            &s->force_id,         &s->entity_kind,    &s->entity_domain,
                            &s->entity_country,   &s->entity_category, &s->entity_subcategory,
                            &s->entity_specific,  &s->entity_extra,   &s->dead_reckoning_algorithm,
                            &s->appearance};
    s->craft_id = gen_i32(g);
    s->tick = gen_i64(g);
    s->time_s = gen_double(g);
    for (size_t i = 0; i < sizeof ids / sizeof ids[0]; i++)
        *ids[i] = gen_i32(g);
    for (size_t i = 0; i < sizeof s->marking - 1; i++)
        s->marking[i] = (char)('A' + (g->k + i) % 26);
    s->marking[sizeof s->marking - 1] = '\0';
    gen_doubles(g, s->position_ecef_m, 3);
    s->latitude_deg = gen_double(g);
    s->longitude_deg = gen_double(g);
    s->height_m = gen_double(g);
    gen_doubles(g, s->orientation_ecef_rad, 3);
    gen_doubles(g, s->orientation_ned_rad, 3);
    gen_doubles(g, s->velocity_ecef_mps, 3);
    gen_doubles(g, s->velocity_ned_mps, 3);
    gen_doubles(g, s->acceleration_ecef_mps2, 3);
    gen_doubles(g, s->angular_velocity_body_rps, 3);
    s->on_cushion = true;
}

static void assert_name_equal(const char *want, const char *got, const char *what)
{
    if (strlen(got) != NAME_LIMIT || strcmp(want, got) != 0)
        fail_msg("%s: sent \"%s\", received \"%s\" (%zu characters)", what, want, got, strlen(got));
}

static void check_TerrainMedia(const void *pw, const void *pg)
{
    const lcac_fom_TerrainMedia *w = pw, *g = pg;
    assert_int_equal(g->craft_id, w->craft_id);
    assert_true(g->tick == w->tick);
    assert_memory_equal(g->friction_coef, w->friction_coef, sizeof w->friction_coef);
    assert_memory_equal(g->terrain_type, w->terrain_type, sizeof w->terrain_type);
    assert_int_equal(g->water_segments, w->water_segments);
    assert_int_equal(g->off_edges, w->off_edges);
    assert_int_equal(g->features._length, MAX_FEATURES);
    assert_non_null(g->features._buffer);
    for (size_t i = 0; i < MAX_FEATURES; i++) {
        const lcac_fom_Feature *a = &w->features._buffer[i], *b = &g->features._buffer[i];
        assert_memory_equal(b->base_ned_ft, a->base_ned_ft, sizeof a->base_ned_ft);
        assert_true(b->radius_ft == a->radius_ft);
        assert_true(b->height_ft == a->height_ft);
        assert_int_equal(b->type, a->type);
    }
    assert_int_equal(g->features_total, w->features_total);
}

static void check_CollisionEvent(const void *pw, const void *pg)
{
    const lcac_fom_CollisionEvent *w = pw, *g = pg;
    assert_int_equal(g->craft_id, w->craft_id);
    assert_true(g->tick == w->tick);
    assert_name_equal(w->volume, g->volume, "CollisionEvent.volume");
    assert_true(g->reached == w->reached);
}

static void check_FederateStatus(const void *pw, const void *pg)
{
    const lcac_fom_FederateStatus *w = pw, *g = pg;
    assert_name_equal(w->federate, g->federate, "FederateStatus.federate");
    assert_name_equal(w->role, g->role, "FederateStatus.role");
    assert_int_equal(g->state, w->state);
    assert_int_equal((int)g->state, 5); /* @value(5) REFUSED */
    assert_true(g->tick == w->tick);
    assert_true(g->fom_hash == w->fom_hash);
    assert_true(g->terrain_hash == w->terrain_hash);
    assert_true(g->late_inputs == w->late_inputs);
    assert_true(g->missed_deadlines == w->missed_deadlines);
    assert_true(g->rejected_samples == w->rejected_samples);
    assert_true(g->first_late_tick == w->first_late_tick);
    assert_memory_equal(&g->mean_period_s, &w->mean_period_s, sizeof w->mean_period_s);
    assert_memory_equal(&g->period_p50_error_s, &w->period_p50_error_s, sizeof(double));
    assert_memory_equal(&g->period_p99_error_s, &w->period_p99_error_s, sizeof(double));
    assert_memory_equal(&g->period_max_error_s, &w->period_max_error_s, sizeof(double));
    assert_true(g->freezes == w->freezes);
    assert_true(g->resets == w->resets);
}

static void check_FederationControl(const void *pw, const void *pg)
{
    const lcac_fom_FederationControl *w = pw, *g = pg;
    assert_int_equal(g->serial, w->serial);
    assert_int_equal(g->command, w->command);
    assert_int_equal((int)g->command, 8); /* @value(8) SEEK, the largest */
    assert_true(g->tick == w->tick);
    assert_true(g->wall_time_ns == w->wall_time_ns);
    assert_name_equal(w->argument, g->argument, "FederationControl.argument");
}

/* Field for field: the struct's padding and the marking's NUL are no one's. */
static void check_EntityState(const void *pw, const void *pg)
{
    const lcac_fom_EntityState *w = pw, *g = pg;
#define SAME(f) assert_memory_equal(&g->f, &w->f, sizeof w->f)
    SAME(craft_id);
    SAME(tick);
    SAME(time_s);
    SAME(site_id);
    SAME(application_id);
    SAME(entity_number);
    SAME(force_id);
    SAME(entity_kind);
    SAME(entity_domain);
    SAME(entity_country);
    SAME(entity_category);
    SAME(entity_subcategory);
    SAME(entity_specific);
    SAME(entity_extra);
    SAME(position_ecef_m);
    SAME(latitude_deg);
    SAME(longitude_deg);
    SAME(height_m);
    SAME(orientation_ecef_rad);
    SAME(orientation_ned_rad);
    SAME(velocity_ecef_mps);
    SAME(velocity_ned_mps);
    SAME(acceleration_ecef_mps2);
    SAME(angular_velocity_body_rps);
    SAME(dead_reckoning_algorithm);
    SAME(appearance);
#undef SAME
    assert_string_equal(g->marking, w->marking);
    assert_int_equal(strlen(g->marking), 11);
    assert_true(g->on_cushion == w->on_cushion);
}

/* One topic of the object model: its DDS name (fom.h), descriptor, the
 * IDL's scoped type name, and how to fill and compare a sample (NULL
 * check: a plain struct, compared byte for byte). */
typedef struct topic_case {
    const char *topic;
    const dds_topic_descriptor_t *desc;
    const char *type_name;
    size_t size;
    void (*fill)(void *sample, gen *g);
    void (*check)(const void *sent, const void *received);
} topic_case;

#define PLAIN(T, NAME) {NAME, &lcac_fom_##T##_desc, "lcac::fom::" #T, sizeof(lcac_fom_##T), fill_##T, NULL}
#define CHECKED(T, NAME) {NAME, &lcac_fom_##T##_desc, "lcac::fom::" #T, sizeof(lcac_fom_##T), fill_##T, check_##T}

static const topic_case topic_cases[] = {
    PLAIN(CraftState, LCAC_TOPIC_CRAFT_STATE),
    PLAIN(TerrainPoints, LCAC_TOPIC_TERRAIN_POINTS),
    CHECKED(TerrainMedia, LCAC_TOPIC_TERRAIN_MEDIA),
    PLAIN(FanFlow, LCAC_TOPIC_FAN_FLOW),
    PLAIN(BagPressure, LCAC_TOPIC_BAG_PRESSURE),
    PLAIN(PropulsionForces, LCAC_TOPIC_PROPULSION_FORCES),
    PLAIN(WeightBalance, LCAC_TOPIC_WEIGHT_BALANCE),
    PLAIN(OverlandForces, LCAC_TOPIC_OVERLAND_FORCES),
    PLAIN(PilotControls, LCAC_TOPIC_PILOT_CONTROLS),
    CHECKED(CollisionEvent, LCAC_TOPIC_COLLISION_EVENT),
    PLAIN(InitialConditions, LCAC_TOPIC_INITIAL_CONDITIONS),
    CHECKED(FederateStatus, LCAC_TOPIC_FEDERATE_STATUS),
    CHECKED(FederationControl, LCAC_TOPIC_FEDERATION_CONTROL),
    CHECKED(EntityState, LCAC_TOPIC_ENTITY_STATE),
};
#define N_TOPIC_CASES (sizeof topic_cases / sizeof topic_cases[0])

/* ---- DDS plumbing ---------------------------------------------------------- */

/* A topic with one writer and one reader in their own partition. */
typedef struct endpoints {
    dds_entity_t topic, publisher, subscriber, writer, reader;
} endpoints;

/* Reliable, history keep-all (depth <= 0) or keep-last depth; the writer's
 * data representation left to Cyclone unless representation >= 0. */
static endpoints endpoints_open(const dds_topic_descriptor_t *desc, const char *topic_name,
                                const char *partition_tag, int32_t depth, int representation)
{
    endpoints e;
    char partition[128];
    snprintf(partition, sizeof partition, "lcac_test_fom_%ld_%s", (long)getpid(), partition_tag);

    e.topic = dds_create_topic(participant, desc, topic_name, NULL, NULL);
    assert_true(e.topic > 0);
    dds_qos_t *gq = dds_create_qos();
    dds_qset_partition1(gq, partition);
    e.publisher = dds_create_publisher(participant, gq, NULL);
    e.subscriber = dds_create_subscriber(participant, gq, NULL);
    dds_delete_qos(gq);
    assert_true(e.publisher > 0);
    assert_true(e.subscriber > 0);

    dds_qos_t *q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    if (depth <= 0)
        dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
    else
        dds_qset_history(q, DDS_HISTORY_KEEP_LAST, depth);
    e.reader = dds_create_reader(e.subscriber, e.topic, q, NULL);
    if (representation >= 0) {
        const dds_data_representation_id_t id = (dds_data_representation_id_t)representation;
        dds_qset_data_representation(q, 1, &id);
    }
    e.writer = dds_create_writer(e.publisher, e.topic, q, NULL);
    dds_delete_qos(q);
    assert_true(e.reader > 0);
    assert_true(e.writer > 0);

    /* matched: bounded wait, polling */
    const dds_time_t until = dds_time() + WAIT_LIMIT;
    dds_publication_matched_status_t st = {0};
    while (dds_get_publication_matched_status(e.writer, &st) == DDS_RETCODE_OK && st.current_count < 1 &&
           dds_time() < until)
        dds_sleepfor(DDS_MSECS(10));
    if (st.current_count < 1)
        fail_msg("%s: writer and reader did not match within 5 s", topic_name);
    return e;
}

static void endpoints_close(endpoints *e)
{
    assert_int_equal(dds_delete(e->writer), DDS_RETCODE_OK);
    assert_int_equal(dds_delete(e->reader), DDS_RETCODE_OK);
    assert_int_equal(dds_delete(e->publisher), DDS_RETCODE_OK);
    assert_int_equal(dds_delete(e->subscriber), DDS_RETCODE_OK);
    assert_int_equal(dds_delete(e->topic), DDS_RETCODE_OK);
}

/* Take one valid sample into the caller's zeroed buffer, waiting at most
 * WAIT_LIMIT on a read condition.  1 taken, 0 timed out. */
static int take_one(dds_entity_t reader, void *sample)
{
    const dds_entity_t ws = dds_create_waitset(participant);
    const dds_entity_t rc = dds_create_readcondition(reader, DDS_ANY_STATE);
    assert_true(ws > 0);
    assert_true(rc > 0);
    assert_int_equal(dds_waitset_attach(ws, rc, 0), DDS_RETCODE_OK);
    const dds_time_t until = dds_time() + WAIT_LIMIT;
    int got = 0;
    while (!got) {
        void *buf[1] = {sample};
        dds_sample_info_t info;
        const dds_return_t n = dds_take(reader, buf, &info, 1, 1);
        assert_true(n >= 0);
        if (n == 1 && info.valid_data) {
            got = 1;
            break;
        }
        const dds_time_t now = dds_time();
        if (now >= until)
            break;
        (void)dds_waitset_wait_until(ws, NULL, 0, until);
    }
    assert_int_equal(dds_delete(rc), DDS_RETCODE_OK);
    assert_int_equal(dds_delete(ws), DDS_RETCODE_OK);
    return got;
}

static void assert_type_name(dds_entity_t topic, const char *want)
{
    char name[128];
    /* returns the name's length, like snprintf */
    assert_int_equal(dds_get_type_name(topic, name, sizeof name), (int)strlen(want));
    assert_string_equal(name, want);
}

/* ---- (a) every topic type, field for field -------------------------------- */

static void round_trip(const topic_case *c, uint64_t seed)
{
    endpoints e = endpoints_open(c->desc, c->topic, c->topic, 0, -1);
    assert_type_name(e.topic, c->type_name);

    void *sent = calloc(1, c->size), *received = calloc(1, c->size);
    assert_non_null(sent);
    assert_non_null(received);
    gen g = gen_at(seed);
    c->fill(sent, &g);
    assert_int_equal(dds_write(e.writer, sent), DDS_RETCODE_OK);
    if (!take_one(e.reader, received))
        fail_msg("%s: no sample within 5 s", c->topic);
    if (c->check)
        c->check(sent, received);
    else if (memcmp(sent, received, c->size) != 0)
        fail_msg("%s: the sample read differs from the one written", c->topic);

    /* frees what the reader allocated (the feature sequence); the plain
     * types own nothing */
    dds_sample_free(received, c->desc, DDS_FREE_CONTENTS);
    free(received);
    free(sent);
    endpoints_close(&e);
}

static void every_topic_round_trips_field_for_field(void **state)
{
    (void)state;
    for (size_t i = 0; i < N_TOPIC_CASES; i++)
        round_trip(&topic_cases[i], 1000 * (i + 1));
}

/* The sequence bound is in the descriptor: 65 features are refused. */
static void a_sequence_over_its_bound_is_refused(void **state)
{
    (void)state;
    endpoints e = endpoints_open(&lcac_fom_TerrainMedia_desc, LCAC_TOPIC_TERRAIN_MEDIA, "bound", 0, -1);
    static lcac_fom_Feature many[MAX_FEATURES + 1];
    lcac_fom_TerrainMedia m;
    memset(&m, 0, sizeof m);
    m.craft_id = 1;
    m.features._buffer = many;
    m.features._maximum = MAX_FEATURES + 1;
    m.features._length = MAX_FEATURES + 1;
    assert_int_equal(dds_write(e.writer, &m), DDS_RETCODE_BAD_PARAMETER);
    m.features._length = MAX_FEATURES;
    assert_int_equal(dds_write(e.writer, &m), DDS_RETCODE_OK);
    endpoints_close(&e);
}

/* ---- (b) keys and instances ------------------------------------------------ */

/* Read (without taking) until pred holds over what the reader has, at most
 * WAIT_LIMIT; then take everything.  Returns the number taken. */
typedef int (*samples_pred)(void *const *samples, const dds_sample_info_t *infos, int n);

static int wait_and_take_all(dds_entity_t reader, samples_pred pred, void **samples, dds_sample_info_t *infos,
                             int max)
{
    const dds_time_t until = dds_time() + WAIT_LIMIT;
    for (;;) {
        for (int i = 0; i < max; i++)
            samples[i] = NULL;
        const dds_return_t n = dds_read(reader, samples, infos, (size_t)max, (uint32_t)max);
        assert_true(n >= 0);
        const int ok = pred(samples, infos, n);
        if (n > 0)
            assert_int_equal(dds_return_loan(reader, samples, n), DDS_RETCODE_OK);
        if (ok || dds_time() >= until)
            break;
        dds_sleepfor(DDS_MSECS(10));
    }
    for (int i = 0; i < max; i++)
        samples[i] = NULL;
    const dds_return_t n = dds_take(reader, samples, infos, (size_t)max, (uint32_t)max);
    assert_true(n >= 0);
    return n;
}

static int craft_1_updated(void *const *s, const dds_sample_info_t *info, int n)
{
    int have1 = 0, have2 = 0;
    for (int i = 0; i < n; i++) {
        const lcac_fom_CraftState *c = s[i];
        if (!info[i].valid_data)
            continue;
        have1 |= c->craft_id == 1 && c->tick == 10;
        have2 |= c->craft_id == 2;
    }
    return have1 && have2;
}

static void craft_ids_are_instances_and_keep_last_replaces(void **state)
{
    (void)state;
    endpoints e = endpoints_open(&lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE, "instances", 1, -1);
    lcac_fom_CraftState a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    a.craft_id = 1;
    a.tick = 5;
    b.craft_id = 2;
    b.tick = 5;
    assert_int_equal(dds_write(e.writer, &a), DDS_RETCODE_OK);
    assert_int_equal(dds_write(e.writer, &b), DDS_RETCODE_OK);
    a.tick = 10; /* same craft: replaces craft 1's sample */
    a.pos_ned_ft[0] = 41.0;
    assert_int_equal(dds_write(e.writer, &a), DDS_RETCODE_OK);

    const dds_instance_handle_t wa = dds_lookup_instance(e.writer, &a);
    const dds_instance_handle_t wb = dds_lookup_instance(e.writer, &b);
    assert_true(wa != DDS_HANDLE_NIL);
    assert_true(wb != DDS_HANDLE_NIL);
    assert_true(wa != wb);

    void *s[4];
    dds_sample_info_t info[4];
    const int n = wait_and_take_all(e.reader, craft_1_updated, s, info, 4);
    const dds_instance_handle_t ra = dds_lookup_instance(e.reader, &a);
    const dds_instance_handle_t rb = dds_lookup_instance(e.reader, &b);
    assert_true(ra != DDS_HANDLE_NIL);
    assert_true(rb != DDS_HANDLE_NIL);
    assert_true(ra != rb);
    assert_int_equal(n, 2); /* keep-last 1: one sample per instance */
    for (int i = 0; i < n; i++) {
        const lcac_fom_CraftState *c = s[i];
        assert_true(info[i].valid_data);
        if (c->craft_id == 1) {
            assert_true(info[i].instance_handle == ra);
            assert_true(c->tick == 10);
            assert_true(c->pos_ned_ft[0] == 41.0);
        } else {
            assert_int_equal(c->craft_id, 2);
            assert_true(info[i].instance_handle == rb);
            assert_true(c->tick == 5);
        }
    }
    assert_int_equal(dds_return_loan(e.reader, s, n), DDS_RETCODE_OK);
    endpoints_close(&e);
}

static int overland_updated(void *const *s, const dds_sample_info_t *info, int n)
{
    int have1 = 0, have2 = 0;
    for (int i = 0; i < n; i++) {
        const lcac_fom_FederateStatus *f = s[i];
        if (!info[i].valid_data)
            continue;
        have1 |= strcmp(f->federate, "overland") == 0 && f->state == lcac_fom_RUNNING;
        have2 |= strcmp(f->federate, "overland-standby") == 0;
    }
    return have1 && have2;
}

/* The status topic's key is a bounded string (the federate's name). */
static void federate_names_are_instances(void **state)
{
    (void)state;
    endpoints e = endpoints_open(&lcac_fom_FederateStatus_desc, LCAC_TOPIC_FEDERATE_STATUS, "status", 1, -1);
    lcac_fom_FederateStatus a, b;
    memset(&a, 0, sizeof a);
    memset(&b, 0, sizeof b);
    strcpy(a.federate, "overland");
    strcpy(a.role, "overland");
    strcpy(b.federate, "overland-standby");
    strcpy(b.role, "overland");
    a.state = b.state = lcac_fom_READY;
    assert_int_equal(dds_write(e.writer, &a), DDS_RETCODE_OK);
    assert_int_equal(dds_write(e.writer, &b), DDS_RETCODE_OK);
    a.state = lcac_fom_RUNNING;
    assert_int_equal(dds_write(e.writer, &a), DDS_RETCODE_OK);

    void *s[4];
    dds_sample_info_t info[4];
    const int n = wait_and_take_all(e.reader, overland_updated, s, info, 4);
    assert_int_equal(n, 2);
    const dds_instance_handle_t ra = dds_lookup_instance(e.reader, &a);
    const dds_instance_handle_t rb = dds_lookup_instance(e.reader, &b);
    assert_true(ra != DDS_HANDLE_NIL && rb != DDS_HANDLE_NIL && ra != rb);
    for (int i = 0; i < n; i++) {
        const lcac_fom_FederateStatus *f = s[i];
        if (strcmp(f->federate, "overland") == 0) {
            assert_true(info[i].instance_handle == ra);
            assert_int_equal(f->state, lcac_fom_RUNNING);
        } else {
            assert_string_equal(f->federate, "overland-standby");
            assert_true(info[i].instance_handle == rb);
        }
    }
    assert_int_equal(dds_return_loan(e.reader, s, n), DDS_RETCODE_OK);
    endpoints_close(&e);
}

/* ---- the wire: XCDR1 by default -------------------------------------------- */

/* CraftState in XCDR1: the 4-byte encapsulation header, craft_id, 4 bytes
 * of padding (long long aligned to 8), tick, 22 doubles. XCDR2 aligns
 * 8-byte values to 4 and has no padding here. */
#define CRAFT_STATE_XCDR1_BYTES (4 + 4 + 4 + 8 + 22 * 8)
#define CRAFT_STATE_XCDR2_BYTES (4 + 4 + 8 + 22 * 8)

static int host_is_little_endian(void)
{
    const uint16_t one = 1;
    unsigned char b[2];
    memcpy(b, &one, sizeof b);
    return b[0] == 1;
}

/* Write one CraftState and return the serialized bytes' size, with the
 * encapsulation header's two identifier bytes in hdr. */
static size_t craft_state_on_the_wire(int representation, const char *tag, unsigned char hdr[2])
{
    endpoints e = endpoints_open(&lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE, tag, 0, representation);
    if (representation < 0) {
        /* left to Cyclone: the writer offers XCDR1 first (and uses it) */
        dds_qos_t *q = dds_create_qos();
        assert_int_equal(dds_get_qos(e.writer, q), DDS_RETCODE_OK);
        uint32_t n = 0;
        dds_data_representation_id_t *ids = NULL;
        assert_true(dds_qget_data_representation(q, &n, &ids));
        assert_true(n >= 1);
        assert_int_equal(ids[0], DDS_DATA_REPRESENTATION_XCDR1);
        dds_free(ids);
        dds_delete_qos(q);
    }
    lcac_fom_CraftState s;
    memset(&s, 0, sizeof s);
    s.craft_id = 7;
    s.tick = 0x1122334455667788;
    s.c_bn[8] = 1.0;
    assert_int_equal(dds_write(e.writer, &s), DDS_RETCODE_OK);

    struct ddsi_serdata *sd = NULL;
    dds_sample_info_t info;
    dds_return_t n = 0;
    const dds_time_t until = dds_time() + WAIT_LIMIT;
    while ((n = dds_takecdr(e.reader, &sd, 1, &info, DDS_ANY_STATE)) == 0 && dds_time() < until)
        dds_sleepfor(DDS_MSECS(10));
    assert_int_equal(n, 1);
    const size_t size = ddsi_serdata_size(sd);
    assert_true(size >= 4);
    ddsi_serdata_to_ser(sd, 0, 2, hdr);
    ddsi_serdata_unref(sd);
    endpoints_close(&e);
    return size;
}

static void writers_put_xcdr1_on_the_wire(void **state)
{
    (void)state;
    const unsigned char endian = host_is_little_endian() ? 1 : 0;
    unsigned char hdr[2];
    /* Cyclone's default: CDR_LE 00 01 (CDR_BE 00 00), 8-byte alignment */
    assert_int_equal(craft_state_on_the_wire(-1, "wire_default", hdr), CRAFT_STATE_XCDR1_BYTES);
    assert_int_equal(hdr[0], 0x00);
    assert_int_equal(hdr[1], 0x00 | endian);
    /* asked for explicitly: the same bytes */
    assert_int_equal(craft_state_on_the_wire(DDS_DATA_REPRESENTATION_XCDR1, "wire_xcdr1", hdr),
                     CRAFT_STATE_XCDR1_BYTES);
    assert_int_equal(hdr[1], 0x00 | endian);
    /* XCDR2 is another layout: PLAIN_CDR2_LE 00 07 (BE 00 06), 4 bytes shorter */
    assert_int_equal(craft_state_on_the_wire(DDS_DATA_REPRESENTATION_XCDR2, "wire_xcdr2", hdr),
                     CRAFT_STATE_XCDR2_BYTES);
    assert_int_equal(hdr[0], 0x00);
    assert_int_equal(hdr[1], 0x06 | endian);
}

/* ---- (c) the object model's hash ------------------------------------------ */

static uint64_t fnv1a64(const unsigned char *p, size_t n)
{
    uint64_t h = UINT64_C(0xcbf29ce484222325);
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= UINT64_C(0x100000001b3);
    }
    return h;
}

/* idl/lcac.idl, found from this source file's own path. */
static unsigned char *read_idl(size_t *len)
{
    const char *self = __FILE__;
    const char *slash = strrchr(self, '/');
    if (slash == NULL)
        fail_msg("cannot locate idl/lcac.idl: __FILE__ (%s) has no directory", self);
    char path[4096];
    snprintf(path, sizeof path, "%.*s/../../idl/lcac.idl", (int)(slash - self), self);
    FILE *f = fopen(path, "rb");
    if (f == NULL)
        fail_msg("cannot open %s", path);
    size_t cap = 1 << 16, n = 0;
    unsigned char *buf = malloc(cap);
    assert_non_null(buf);
    size_t got;
    while ((got = fread(buf + n, 1, cap - n, f)) > 0) {
        n += got;
        if (n == cap) {
            cap *= 2;
            buf = realloc(buf, cap);
            assert_non_null(buf);
        }
    }
    assert_int_equal(ferror(f), 0);
    fclose(f);
    *len = n;
    return buf;
}

static void fom_hash_is_fnv1a_of_the_idl_file(void **state)
{
    (void)state;
    /* the test's own FNV-1a against the published test vectors */
    assert_true(fnv1a64((const unsigned char *)"", 0) == UINT64_C(0xcbf29ce484222325));
    assert_true(fnv1a64((const unsigned char *)"a", 1) == UINT64_C(0xaf63dc4c8601ec8c));
    assert_true(fnv1a64((const unsigned char *)"foobar", 6) == UINT64_C(0x85944171f73967e8));

    size_t len = 0;
    unsigned char *idl = read_idl(&len);
    assert_true(len > 1000);
    /* the build embedded the file byte for byte */
    assert_int_equal(lcac_fom_text_len, len);
    assert_memory_equal(lcac_fom_text, idl, len);

    const uint64_t h = lcac_fom_hash();
    assert_true(h != 0);
    assert_true(h == fnv1a64(idl, len));
    assert_true(h == lcac_fom_hash()); /* a pure function of the text */

    /* one byte changed anywhere (first, middle, last): another hash */
    const size_t where[] = {0, len / 2, len - 1};
    for (size_t i = 0; i < sizeof where / sizeof where[0]; i++) {
        unsigned char *copy = malloc(len);
        assert_non_null(copy);
        memcpy(copy, idl, len);
        copy[where[i]] ^= 0x01;
        assert_true(fnv1a64(copy, len) != h);
        free(copy);
    }
    free(idl);
}

/* ---- (d) type names ------------------------------------------------------- */

static void craft_state_type_name_is_the_scoped_idl_name(void **state)
{
    (void)state;
    const dds_entity_t tp =
        dds_create_topic(participant, &lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE, NULL, NULL);
    assert_true(tp > 0);
    assert_type_name(tp, "lcac::fom::CraftState");
    char name[128];
    assert_int_equal(dds_get_name(tp, name, sizeof name), (int)strlen(LCAC_TOPIC_CRAFT_STATE));
    assert_string_equal(name, LCAC_TOPIC_CRAFT_STATE);
    assert_int_equal(dds_delete(tp), DDS_RETCODE_OK);
}

/* ---- main ------------------------------------------------------------------ */

static int participant_up(void **state)
{
    (void)state;
    participant = dds_create_participant(TEST_DOMAIN, NULL, NULL);
    if (participant <= 0) {
        fprintf(stderr, "test_fom: dds_create_participant(%d): %s\n", TEST_DOMAIN,
                dds_strretcode(participant));
        return -1;
    }
    return 0;
}

static int participant_down(void **state)
{
    (void)state;
    return dds_delete(participant) == DDS_RETCODE_OK ? 0 : -1;
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_topic_round_trips_field_for_field),
        cmocka_unit_test(a_sequence_over_its_bound_is_refused),
        cmocka_unit_test(craft_ids_are_instances_and_keep_last_replaces),
        cmocka_unit_test(federate_names_are_instances),
        cmocka_unit_test(writers_put_xcdr1_on_the_wire),
        cmocka_unit_test(fom_hash_is_fnv1a_of_the_idl_file),
        cmocka_unit_test(craft_state_type_name_is_the_scoped_idl_name),
    };
    return cmocka_run_group_tests(tests, participant_up, participant_down);
}
