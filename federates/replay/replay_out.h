/*
 * replay_out.h - what a replay replays, recorded (lcac-replay --out DIR):
 * a recorder federate (recorder.h) hosted as a thread of the replay's
 * process, as lcac-host hosts one, in the replay's exercise, writing
 * DIR/recording.sqlite and DIR/trajectory.csv (one CSV per craft when
 * the recording has several, as lcac-federation's).  It records the
 * tape's frames and craft, not a scenario's, so it needs none.
 */
#ifndef LCAC_REPLAY_OUT_H
#define LCAC_REPLAY_OUT_H

#include <pthread.h>
#include <stddef.h>

#include "fed.h"
#include "recorder.h"
#include "replay_tape.h"

typedef struct replay_out {
    lcac_fed_options o;
    lcac_recorder_files files;
    char db[4096], csv[4096];
    pthread_t thread;
    int rc;
    char err[512];
} replay_out;

/* DIR made (and its parents), the recorder started on its thread, named
 * recorder in base's domain and exercise: 0, or -1 with a message. */
int replay_out_start(replay_out *out, const lcac_fed_options *base, const replay_tape *tape,
                     const char *dir, char *err, size_t err_size);

/* Wait for the recorder's end: its result, 0 or -1 (its message in out->err). */
int replay_out_join(replay_out *out);

#endif
