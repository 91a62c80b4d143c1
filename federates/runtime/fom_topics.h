/*
 * fom_topics.h - the object model's topics as data: for each, its DDS
 * topic name, its type, the QoS profile its readers take (qos/lcac_qos.xml),
 * where its tick and craft_id are in a sample, and the role that publishes
 * it (federates/README.md's table).  A federate's input is opened from its
 * topic alone (lcac_fed_input_open), so a topic is described once.
 */
#ifndef LCAC_FOM_TOPICS_H
#define LCAC_FOM_TOPICS_H

#include <stddef.h>

#include <dds/dds.h>

/* A field a type does not have (InitialConditions has no tick of its own). */
#define LCAC_FOM_NO_OFFSET ((size_t)-1)

typedef struct lcac_fom_topic {
    const char *name;                   /* LCAC_TOPIC_*, fom.h */
    const dds_topic_descriptor_t *desc;
    size_t size;                        /* of a sample */
    const char *reader_profile;         /* "lcac::..." */
    size_t tick_offset, craft_offset;   /* LCAC_FOM_NO_OFFSET: none */
    const char *publisher;              /* its role; NULL: every federate (status) */
} lcac_fom_topic;

/* The topics, in this order (the recorder's tables follow it). */
enum lcac_fom_topic_index {
    LCAC_FOM_T_CRAFT_STATE, LCAC_FOM_T_TERRAIN_POINTS, LCAC_FOM_T_TERRAIN_MEDIA,
    LCAC_FOM_T_FAN_FLOW, LCAC_FOM_T_BAG_PRESSURE, LCAC_FOM_T_PROPULSION_FORCES,
    LCAC_FOM_T_WEIGHT_BALANCE, LCAC_FOM_T_OVERLAND_FORCES, LCAC_FOM_T_PILOT_CONTROLS,
    LCAC_FOM_T_COLLISION_EVENT, LCAC_FOM_T_INITIAL_CONDITIONS, LCAC_FOM_T_FEDERATE_STATUS,
    LCAC_FOM_T_FEDERATION_CONTROL, LCAC_FOM_T_ENTITY_STATE, LCAC_FOM_TOPIC_COUNT
};

extern const lcac_fom_topic lcac_fom_topics[LCAC_FOM_TOPIC_COUNT];

/* The topic of type desc, or NULL for a type that is no topic's. */
const lcac_fom_topic *lcac_fom_topic_of(const dds_topic_descriptor_t *desc);

/* The topic named name (LCAC_TOPIC_*), or NULL. */
const lcac_fom_topic *lcac_fom_topic_named(const char *name);

#endif
