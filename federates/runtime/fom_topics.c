/*
 * fom_topics.c - the object model's topics (fom_topics.h).
 */
#include "fom_topics.h"

#include <string.h>

#include "fom.h"
#include "lcac.h"

/* Topic X of type lcac_fom_T, read with the profile "lcac::P", published
 * by ROLE; its tick and craft_id fields (NONE: the type has no such field). */
#define ROW(X, T, P, TICK, CRAFT, ROLE)                                                            \
    [LCAC_FOM_T_##X] = {LCAC_TOPIC_##X, &lcac_fom_##T##_desc, sizeof(lcac_fom_##T), "lcac::" #P, \
                        TICK(lcac_fom_##T), CRAFT(lcac_fom_##T), ROLE}
#define TICK(T) offsetof(T, tick)
#define CRAFT(T) offsetof(T, craft_id)
#define NONE(T) LCAC_FOM_NO_OFFSET

const lcac_fom_topic lcac_fom_topics[LCAC_FOM_TOPIC_COUNT] = {
    ROW(CRAFT_STATE, CraftState, forces_owned_primary, TICK, CRAFT, "motion"),
    ROW(TERRAIN_POINTS, TerrainPoints, points_50hz, TICK, CRAFT, "visual"),
    ROW(TERRAIN_MEDIA, TerrainMedia, state_30hz, TICK, CRAFT, "media"),
    ROW(FAN_FLOW, FanFlow, state_30hz, TICK, CRAFT, "propulsion"),
    ROW(BAG_PRESSURE, BagPressure, forces_owned_primary, TICK, CRAFT, "overland"),
    ROW(PROPULSION_FORCES, PropulsionForces, state_30hz, TICK, CRAFT, "propulsion"),
    ROW(WEIGHT_BALANCE, WeightBalance, static_data, TICK, CRAFT, "weight"),
    ROW(OVERLAND_FORCES, OverlandForces, forces_owned_primary, TICK, CRAFT, "overland"),
    ROW(PILOT_CONTROLS, PilotControls, state_30hz, TICK, CRAFT, "scenario"),
    ROW(COLLISION_EVENT, CollisionEvent, control, TICK, CRAFT, "media"),
    ROW(INITIAL_CONDITIONS, InitialConditions, static_data, NONE, CRAFT, "scenario"),
    ROW(FEDERATE_STATUS, FederateStatus, status, TICK, NONE, NULL),
    ROW(FEDERATION_CONTROL, FederationControl, control, TICK, NONE, "scenario"),
    /* the view for generic tools (lcac-entity): no federate reads it */
    ROW(ENTITY_STATE, EntityState, entity_view, TICK, CRAFT, "entity"),
};

const lcac_fom_topic *lcac_fom_topic_of(const dds_topic_descriptor_t *desc)
{
    for (size_t i = 0; i < LCAC_FOM_TOPIC_COUNT; i++)
        if (lcac_fom_topics[i].desc == desc)
            return &lcac_fom_topics[i];
    return NULL;
}

const lcac_fom_topic *lcac_fom_topic_named(const char *name)
{
    for (size_t i = 0; name && i < LCAC_FOM_TOPIC_COUNT; i++)
        if (strcmp(lcac_fom_topics[i].name, name) == 0)
            return &lcac_fom_topics[i];
    return NULL;
}
