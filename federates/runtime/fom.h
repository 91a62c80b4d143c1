/*
 * fom.h - the federation object model's identity: a hash of idl/lcac.idl's
 * text, compiled into every federate, carried in every FederateStatus so a
 * federate built from another object model is refused with a message that
 * says so.  Topic names live here too, one place for every federate.
 */
#ifndef LCAC_FED_FOM_H
#define LCAC_FED_FOM_H

#include <stdint.h>

/* 64-bit FNV-1a of the IDL text this program was built from. */
uint64_t lcac_fom_hash(void);

/* Topic names (the DDS topic names other vendors use to join). */
#define LCAC_TOPIC_CRAFT_STATE "lcac_CraftState"
#define LCAC_TOPIC_TERRAIN_POINTS "lcac_TerrainPoints"
#define LCAC_TOPIC_TERRAIN_MEDIA "lcac_TerrainMedia"
#define LCAC_TOPIC_FAN_FLOW "lcac_FanFlow"
#define LCAC_TOPIC_BAG_PRESSURE "lcac_BagPressure"
#define LCAC_TOPIC_PROPULSION_FORCES "lcac_PropulsionForces"
#define LCAC_TOPIC_WEIGHT_BALANCE "lcac_WeightBalance"
#define LCAC_TOPIC_OVERLAND_FORCES "lcac_OverlandForces"
#define LCAC_TOPIC_PILOT_CONTROLS "lcac_PilotControls"
#define LCAC_TOPIC_COLLISION_EVENT "lcac_CollisionEvent"
#define LCAC_TOPIC_INITIAL_CONDITIONS "lcac_InitialConditions"
#define LCAC_TOPIC_FEDERATE_STATUS "lcac_FederateStatus"
#define LCAC_TOPIC_FEDERATION_CONTROL "lcac_FederationControl"
#define LCAC_TOPIC_ENTITY_STATE "lcac_EntityState"

/* The role that publishes a topic (federates/README.md's schedule), for
 * messages such as "waiting for lcac_CraftState from motion"; NULL for a
 * topic every federate writes (status) or one of ours it does not know. */
const char *lcac_fom_topic_publisher(const char *topic);

#endif
