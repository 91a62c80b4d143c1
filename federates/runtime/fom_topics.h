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

/* The topic of type desc, or NULL for a type that is no topic's. */
const lcac_fom_topic *lcac_fom_topic_of(const dds_topic_descriptor_t *desc);

/* The topic named name (LCAC_TOPIC_*), or NULL. */
const lcac_fom_topic *lcac_fom_topic_named(const char *name);

#endif
