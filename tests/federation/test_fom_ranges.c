/*
 * test_fom_ranges - the object model's range table (fom_ranges.h): a valid
 * sample of every type passes it and its type's check (fom_checks.h);
 * every entry refuses NaN, +-1e308 and the numbers just outside its range,
 * naming the field; off-schedule ticks are refused; idl/README.md lists
 * every entry.  `test_fom_ranges --markdown` prints that list.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../core/fixtures.h"
#include "fed_fom.h"
#include "fom_checks.h"
#include "fom_ranges.h"

#ifndef LCAC_IDL_README_PATH
#error "LCAC_IDL_README_PATH must name idl/README.md"
#endif

/* ---- valid samples of every type (typical hover values) ------------------ */

typedef struct samples {
    lcac_fom_CraftState state;
    lcac_fom_TerrainPoints points;
    lcac_fom_Feature feature;
    lcac_fom_TerrainMedia media;
    lcac_fom_FanFlow fan;
    lcac_fom_BagPressure bag;
    lcac_fom_PropulsionForces thrust;
    lcac_fom_WeightBalance weight;
    lcac_fom_OverlandForces overland;
    lcac_fom_PilotControls controls;
    lcac_fom_CollisionEvent collision;
    lcac_fom_InitialConditions initial;
    lcac_fom_FederateStatus status;
    lcac_fom_FederationControl control;
    lcac_fom_EntityState entity;
} samples;

static void hover_state(lcac_fom_CraftState *m, long long tick)
{
    lcac_craft_state s;
    memset(&s, 0, sizeof s);
    s.pos_ned_ft[2] = -4.5;
    s.quat_bn[0] = 1.0;
    s.vel_body_fps[0] = 12.0;
    s.rate_body_rps[2] = 0.01;
    for (int i = 0; i < 3; i++)
        s.c_bn[i][i] = 1.0;
    lcac_fed_state_to_fom(&s, 1, tick, m);
}

static void make_frame_samples(samples *x)
{
    hover_state(&x->state, 15);
    x->points.craft_id = 1;
    x->points.tick = 15;
    for (int i = 0; i < lcac_fom_TERRAIN_POINTS; i++) {
        x->points.alt_ft[i] = 0.25 * i;
        x->points.point_tick[i] = i < 5 ? 15 : 12;
    }
    x->feature = (lcac_fom_Feature){{100.0, 5.0, 0.0}, 1.0, 2.0, 0};
    x->media.craft_id = 1;
    x->media.tick = 15;
    for (int i = 0; i < lcac_fom_SKIRT_SEGMENTS; i++) {
        x->media.friction_coef[i] = 0.6;
        x->media.terrain_type[i] = 2;
    }
    x->media.features._buffer = &x->feature;
    x->media.features._length = x->media.features._maximum = 1;
    x->media.features_total = 1;
    x->fan = (lcac_fom_FanFlow){1, 15, 7000.0, -40.0, 60.0, 2000.0};
    x->bag = (lcac_fom_BagPressure){1, 15, 62.0};
    x->thrust = (lcac_fom_PropulsionForces){1, 15, {8000.0, 100.0, 0.0}, {0.0, 0.0, 500.0}, 100.0};
}

static void make_overland(lcac_fom_OverlandForces *o)
{
    o->craft_id = 1;
    o->tick = 15;
    o->force_body_lbf[2] = -3.4e5;
    o->moment_body_ftlbf[1] = 1200.0;
    for (int i = 0; i < 3; i++)
        o->p_cushion_psf[i] = 55.0;
    o->p_bag_psf = 62.0;
    o->cushion_fz_lbf = -3.3e5;
    o->q_fan_cfs = 6900.0;
    o->q_escape_cfs = 6800.0;
    o->escape_area_ft2 = 40.0;
    o->volume_ft3 = 20000.0;
}

/* The hover state's EntityState near the scenario format's default origin. */
static void make_entity(lcac_fom_EntityState *e)
{
    *e = (lcac_fom_EntityState){.craft_id = 1, .tick = 15, .time_s = 0.1, .site_id = 1,
                                .application_id = 1, .entity_number = 1, .force_id = 1,
                                .entity_kind = 1, .entity_domain = 3, .entity_country = 225,
                                .entity_category = 11, .entity_subcategory = 1,
                                .position_ecef_m = {-2452880.0, -4711004.0, 3482900.0},
                                .latitude_deg = 33.3, .longitude_deg = -117.5, .height_m = 1.4,
                                .orientation_ecef_rad = {2.05, -0.58, -3.14},
                                .orientation_ned_rad = {0.01, 0.002, -0.001},
                                .velocity_ecef_mps = {1.0, -2.0, 3.0},
                                .velocity_ned_mps = {3.6, 0.1, 0.0},
                                .acceleration_ecef_mps2 = {0.1, 0.0, -0.1},
                                .angular_velocity_body_rps = {0.0, 0.0, 0.01},
                                .dead_reckoning_algorithm = 4, .appearance = 1L << 30,
                                .on_cushion = true};
    snprintf(e->marking, sizeof e->marking, "LCAC 1");
}

