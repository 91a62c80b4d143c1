/*
 * fed_batch.h - write batching for a federate that runs many craft
 * (--craft-count N > 1; federates/README.md, "Many craft").
 *
 * Why: on one host the cost of the federation is the transport's, not the
 * models' (tests/bench/README.md: ~170 us of CPU per delivered sample as
 * processes, the models ~50 us a whole frame): every dds_write is one
 * loopback packet, one wake-up of each reader process's receive thread and
 * of its federate thread.  A federate publishing one sample per craft per
 * topic would send N packets a frame per topic.  With Cyclone's write
 * batching (dds_write_set_batch) the writes of a frame's craft collect in
 * each writer's packet and go out together at a flush: one packet, one
 * wake-up for up to LCAC_FED_BATCH_CRAFT craft.  The flush comes after
 * every LCAC_FED_BATCH_CRAFT craft and at the frame's end, so a
 * downstream federate starts on the first craft while the later ones are
 * computed (the pipeline of the frame stays).
 *
 * Cyclone 0.10's switch (dds_write_set_batch) is global to the process and
 * reaches only writers created while it is on (a writer copies it when it
 * is made; the switch's push-down skips the writers under a publisher), so
 * the frame writers are made inside lcac_fed_batch_writers(b, 1) ... (b, 0)
 * and batch for good, while the runtime's status and control writers, made
 * before, never do.  Every writer of the federate's participant is flushed
 * after every `every` craft and at the frame's end (lcac_fed_batch_end);
 * a batching writer is written only between lcac_fed_batch_begin and
 * lcac_fed_batch_end.  Never used when federates share a process (lcac-host
 * sets LCAC_FED_WRITE_BATCH=0: the switch would reach another thread's
 * writers made meanwhile).  N = 1: off, the behaviour of before.
 * LCAC_FED_WRITE_BATCH=0 turns it off; LCAC_FED_BATCH_CRAFT=K sets K.
 */
#ifndef LCAC_FED_BATCH_H
#define LCAC_FED_BATCH_H

#include "fed.h"

#define LCAC_FED_BATCH_CRAFT 25

typedef struct lcac_fed_batch {
    dds_entity_t participant; /* whose writers are flushed */
    int on;                   /* batching in use (N > 1, not switched off) */
    int every;                /* craft per flush */
    int pending;              /* craft written since the last flush */
} lcac_fed_batch;

/* Set up for a federate (any_entity: one of its participant's) with
 * craft_count craft (reads the environment). */
void lcac_fed_batch_init(lcac_fed_batch *b, dds_entity_t any_entity, int craft_count);

/* Around the making of the frame writers: creating 1 before (they will
 * batch when b is on), 0 after. */
void lcac_fed_batch_writers(const lcac_fed_batch *b, int creating);

/* A frame's publications follow. */
void lcac_fed_batch_begin(lcac_fed_batch *b);

/* One craft's samples written: flush after every `every` craft. */
void lcac_fed_batch_craft_done(lcac_fed_batch *b);

/* The frame's publications are done: send everything held (every writer
 * of the participant).  Also after a frame left early. */
void lcac_fed_batch_end(lcac_fed_batch *b);

#endif
