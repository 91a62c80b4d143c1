/*
 * replay.h - the replay federate (lcac-replay): a recording's samples
 * republished on DDS in an exercise of their own, tick by tick, each on
 * its topic with the topic's QoS profile (fom_topics.h), exactly as they
 * were recorded (replay_tape.h), with the replay as the exercise's
 * instructor (replay_control.h): START before the first tick, STOP after
 * the last, FREEZE and RUN for a pause, and a SEEK or a loop of its own.
 *
 * The pace (replay_pace.h): real time, N times real time, or lockstep.
 * In every pace it holds a frame T, as the scenario federate does in a
 * lockstep run, until each reader role it waits for (the recorder,
 * lcac-dis) has published a tick of at least T - LCAC_FED_RECORDER_LAG_TICKS
 * (fed_run.h), so that no reader falls further behind than the writers'
 * 64 samples of history; in lockstep that is all that paces it, so it
 * runs as fast as its readers take the samples.
 */
#ifndef LCAC_REPLAY_H
#define LCAC_REPLAY_H

#include <stddef.h>

#include "fed.h"
#include "replay_tape.h"

#define LCAC_REPLAY_MAX_READERS 8

typedef struct lcac_replay_options {
    double speed;  /* times real time; 0 lockstep (replay_pace.h) */
    int loop;      /* --loop: from the first tick again after the last, until a STOP */
    /* the roles START waits for and a frame is held for */
    const char *readers[LCAC_REPLAY_MAX_READERS];
    size_t nreaders;
} lcac_replay_options;

/* Join as o->name (role replay), wait for the readers, START, replay the
 * tape at its pace, answer the requests, STOP, resign.  0, or -1 with a
 * message in err. */
int lcac_replay_run(const lcac_fed_options *o, const lcac_replay_options *ro,
                    const replay_tape *tape, char *err, size_t err_size);

#endif
