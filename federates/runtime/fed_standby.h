/*
 * fed_standby.h - a hot standby's side of exclusive ownership (README.md,
 * "Faults").
 *
 * A standby federate runs beside the primary of its role, reads the same
 * inputs and computes the same frames (bit for bit in lockstep), and
 * writes its outputs with the weaker ownership strength
 * (lcac::forces_owned_standby, 10 against the primary's 20).  Readers drop
 * its samples while the primary is the owner.  Left to DDS, ownership
 * passes to the standby only once the primary's writers' lease (1 s) has
 * run out: in real time the forces were gone for a second after a kill.
 *
 * What it keeps and watches.  For each output writer: its last
 * LCAC_FED_STANDBY_FRAMES samples; a reader of the same topic and owned
 * profile (so it sees what every reader sees: the primary's samples, and
 * the newest tick of them); and a second, silent writer with
 * lcac::forces_owned_takeover (strength 30), created and matched when the
 * standby starts.
 *
 * Taking over.  When it decides the primary is gone, it writes from then
 * on with the takeover writers, whose first sample outranks the primary's
 * at once, and republishes what it computed from the last tick the watch
 * saw of each writer (that one included: the primary may have died between
 * sending it here and to another reader; a reader keeps one sample per
 * tick).  It decides:
 *   - in real time, per frame (lcac_fed_standby_check): its own output of
 *     a tick is written and the primary's of that tick has not come by a
 *     deadline staged before the readers' budgets (overland: 0.7 of its
 *     frame, motion waits to 0.8; motion: 0.25 into the frame of the
 *     state, media waits to 0.3, overland to 0.6);
 *   - in both modes, when the primary's status loses liveliness (0.5 s),
 *     polled every 50 ms while it waits (lcac_fed_standby_idle).
 * In lockstep it republishes every LCAC_FED_STANDBY_RETRY_S until
 * delivery moves on (the federate says what was used); in real time once
 * more at the next check.
 *
 * Why these choices (tried with three-process experiments on Cyclone
 * 0.10).  Raising the one writer's strength with dds_set_qos works
 * (OWNERSHIP_STRENGTH is changeable and the readers apply it), but the new
 * value travels with the writer's discovery data, apart from the samples:
 * in a kill test the first republished frame was still dropped and only the
 * next frame's copy was taken (a 67 ms gap, one frame late).  The takeover
 * writer has no discovery in the way.  A short MANUAL_BY_TOPIC lease on
 * the owned writers flips ownership on every late frame of a loaded host,
 * and the standby would still have to learn when it ran out to republish
 * the frames dropped meanwhile: the watch knows at once.
 *
 * A primary that was only slow, not dead: the standby takes over all the
 * same and keeps the outputs (its samples carry the values the primary
 * computes for that tick in lockstep, its own computation on its own
 * inputs in real time; readers keep one sample per tick); the primary's
 * later samples are dropped by the readers.  On this loaded 2-core machine
 * that happens now and then (logged; counted in takeovers).  Handing
 * ownership back (the takeover writer unregistering its instance, which
 * Cyclone 0.10 honours in a three-process experiment) was tried and taken
 * out: under takeover/hand-back churn on the loaded host the recorder lost
 * a few ticks of OverlandForces and CraftState (600 rows became 596-599),
 * cause not found.
 *
 * Measured (bash tests/deploy/test_standby_realtime.sh, hover in real
 * time, SIGKILL of the primary past tick 1500, load average 7 to 20 from
 * other work on the machine): before, the largest interval between
 * consecutive OverlandForces ticks' first writes was 1011 ms (30 frames
 * without forces); now 53 to 56 ms for overland (0 frames used older
 * forces; 67 ms and one frame with dds_set_qos) and 42 to 76 ms for
 * motion's CraftState, 0 frames of overland with an older state (motion
 * writes a frame's state early, right after the forces, so the gap to the
 * takeover at 0.25 into the state's frame can exceed two frames of wall
 * time while every consumer still has it within its budget).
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
/* A tick seen from the primary beyond this standby's newest by more than
 * this is no tick of the run (a rogue's): ignored (ticks: 64 frames). */
#define LCAC_FED_STANDBY_HORIZON (LCAC_FED_STANDBY_FRAMES * 5LL)
/* The writers a standby writes with once it has taken over (strength 30). */
#define LCAC_FED_STANDBY_TAKEOVER_PROFILE "lcac::forces_owned_takeover"
/* Real time: where in its frame a standby gives up waiting for the
 * primary's output (fractions of a 30 Hz frame after its own release):
 * overland's forces(T) by 0.7 of frame T (motion waits to 0.8), motion's
 * state(T) by 0.1 of frame T (media waits to 0.3, overland to 0.6). */
