/*
 * fom_checks.c - each type's check (fom_checks.h): the range table, then
 * the few rules a range cannot say.
 */
#include "fom_checks.h"

#include <stdio.h>

#include "fed.h"
#include "fed_fom.h"
#include "fom_ranges.h"
#include "lcac/craft.h"
#include "lcac/feature.h"

#define RANGES(T, s) lcac_fom_check(&lcac_fom_##T##_desc, s, why, why_size)

int lcac_fed_validate_points(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_TerrainPoints *p = sample;
    if (RANGES(TerrainPoints, p) != 0)
        return -1;
    for (int i = 0; i < lcac_fom_TERRAIN_POINTS; i++)
        if (p->point_tick[i] > p->tick) { /* a measurement from the future */
            snprintf(why, why_size, "tick %lld: point %d measured at tick %lld",
                     (long long)p->tick, i, (long long)p->point_tick[i]);
            return -1;
        }
    return 0;
}

int lcac_fed_validate_media(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_TerrainMedia *m = sample;
    if (RANGES(TerrainMedia, m) != 0)
        return -1;
    if (m->features_total < (int32_t)m->features._length) {
        snprintf(why, why_size, "tick %lld: %u features of %d", (long long)m->tick,
                 m->features._length, (int)m->features_total);
        return -1;
    }
    /* the table's range is closed; a feature needs a radius, and one of
     * the cushion's half-beam would span the whole cushion */
    for (uint32_t i = 0; i < m->features._length; i++) {
        const double r = m->features._buffer[i].radius_ft;
        if (!(r > 0.0 && r < LCAC_FEATURE_MAX_RADIUS_FT)) {
            snprintf(why, why_size, "tick %lld: feature %u radius %g ft out of range",
                     (long long)m->tick, i, r);
            return -1;
        }
    }
    return 0;
}

int lcac_fed_validate_fan(const void *sample, char *why, size_t why_size)
{
    return RANGES(FanFlow, sample);
}

int lcac_fed_validate_bag(const void *sample, char *why, size_t why_size)
{
    return RANGES(BagPressure, sample);
}

int lcac_fed_validate_thrust(const void *sample, char *why, size_t why_size)
{
    return RANGES(PropulsionForces, sample);
}

int lcac_fed_validate_overland(const void *sample, char *why, size_t why_size)
{
    return RANGES(OverlandForces, sample);
}

int lcac_fed_validate_collision(const void *sample, char *why, size_t why_size)
{
    return RANGES(CollisionEvent, sample);
}

int lcac_fed_validate_controls(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_PilotControls *c = sample;
    if (RANGES(PilotControls, c) != 0)
        return -1;
    if (c->rudder_deg < -LCAC_RUDDER_MAX_DEG || c->rudder_deg > LCAC_RUDDER_MAX_DEG) {
        snprintf(why, why_size, "tick %lld: rudder %g deg beyond the model's %g",
                 (long long)c->tick, c->rudder_deg, LCAC_RUDDER_MAX_DEG);
        return -1;
    }
    return 0;
}

int lcac_fed_validate_status(const void *sample, char *why, size_t why_size)
{
    const char *reason = NULL;
    if (RANGES(FederateStatus, sample) != 0)
        return -1;
    if (lcac_fed_status_check(sample, &reason) != 0) {
        snprintf(why, why_size, "status: %s", reason ? reason : "refused");
        return -1;
    }
    return 0;
}

int lcac_fed_validate_control(const void *sample, char *why, size_t why_size)
{
    const lcac_fom_FederationControl *c = sample;
    if (RANGES(FederationControl, c) != 0)
        return -1;
    const char *rule = NULL;
    if (c->serial == 0)
        rule = "serial 0, neither a command nor a request";
    else if (c->serial > 0 && c->tick < 0)
        rule = "a command without a tick";
    else if (c->serial > 0 && c->command != lcac_fom_STOP && c->tick % LCAC_FED_COMMAND_GRID != 0)
        rule = "a command's tick off the command grid";
    else if (c->serial < 0 && c->tick != -1)
        rule = "a request with a tick";
    if (!rule)
        return 0;
    snprintf(why, why_size, "tick %lld: %s", (long long)c->tick, rule);
    return -1;
}

int lcac_fed_validate_entity(const void *sample, char *why, size_t why_size)
{
    return RANGES(EntityState, sample);
}

lcac_fed_validate_fn lcac_fed_validator(const dds_topic_descriptor_t *desc)
{
    static const struct {
        const dds_topic_descriptor_t *desc;
        lcac_fed_validate_fn fn;
    } map[] = {
        {&lcac_fom_CraftState_desc, lcac_fed_validate_state},
        {&lcac_fom_TerrainPoints_desc, lcac_fed_validate_points},
        {&lcac_fom_TerrainMedia_desc, lcac_fed_validate_media},
        {&lcac_fom_FanFlow_desc, lcac_fed_validate_fan},
        {&lcac_fom_BagPressure_desc, lcac_fed_validate_bag},
        {&lcac_fom_PropulsionForces_desc, lcac_fed_validate_thrust},
        {&lcac_fom_WeightBalance_desc, lcac_fed_validate_weight},
        {&lcac_fom_OverlandForces_desc, lcac_fed_validate_overland},
        {&lcac_fom_PilotControls_desc, lcac_fed_validate_controls},
        {&lcac_fom_CollisionEvent_desc, lcac_fed_validate_collision},
        {&lcac_fom_InitialConditions_desc, lcac_fed_validate_initial},
        {&lcac_fom_FederateStatus_desc, lcac_fed_validate_status},
        {&lcac_fom_FederationControl_desc, lcac_fed_validate_control},
        {&lcac_fom_EntityState_desc, lcac_fed_validate_entity},
    };
    for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
        if (map[i].desc == desc)
            return map[i].fn;
    return NULL;
}
