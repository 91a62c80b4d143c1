/*
 * replay_tape.h - a recording as the replay plays it: every sample of
 * every topic the federates published (all but FederateStatus and
 * FederationControl, which belong to the exercise that plays it), decoded
 * bit for bit by the recorder's reading layer (recorder/rec_read.h) and
 * ordered by tick; within a tick by topic, and a topic's samples of one
 * tick in the order they were recorded, so that where a reader keeps the
 * last sample of a tick (the recorder's CSV) it keeps the one it kept then.
 *
 * The recording is refused, with its file named, when it is no SQLite
 * database, is damaged or cut short, is no lcac-recorder recording, or
 * was made with another object model (both hashes named): its samples
 * would be misread.
 */
#ifndef LCAC_REPLAY_TAPE_H
#define LCAC_REPLAY_TAPE_H

#include <stddef.h>
#include <stdint.h>

typedef struct replay_sample {
    int topic;       /* rec_topics' index */
    long long tick;
    long long rowid; /* its row in the recording */
    void *data;      /* the sample, rec_topics[topic].fom->size bytes */
} replay_sample;

typedef struct replay_tape {
    replay_sample *s;
    size_t n;
    long long frames;            /* frames with forces: the last OverlandForces tick / 5 + 1 */
    int craft_first, craft_count; /* the craft recorded: first .. first + count - 1 */
    uint64_t fom_hash;
} replay_tape;

/* 1 when the replay republishes rec_topics' topic, else 0. */
int replay_tape_replays(int topic);

/* Load the recording at path: 0, or -1 with a message naming it in err
 * (the refusals above; no frame of forces; out of memory). */
int replay_tape_load(replay_tape *t, const char *path, char *err, size_t err_size);

/* The first sample of a tick at or after tick (t->n when none is). */
size_t replay_tape_seek(const replay_tape *t, long long tick);

/* The last tick of the tape (-1 when empty). */
long long replay_tape_last_tick(const replay_tape *t);

void replay_tape_free(replay_tape *t);

#endif