static void make_samples(samples *x)
{
    memset(x, 0, sizeof *x);
    make_frame_samples(x);
    const lcac_craft_params craft = fixture_craft();
    const lcac_mass_props mass = fixture_mass(&craft, 3.4e5);
    lcac_fed_mass_to_fom(&mass, 1, 0, &x->weight);
    make_overland(&x->overland);
    x->controls = (lcac_fom_PilotControls){1, 15, 0.9, {0.2, 0.2}, {0.0, 0.0}, {0.0, 3.1}, -5.0};
    x->collision.craft_id = 1;
    x->collision.tick = 15;
    snprintf(x->collision.volume, sizeof x->collision.volume, "ramp");
    x->collision.reached = true;
    x->initial.craft_id = 1;
    hover_state(&x->initial.state, 0);
    x->initial.p_cushion_psf[0] = x->initial.p_cushion_psf[1] = x->initial.p_cushion_psf[2] = 55.0;
    x->initial.p_bag_psf = 62.0;
    x->initial.fan_speed_rpm = 2000.0;
    snprintf(x->status.federate, sizeof x->status.federate, "overland");
    snprintf(x->status.role, sizeof x->status.role, "overland");
    x->status.state = lcac_fom_RUNNING;
    x->status.tick = 15;
    x->status.fom_hash = 0xcbf29ce484222325ULL;
    x->status.first_late_tick = -1;
    x->status.mean_period_s = 1.0 / 30.0;
    x->control = (lcac_fom_FederationControl){3, lcac_fom_FREEZE, 45, 0, ""};
    make_entity(&x->entity);
}

/* The sample an entry of type desc is poked in, and the topic type checked:
 * a Feature is the media's feature. */
static void *sample_of(samples *x, const dds_topic_descriptor_t *desc,
                       const dds_topic_descriptor_t **checked)
{
    static const struct {
        const dds_topic_descriptor_t *desc;
        size_t off;
    } map[] = {
        {&lcac_fom_CraftState_desc, offsetof(samples, state)},
        {&lcac_fom_TerrainPoints_desc, offsetof(samples, points)},
        {&lcac_fom_Feature_desc, offsetof(samples, feature)},
        {&lcac_fom_TerrainMedia_desc, offsetof(samples, media)},
        {&lcac_fom_FanFlow_desc, offsetof(samples, fan)},
        {&lcac_fom_BagPressure_desc, offsetof(samples, bag)},
        {&lcac_fom_PropulsionForces_desc, offsetof(samples, thrust)},
        {&lcac_fom_WeightBalance_desc, offsetof(samples, weight)},
        {&lcac_fom_OverlandForces_desc, offsetof(samples, overland)},
        {&lcac_fom_PilotControls_desc, offsetof(samples, controls)},
        {&lcac_fom_CollisionEvent_desc, offsetof(samples, collision)},
        {&lcac_fom_InitialConditions_desc, offsetof(samples, initial)},
        {&lcac_fom_FederateStatus_desc, offsetof(samples, status)},
        {&lcac_fom_FederationControl_desc, offsetof(samples, control)},
        {&lcac_fom_EntityState_desc, offsetof(samples, entity)},
    };
    *checked = desc == &lcac_fom_Feature_desc ? &lcac_fom_TerrainMedia_desc : desc;
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (map[i].desc == desc)
            return (char *)x + map[i].off;
    fail_msg("no sample of %s", desc->m_typename);
    return NULL;
}

static void *checked_sample(samples *x, const dds_topic_descriptor_t *checked)
{
    const dds_topic_descriptor_t *ignored;
    return sample_of(x, checked, &ignored);
}