#define LCAC_FED_STANDBY_DEADLINE_OVERLAND 0.70
#define LCAC_FED_STANDBY_DEADLINE_MOTION 0.25

typedef struct lcac_fed_standby_writer {
    dds_entity_t writer;
    dds_entity_t watch;                       /* a reader of the writer's topic */
    dds_entity_t takeover;                    /* the same topic, LCAC_FED_STANDBY_TAKEOVER_PROFILE */
    dds_instance_handle_t self, self_takeover; /* both writers' handles (own samples) */
    long long seen;                           /* newest tick seen from another writer; -1 */
    long long newest;                         /* newest tick written here; 0 before */
    size_t sample_size, tick_offset;
    unsigned char *ring;                      /* LCAC_FED_STANDBY_FRAMES samples */
    unsigned char *scratch;                   /* one sample, to take into */
    long long tick[LCAC_FED_STANDBY_FRAMES];  /* -1 empty */
    long long from;                           /* republished after this tick; -1 */
} lcac_fed_standby_writer;

typedef struct lcac_fed_standby {
    lcac_fed *fed;
    int is_standby;                 /* 0: the primary (the rest is idle) */
    int realtime;                   /* --mode realtime */
    char primary[LCAC_FED_NAME_LEN];
    lcac_fed_standby_writer w[LCAC_FED_STANDBY_WRITERS];
    int nw;
    dds_entity_t waitset;           /* wakes a check when a watch holds samples */
    long long delivered;            /* lockstep: the last tick known used; -1 none */
    long long delivered_at_republish;
    double republished_s;           /* when last republished; < 0 never */
    int owner;                      /* taken over: writes with the takeover writers */
    int confirmed;                  /* lockstep: delivery moved on; real time: republished twice */
    long long takeover_tick;        /* the tick the check found missing; -1: by liveliness */
    long long republished;          /* samples republished */
    long long takeovers;            /* at most one, then it owns the outputs */
    double peers_polled_s;          /* the peers' table refreshed (monotonic s) */
} lcac_fed_standby;

/* How a federate of a role with outputs to take over was started. */
typedef struct lcac_fed_standby_options {
    int standby;                        /* --standby */
    char primary[LCAC_FED_NAME_LEN];    /* --primary NAME; default: the role */
} lcac_fed_standby_options;

/* Take --standby and --primary NAME out of argv (before lcac_fed_parse_args):
 * 0, or -1 when --primary has no value (message on stderr, prog named). */
int lcac_fed_take_standby_options(int *argc, char **argv, const char *prog, const char *role,
                                  lcac_fed_standby_options *out);

/* The --help lines of those options. */
#define LCAC_FED_STANDBY_USAGE                                                                    \
    "  --standby       a hot standby (weaker ownership strength) of the primary:\n"               \
    "                  takes over its outputs when it is lost; give it its own --name\n"          \
    "  --primary NAME  the primary's instance name (default: the role)\n"

/* is_standby 0: every call below does nothing. */
void lcac_fed_standby_init(lcac_fed_standby *sb, lcac_fed *f, int is_standby,
                           const char *primary_name);
void lcac_fed_standby_destroy(lcac_fed_standby *sb);

/* Keep the samples written by writer (their tick at tick_offset) and
 * watch its topic with a reader of profile (the writer's own owned
 * profile): 0, or -1 with a message in err (out of memory, too many
 * writers, the reader). */
int lcac_fed_standby_add_writer(lcac_fed_standby *sb, dds_entity_t writer, const char *profile,
                                size_t sample_size, size_t tick_offset, char *err,
                                size_t err_size);

/* Write sample with writer and keep it: the dds_write return code. */
dds_return_t lcac_fed_standby_write(lcac_fed_standby *sb, dds_entity_t writer, const void *sample);

/* Lockstep: the federate learnt that its output of tick was used, so
 * delivery moved on after a takeover (in real time a step goes on with an
 * older input, so this is ignored there). */
void lcac_fed_standby_delivered(lcac_fed_standby *sb, long long tick);

/* Real time, once this standby's output of tick is written: wait until
 * every watched writer's primary sample of tick came, or deadline_s
 * (CLOCK_MONOTONIC s); if one has not, take over.  Lockstep: nothing. */
void lcac_fed_standby_check(lcac_fed_standby *sb, long long tick, double deadline_s);

/* Called every frame and while waiting (lcac_fed_set_idle): when the
 * primary is lost, take over; in lockstep republish until delivery moves on. */
void lcac_fed_standby_idle(void *sb);

/* One log line: takeovers, whether it owns the outputs at the
 * end and the tick of its last takeover (the takeovers' own lines stop
 * after 10).  Before the federate resigns. */
void lcac_fed_standby_report(const lcac_fed_standby *sb);

#endif
