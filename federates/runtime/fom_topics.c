/*
 * fom_topics.c - the object model's topics (fom_topics.h).
 */
#include "fom_topics.h"

#include <string.h>

#include "fom.h"
#include "lcac.h"

#define TOPIC(NAME, TYPE, PROFILE, TICK, CRAFT, ROLE)                                     \
    {NAME, &TYPE##_desc, sizeof(TYPE), PROFILE, TICK, CRAFT, ROLE}
#define AT(TYPE, FIELD) offsetof(TYPE, FIELD)

static const lcac_fom_topic topics[] = {
    TOPIC(LCAC_TOPIC_CRAFT_STATE, lcac_fom_CraftState, "lcac::forces_owned_primary",
          AT(lcac_fom_CraftState, tick), AT(lcac_fom_CraftState, craft_id), "motion"),
    TOPIC(LCAC_TOPIC_TERRAIN_POINTS, lcac_fom_TerrainPoints, "lcac::points_50hz",
          AT(lcac_fom_TerrainPoints, tick), AT(lcac_fom_TerrainPoints, craft_id), "visual"),
    TOPIC(LCAC_TOPIC_TERRAIN_MEDIA, lcac_fom_TerrainMedia, "lcac::state_30hz",
          AT(lcac_fom_TerrainMedia, tick), AT(lcac_fom_TerrainMedia, craft_id), "media"),
    TOPIC(LCAC_TOPIC_FAN_FLOW, lcac_fom_FanFlow, "lcac::state_30hz", AT(lcac_fom_FanFlow, tick),
          AT(lcac_fom_FanFlow, craft_id), "propulsion"),
    TOPIC(LCAC_TOPIC_BAG_PRESSURE, lcac_fom_BagPressure, "lcac::forces_owned_primary",
          AT(lcac_fom_BagPressure, tick), AT(lcac_fom_BagPressure, craft_id), "overland"),
    TOPIC(LCAC_TOPIC_PROPULSION_FORCES, lcac_fom_PropulsionForces, "lcac::state_30hz",
          AT(lcac_fom_PropulsionForces, tick), AT(lcac_fom_PropulsionForces, craft_id),
          "propulsion"),
    TOPIC(LCAC_TOPIC_WEIGHT_BALANCE, lcac_fom_WeightBalance, "lcac::static_data",
          AT(lcac_fom_WeightBalance, tick), AT(lcac_fom_WeightBalance, craft_id), "weight"),
    TOPIC(LCAC_TOPIC_OVERLAND_FORCES, lcac_fom_OverlandForces, "lcac::forces_owned_primary",
          AT(lcac_fom_OverlandForces, tick), AT(lcac_fom_OverlandForces, craft_id), "overland"),
    TOPIC(LCAC_TOPIC_PILOT_CONTROLS, lcac_fom_PilotControls, "lcac::state_30hz",
          AT(lcac_fom_PilotControls, tick), AT(lcac_fom_PilotControls, craft_id), "scenario"),
    TOPIC(LCAC_TOPIC_COLLISION_EVENT, lcac_fom_CollisionEvent, "lcac::control",
          AT(lcac_fom_CollisionEvent, tick), AT(lcac_fom_CollisionEvent, craft_id), "media"),
    TOPIC(LCAC_TOPIC_INITIAL_CONDITIONS, lcac_fom_InitialConditions, "lcac::static_data",
          LCAC_FOM_NO_OFFSET, AT(lcac_fom_InitialConditions, craft_id), "scenario"),
    TOPIC(LCAC_TOPIC_FEDERATE_STATUS, lcac_fom_FederateStatus, "lcac::status",
          AT(lcac_fom_FederateStatus, tick), LCAC_FOM_NO_OFFSET, NULL),
    TOPIC(LCAC_TOPIC_FEDERATION_CONTROL, lcac_fom_FederationControl, "lcac::control",
          AT(lcac_fom_FederationControl, tick), LCAC_FOM_NO_OFFSET, "scenario"),
};

const lcac_fom_topic *lcac_fom_topic_of(const dds_topic_descriptor_t *desc)
{
    for (size_t i = 0; i < sizeof topics / sizeof topics[0]; i++)
        if (topics[i].desc == desc)
            return &topics[i];
    return NULL;
}

const lcac_fom_topic *lcac_fom_topic_named(const char *name)
{
    for (size_t i = 0; name && i < sizeof topics / sizeof topics[0]; i++)
        if (strcmp(topics[i].name, name) == 0)
            return &topics[i];
    return NULL;
}
