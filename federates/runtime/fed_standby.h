/*
 * fed_standby.h - a hot standby's side of exclusive ownership (issue 5,
 * "Faults").
 *
 * A standby federate runs beside the primary of its role, reads the same
 * inputs and computes the same frames (bit for bit in lockstep), and
 * writes its outputs with the weaker ownership strength
 * (lcac::forces_owned_standby).  Readers drop its samples while the primary
 * is the owner.  When the primary is lost (its status writer's liveliness,
 * 0.5 s), ownership passes to the standby once the primary's writers'
 * lease has run out too (1 s); the samples the standby wrote meanwhile
 * were dropped.  So the standby keeps its last LCAC_FED_STANDBY_FRAMES
 * outputs of each writer and, once the primary is lost, republishes those
 * after the last frame it knows was delivered (the federate says which:
 * overland knows state(T) came, so forces(T - 5) was delivered) every
 * LCAC_FED_STANDBY_RETRY_S until delivery moves on: then it is the owner.
 * A reader that gets a tick twice keeps one (the values are the same).
 *
 * Only for samples without sequences or strings (copied byte for byte).
 */
#ifndef LCAC_FED_STANDBY_H
#define LCAC_FED_STANDBY_H

#include <stddef.h>

#include "fed.h"

#define LCAC_FED_STANDBY_FRAMES 64
#define LCAC_FED_STANDBY_WRITERS 2
#define LCAC_FED_STANDBY_RETRY_S 0.3

typedef struct lcac_fed_standby_writer {
    dds_entity_t writer;
    size_t sample_size, tick_offset;
    unsigned char *ring;                      /* LCAC_FED_STANDBY_FRAMES samples */
    long long tick[LCAC_FED_STANDBY_FRAMES];  /* -1 empty */
} lcac_fed_standby_writer;

typedef struct lcac_fed_standby {
    lcac_fed *fed;
    int is_standby;                 /* 0: the primary (the rest is idle) */
    char primary[LCAC_FED_NAME_LEN];
    lcac_fed_standby_writer w[LCAC_FED_STANDBY_WRITERS];
    int nw;
    long long delivered;            /* the last tick known delivered; -1 none */
    long long delivered_at_republish;
    double republished_s;           /* when last republished; < 0 never */
    int owner;                      /* delivery moved on after a republish */
    long long republished;          /* samples republished */
    double peers_polled_s;          /* the peers' table refreshed (monotonic s) */
} lcac_fed_standby;

/* is_standby 0: every call below does nothing. */
void lcac_fed_standby_init(lcac_fed_standby *sb, lcac_fed *f, int is_standby,
                           const char *primary_name);
void lcac_fed_standby_fini(lcac_fed_standby *sb);

/* Keep the samples written by writer (their tick at tick_offset): 0, or
 * -1 (out of memory, too many writers). */
int lcac_fed_standby_add_writer(lcac_fed_standby *sb, dds_entity_t writer, size_t sample_size,
                                size_t tick_offset);

/* Write sample with writer and keep it: the dds_write return code. */
dds_return_t lcac_fed_standby_write(lcac_fed_standby *sb, dds_entity_t writer, const void *sample);

/* The federate learnt that its output of tick was delivered. */
void lcac_fed_standby_delivered(lcac_fed_standby *sb, long long tick);

/* Called every frame and while waiting (lcac_fed_set_idle): when the
 * primary is lost, republish until delivery moves on. */
void lcac_fed_standby_idle(void *sb);

#endif