/* (a) */
static void valid_samples_pass(void **state)
{
    (void)state;
    samples x;
    make_samples(&x);
    size_t n;
    const lcac_fom_range *t = lcac_fom_ranges(&n);
    for (size_t k = 0; k < n; k++) {
        const dds_topic_descriptor_t *checked;
        sample_of(&x, t[k].type, &checked);
        char why[256] = "";
        const void *s = checked_sample(&x, checked);
        if (lcac_fom_check(checked, s, why, sizeof why) != 0)
            fail_msg("valid %s refused: %s", checked->m_typename, why);
        const lcac_fed_validate_fn v = lcac_fed_validator(checked);
        assert_non_null(v);
        if (v(s, why, sizeof why) != 0)
            fail_msg("valid %s refused by its check: %s", checked->m_typename, why);
    }
}

/* ---- (b) every entry refuses what is outside it --------------------------- */

static void expect_refused(samples *x, const lcac_fom_range *r, const dds_topic_descriptor_t *checked,
                           const char *what)
{
    char why[256] = "";
    if (lcac_fom_check(checked, checked_sample(x, checked), why, sizeof why) == 0)
        fail_msg("%s.%s = %s accepted", lcac_fom_type_name(r->type), r->field, what);
    if (!strstr(why, r->field))
        fail_msg("%s.%s = %s: the reason '%s' does not name the field",
                 lcac_fom_type_name(r->type), r->field, what, why);
}

static void poke_double(samples *x, const lcac_fom_range *r, const dds_topic_descriptor_t *c,
                        unsigned char *p)
{
    const double bad[] = {NAN, 1e308, -1e308, nextafter(r->min, -INFINITY),
                          nextafter(r->max, INFINITY)};
    double keep;
    memcpy(&keep, p, sizeof keep);
    for (size_t j = 0; j < sizeof bad / sizeof bad[0]; j++) {
        char what[64];
        snprintf(what, sizeof what, "%.17g", bad[j]);
        memcpy(p, &bad[j], sizeof bad[j]);
        expect_refused(x, r, c, what);
    }
    memcpy(p, &keep, sizeof keep);
}

static void poke_integer(samples *x, const lcac_fom_range *r, const dds_topic_descriptor_t *c,
                         unsigned char *p, int wide)
{
    const long long lo = wide ? INT64_MIN : INT32_MIN, hi = wide ? INT64_MAX : INT32_MAX;
    long long bad[4];
    size_t nb = 0;
    if (r->min > (double)lo)
        bad[nb++] = (long long)r->min - 1;
    if (r->max < (double)hi)
        bad[nb++] = (long long)r->max + 1;
    if (wide) /* the 64-bit ends, as 1e308 is for a double */
        bad[nb++] = INT64_MAX, bad[nb++] = INT64_MIN;
    unsigned char keep[8];
    memcpy(keep, p, sizeof keep);
    for (size_t j = 0; j < nb; j++) {
        char what[32];
        snprintf(what, sizeof what, "%lld", bad[j]);
        if (wide) {
            const int64_t v = bad[j];
            memcpy(p, &v, sizeof v);
        } else {
            const int32_t v = (int32_t)bad[j];
            memcpy(p, &v, sizeof v);
        }
        expect_refused(x, r, c, what);
    }
    memcpy(p, keep, wide ? 8 : 4);
}

static void poke_other(samples *x, const lcac_fom_range *r, const dds_topic_descriptor_t *c,
                       unsigned char *p)
{
    if (r->kind == LCAC_FOM_BOOL) {
        const unsigned char keep = *p;
        *p = 2;
        expect_refused(x, r, c, "2");
        *p = keep;
    } else if (r->kind == LCAC_FOM_STRING) {
        char keep[64];
        memcpy(keep, p, r->count);
        memset(p, 'x', r->count);
        expect_refused(x, r, c, "unterminated");
        memcpy(p, keep, r->count);
    } else if (r->kind == LCAC_FOM_SEQUENCE) {
        dds_sequence_t *seq = (dds_sequence_t *)(void *)p;
        const uint32_t keep = seq->_length;
        seq->_length = (uint32_t)r->max + 1;
        expect_refused(x, r, c, "a length beyond the bound");
        seq->_length = keep;
    } else if (r->kind == LCAC_FOM_STRUCT) {
        lcac_fom_CraftState *s = (lcac_fom_CraftState *)(void *)p;
        const double keep = s->pos_ned_ft[0];
        s->pos_ned_ft[0] = NAN;
        expect_refused(x, r, c, "a nested NaN");
        s->pos_ned_ft[0] = keep;
    }
}

static void every_entry_refuses_outside(void **state)
{
    (void)state;
    samples x;
    make_samples(&x);
    size_t n;
    const lcac_fom_range *t = lcac_fom_ranges(&n);
    for (size_t k = 0; k < n; k++) {
        const lcac_fom_range *r = &t[k];
        const dds_topic_descriptor_t *c;
        unsigned char *base = sample_of(&x, r->type, &c);
        const size_t elems = r->kind == LCAC_FOM_STRING ? 1 : r->count;
        for (size_t i = 0; i < elems; i++) {
            if (r->kind == LCAC_FOM_F64)
                poke_double(&x, r, c, base + r->offset + i * sizeof(double));
            else if (r->kind == LCAC_FOM_I32)
                poke_integer(&x, r, c, base + r->offset + i * sizeof(int32_t), 0);
            else if (r->kind == LCAC_FOM_I64 || r->kind == LCAC_FOM_TICK)
                poke_integer(&x, r, c, base + r->offset + i * sizeof(int64_t), 1);
            else
                poke_other(&x, r, c, base + r->offset);
        }
    }
    valid_samples_pass(NULL); /* and every poke was undone */
}

/* (c) */
static void off_schedule_ticks_are_refused(void **state)
{
    (void)state;
    samples x;
    make_samples(&x);
    size_t n, scheduled = 0;
    const lcac_fom_range *t = lcac_fom_ranges(&n);
    for (size_t k = 0; k < n; k++) {
        const lcac_fom_range *r = &t[k];
        if (r->kind != LCAC_FOM_TICK || r->step <= 1)
            continue;
        const dds_topic_descriptor_t *c;
        unsigned char *base = sample_of(&x, r->type, &c);
        int64_t keep, bad;
        memcpy(&keep, base + r->offset, sizeof keep);
        for (long long off = 1; off < r->step; off++) {
            bad = keep + off;
            memcpy(base + r->offset, &bad, sizeof bad);
            char why[256] = "";
            assert_int_equal(lcac_fom_check(c, checked_sample(&x, c), why, sizeof why), -1);
            assert_non_null(strstr(why, "multiple"));
        }
        memcpy(base + r->offset, &keep, sizeof keep);
        scheduled++;
    }
    assert_true(scheduled >= 8); /* every frame topic and the points */
    x.fan.tick = 16;
    char why[256] = "";
    assert_int_equal(lcac_fed_validate_fan(&x.fan, why, sizeof why), -1);
    assert_non_null(strstr(why, "tick 16"));
    x.points.tick = 16;
    assert_int_equal(lcac_fed_validate_points(&x.points, why, sizeof why), -1);
}

/* ---- (d) idl/README.md lists the table ------------------------------------- */

/* The README's row of entry r: "| `Type` | `field[n]` | RANGE | UNIT |". */
static void readme_row(const lcac_fom_range *r, char *buf, size_t size)
{
    char range[128], field[96];
    lcac_fom_range_text(r, range, sizeof range);
    if (r->count > 1 && r->kind != LCAC_FOM_STRING)
        snprintf(field, sizeof field, "%s[%zu]", r->field, r->count);
    else
        snprintf(field, sizeof field, "%s", r->field);
    snprintf(buf, size, "| `%s` | `%s` | %s | %s |", lcac_fom_type_name(r->type), field, range,
             r->unit);
}

static char *read_all(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f)
        return NULL;
    fseek(f, 0, SEEK_END);
    const long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *buf = malloc((size_t)size + 1);
    if (buf && fread(buf, 1, (size_t)size, f) != (size_t)size) {
        free(buf);
        buf = NULL;
    }
    if (buf)
        buf[size] = '\0';
    fclose(f);
    return buf;
}

static void readme_lists_every_entry(void **state)
{
    (void)state;
    char *text = read_all(LCAC_IDL_README_PATH);
    assert_non_null(text);
    size_t n;
    const lcac_fom_range *t = lcac_fom_ranges(&n);
    for (size_t k = 0; k < n; k++) {
        char row[256];
        readme_row(&t[k], row, sizeof row);
        if (!strstr(text, row))
            fail_msg("%s has no row\n%s", LCAC_IDL_README_PATH, row);
    }
    free(text);
}

int main(int argc, char **argv)
{
    if (argc > 1 && strcmp(argv[1], "--markdown") == 0) {
        size_t n;
        const lcac_fom_range *t = lcac_fom_ranges(&n);
        printf("| type | field | range | unit |\n|---|---|---|---|\n");
        for (size_t k = 0; k < n; k++) {
            char row[256];
            readme_row(&t[k], row, sizeof row);
            printf("%s\n", row);
        }
        return 0;
    }
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(valid_samples_pass),
        cmocka_unit_test(every_entry_refuses_outside),
        cmocka_unit_test(off_schedule_ticks_are_refused),
        cmocka_unit_test(readme_lists_every_entry),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
