/*
 * motion.c - the motion federate (motion.h): the craft's 6-DOF equations
 * of motion (core/src/motion.c, CVODE) behind the federation's topics.
 *
 * Its place in a frame (federates/README.md, the schedule): state(T) goes
 * out to overland, visual, media and propulsion; overland answers with
 * its forces(T), propulsion with its forces(T); motion adds them exactly
 * as lcac-sim does (overland total, then thrust, lcac_vec3_accumulate),
 * holds the sum over the frame and integrates state(T) -> state(T + 5)
 * with lcac_motion_step.  The frame's critical path is therefore
 * state(T) -> overland -> forces(T) -> motion -> state(T + 5).
 *
 * CVODE is re-initialised every frame (motion.h), so state(T + 5) is a
 * pure function of state(T), the wrench, the mass properties and dt: the
 * lockstep federation equals lcac-sim bit for bit, and so does a standby
 * that computes the same frame.  The same is why one integrator serves
 * every craft of a --craft-count set: each frame steps craft after craft,
 * each from its own state and mass properties (motion_craft).
 *
 *   reads      InitialConditions (static data; the trim: state(0))
 *              WeightBalance     (static data; the mass properties)
 *              OverlandForces(T), PropulsionForces(T) (exact ticks)
 *   publishes  CraftState(0) = the initial state, then CraftState(T + 5)
 *              for T < the last frame (forces_owned_primary)
 *
 * Real time: state(T + 5) is computed in frame T but published at the
 * release of T + 5 (emit_state), not at the end of frame T's chain: the
 * state of a time does not go out before that time, and overland,
 * released at T + 5 too, computes forces(T + 5) as soon as state(T + 5)
 * and fan flow(T + 5) arrive, so a frame's chain runs right after its
 * release (state -> forces well under 1 ms, tests/bench/bench_realtime.sh)
 * instead of straddling two releases.  The values are those of lockstep,
 * which publishes at once (no release to wait for).  A FREEZE at F shows
 * the held state(F) while frozen (motion_frozen).
 */
#include "motion.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fed_world.h"
#include "fed_batch.h"
#include "fed_frames.h"
#include "fed_fom.h"
#include "fed_input.h"
#include "fed_run.h"
#include "fed_standby.h"
#include "fom.h"
#include "fom_checks.h"
#include "lcac/vec3.h"
#include "lcac/motion.h"
#include "lcac/media.h"
#include "world.h"

const char lcac_motion_usage[] =
    "The motion federate reads the initial conditions, the weight and balance\n"
    "and each frame's overland and propulsion forces, and publishes the craft\n"
    "state of each frame.\n" LCAC_FED_STANDBY_USAGE;

/* One craft of the set: its mass properties, initial and current state. */
typedef struct motion_craft {
    lcac_mass_props mass;
    lcac_craft_state initial; /* the initial conditions' state: state(0), and state(R) of a reset */
    lcac_craft_state state;   /* the state of the frame being run */
    lcac_craft_state held;    /* real time: state(held_tick), out at held_tick's release */
} motion_craft;

typedef struct motion_fed {
    const lcac_fed_options *o;
    lcac_fed *fed;
    lcac_world world;          /* the craft, the types, the scenario, its frames */
    motion_craft *crafts;     /* o->craft_count, allocated once at the start */
    int ncraft;
    lcac_motion *motion;
    lcac_fed_input ic, weight, overland, thrust;
    int inputs_made;
    dds_entity_t state_writer;
    lcac_fed_run run;
    lcac_fed_standby sb;      /* a standby's kept states (fed_standby.h) */
    lcac_fed_batch batch;     /* many craft: a frame's states in few packets (fed_batch.h) */
    const char *writer_profile;
    double release_s;  /* when the current frame was released (monotonic s) */
    long long held_tick;    /* real time: the tick of every craft's held state; -1 none */
} motion_fed;

/* A frame input of craft k (lcac_fed_input_frame_k) with this federate's budget. */
static const void *frame_input(motion_fed *m, lcac_fed_input *in, int k, long long tick,
                               char *err, size_t err_size)
{
    const double budget_end_s =
        m->release_s + LCAC_FED_BUDGET_MOTION * LCAC_FRAME_TICKS / (double)LCAC_TICKS_PER_S;
    return lcac_fed_input_frame_k(in, k, tick, m->o->mode, budget_end_s, m->o->timeout_s, err,
                                  err_size);
}

static void report_counters(motion_fed *m, int final)
{
    lcac_fed_input *const ins[] = {&m->ic, &m->weight, &m->overland, &m->thrust};
    lcac_fed_inputs_report(m->fed, ins, (int)(sizeof ins / sizeof ins[0]), final);
}

/* ---- setup ----------------------------------------------------------------- */

static int load_models(motion_fed *m, char *err, size_t err_size)
{
    if (lcac_fed_world_load(&m->world, m->o, err, err_size) != 0)
        return -1;
    m->motion = lcac_motion_new();
    if (!m->motion) {
        snprintf(err, err_size, "cannot create the CVODE integrator");
        return -1;
    }
    return 0;
}

static int make_endpoints(motion_fed *m, char *err, size_t err_size)
{
    /* its inputs (fom_topics.h), in the order report_counters lists them */
    lcac_fed_input *const in[] = {&m->ic, &m->weight, &m->overland, &m->thrust};
    const dds_topic_descriptor_t *const topics[] = {
        &lcac_fom_InitialConditions_desc, &lcac_fom_WeightBalance_desc,
        &lcac_fom_OverlandForces_desc, &lcac_fom_PropulsionForces_desc};
    if (lcac_fed_inputs_open(in, topics, 4, m->fed, m->o->craft_id, &m->inputs_made, err,
                             err_size) != 0)
        return -1;
    lcac_fed_batch_init(&m->batch, m->ic.reader, m->ncraft);
    lcac_fed_batch_writers(&m->batch, 1);
    m->state_writer = lcac_fed_open_writer(m->fed, &lcac_fom_CraftState_desc,
                                           LCAC_TOPIC_CRAFT_STATE, m->writer_profile, err,
                                           err_size);
    lcac_fed_batch_writers(&m->batch, 0);
    if (m->state_writer < 0)
        return -1;
    return lcac_fed_standby_add_writer(&m->sb, m->state_writer, m->writer_profile,
                                       sizeof(lcac_fom_CraftState),
                                       offsetof(lcac_fom_CraftState, tick), err, err_size);
}

/* Every role motion reads from, and every role reading CraftState: the
 * state is volatile, so state(0) must not go out before they listen. */
/* overland, propulsion, visual, media, the scenario's pilot, the recorder */
#define MOTION_STATE_READERS (5 + LCAC_FED_RECORDER_READERS)

static int publish_state(motion_fed *m, int k, const lcac_craft_state *s, long long tick,
                         char *err, size_t err_size)
{
    lcac_fom_CraftState out;
    lcac_fed_state_to_fom(s, m->o->craft_id + k, tick, &out);
    const dds_return_t rc = lcac_fed_standby_write(&m->sb, m->state_writer, &out);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "writing %s at tick %lld: %s", LCAC_TOPIC_CRAFT_STATE, tick,
                 dds_strretcode(rc));
        return -1;
    }
    lcac_fed_batch_craft_done(&m->batch);
    return 0;
}

/* Motion's output state(tick), computed in the frame before tick: in
 * lockstep published now, in real time held for tick's release
 * (publish_held), so that it does not go out before its time. */
static int emit_state(motion_fed *m, int k, const lcac_craft_state *s, long long tick,
                      char *err, size_t err_size)
{
    if (m->o->mode != LCAC_FED_REALTIME)
        return publish_state(m, k, s, tick, err, err_size);
    m->crafts[k].held = *s;
    m->held_tick = tick;
    return 0;
}

/* Real time, at the release of tick (or frozen at it): the held state(tick) out. */
static int publish_held(motion_fed *m, long long tick, char *err, size_t err_size)
{
    if (m->held_tick != tick)
        return 0;
    m->held_tick = -1;
    for (int k = 0; k < m->ncraft; k++)
        if (publish_state(m, k, &m->crafts[k].held, tick, err, err_size) != 0)
            return -1;
    lcac_fed_batch_end(&m->batch); /* this frame's steps wait for what they cause */
    return 0;
}

/* Frozen before releasing tick: the state at the freeze is the one shown
 * while frozen (the test of a freeze expects it, and so does a display). */
static void motion_frozen(void *ctx, long long tick)
{
    motion_fed *m = ctx;
    char err[256];
    if (publish_held(m, tick, err, sizeof err) != 0)
        lcac_fed_log_at(m->fed, LCAC_LOG_ERROR, "frozen at tick %lld: %s", tick, err);
}

/* ---- the frames ------------------------------------------------------------ */

/* One step of craft k T -> T + 5 from state(T), published and kept. */
static int step(motion_fed *m, int k, long long T, char *err, size_t err_size)
{
    lcac_craft_state *s = &m->crafts[k].state;
    const lcac_fom_OverlandForces *of = frame_input(m, &m->overland, k, T, err, err_size);
    if (!of)
        return -1;
    lcac_fed_standby_delivered(&m->sb, T); /* overland(T) read state(T) */
    const lcac_fom_PropulsionForces *pf = frame_input(m, &m->thrust, k, T, err, err_size);
    if (!pf)
        return -1;
    if (of->status != 0) {
        const char *why = of->status == LCAC_MEDIA_STOP_OFF_DATABASE ? "the craft reached the "
                                                                       "terrain database's edge"
                          : of->status == LCAC_MEDIA_STOP_WATER ? "the craft reached water"
                                                                : "overland refused its step";
        snprintf(err, err_size, "tick %lld: %s (overland status %d); the run stops here, as "
                 "lcac-sim does", T, why, (int)of->status);
        return -1;
    }
    lcac_wrench applied;
    memcpy(applied.force_body_lbf, of->force_body_lbf, sizeof applied.force_body_lbf);
    memcpy(applied.moment_body_ftlbf, of->moment_body_ftlbf, sizeof applied.moment_body_ftlbf);
    lcac_vec3_accumulate(applied.force_body_lbf, pf->force_body_lbf);
    lcac_vec3_accumulate(applied.moment_body_ftlbf, pf->moment_body_ftlbf);
    const double dt_s = (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S;
    lcac_craft_state next;
    const int rc = lcac_motion_step(m->motion, &m->crafts[k].mass, &applied, dt_s, s, &next);
    if (rc != 0) {
        snprintf(err, err_size, "tick %lld: craft %d: the equations of motion failed (%d)", T,
                 m->o->craft_id + k, rc);
        return -1;
    }
    *s = next;
    return emit_state(m, k, s, T + LCAC_FRAME_TICKS, err, err_size);
}

/*
 * The frames T = 0, 5, ... to the run's end (fed_run.h).  Motion's output
 * of frame T is state(T + 5): when a RESET is scheduled at T + 5 that
 * output is the initial state instead of a step, so every federate's frame
 * R starts from the initial conditions as frame 0 did.
 */
/* SAVE before frame tick: every craft's state of tick tick, in craft
 * order (motion's only memory: CVODE starts afresh every frame). */
static int save_state(void *ctx, FILE *f, long long tick)
{
    motion_fed *m = ctx;
    (void)tick;
    for (int k = 0; k < m->ncraft; k++)
        if (lcac_fed_save_put(f, &m->crafts[k].state, sizeof m->crafts[k].state) != 0)
            return -1;
    return 0;
}

static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    motion_fed *m = ctx;
    (void)from_tick;
    (void)at_tick;
    for (int k = 0; k < m->ncraft; k++)
        if (lcac_fed_save_get(f, &m->crafts[k].state, sizeof m->crafts[k].state) != 0)
            return -1;
    return 0;
}

static const lcac_fed_run_hooks motion_hooks = {save_state, restore_state};

/* A RESTORE at next: state(next) of every craft is its saved state. */
static int restore_frame(motion_fed *m, FILE *saved, long long next, long long from, char *err,
                         size_t err_size)
{
    int bad = 0;
    for (int k = 0; k < m->ncraft && !bad; k++)
        bad = lcac_fed_save_get(saved, &m->crafts[k].state, sizeof m->crafts[k].state) != 0 ||
              emit_state(m, k, &m->crafts[k].state, next, err, err_size) != 0;
    fclose(saved);
    if (bad)
        snprintf(err, err_size, "RESTORE at tick %lld: the saved state of tick %lld "
                 "could not be read or published", next, from);
    return bad ? -1 : 0;
}

/* Frame T after its release: the held state out first (and state(0) at
 * the run's start, sent at once: frame 0's steps wait for what it causes),
 * the standby's check, then the next state: a RESTORE's or a RESET's at
 * T + 5, else every craft's step, craft after craft. */
static int motion_frame(void *ctx, long long T, double release_s, char *err, size_t err_size)
{
    motion_fed *m = ctx;
    m->release_s = release_s;
    lcac_fed_batch_begin(&m->batch);
    if (publish_held(m, T, err, err_size) != 0)
        return -1;
    for (int k = 0; T == 0 && k < m->ncraft; k++)
        if (publish_state(m, k, &m->crafts[k].state, 0, err, err_size) != 0)
            return -1;
    if (T == 0)
        lcac_fed_batch_end(&m->batch);
    if (T > 0) /* a standby in real time: the primary's state(T) by 0.25 of frame T */
        lcac_fed_standby_check(&m->sb, T, m->release_s + LCAC_FED_STANDBY_DEADLINE_MOTION *
                                              LCAC_FRAME_TICKS / (double)LCAC_TICKS_PER_S);
    const long long next = T + LCAC_FRAME_TICKS;
    long long from = -1;
    FILE *saved = lcac_fed_run_restore_at(&m->run, next, &from);
    if (saved) {
        if (restore_frame(m, saved, next, from, err, err_size) != 0)
            return -1;
    } else if (lcac_fed_run_reset_at(&m->run, next)) {
        for (int k = 0; k < m->ncraft; k++) {
            m->crafts[k].state = m->crafts[k].initial;
            if (emit_state(m, k, &m->crafts[k].state, next, err, err_size) != 0)
                return -1;
        }
    } else if (next < m->run.end) {
        for (int k = 0; k < m->ncraft; k++) /* craft after craft, in the same frame */
            if (step(m, k, T, err, err_size) != 0)
                return -1;
    }
    lcac_fed_batch_end(&m->batch);
    return 0;
}

static void report(void *ctx, int last)
{
    report_counters(ctx, last);
}

static int run_frames(motion_fed *m, char *err, size_t err_size)
{
    lcac_fed_run_set_hooks(&m->run, &motion_hooks, m);
    const lcac_fed_frames frames = {
        .fed = m->fed, .run = &m->run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
        .budget = LCAC_FED_BUDGET_MOTION, .ncraft = m->ncraft, .batch = &m->batch, .ctx = m,
        .frozen = motion_frozen, .frame = motion_frame, .report = report,
        .ack = {m->state_writer}, .nack = 1};
    return lcac_fed_frames_run(&frames, err, err_size);
}

static int run(motion_fed *m, char *err, size_t err_size)
{
    if (load_models(m, err, err_size) != 0 || make_endpoints(m, err, err_size) != 0)
        return -1;
    lcac_fed_set_state(m->fed, lcac_fom_READY, 0);
    if (lcac_fed_wait_all_joined(m->fed, m->o->timeout_s, err, err_size) != 0 ||
        lcac_fed_wait_matched(m->fed, m->state_writer, LCAC_TOPIC_CRAFT_STATE,
                              MOTION_STATE_READERS, m->o->timeout_s, err, err_size) != 0)
        return lcac_fed_should_stop(m->fed) ? 0 : -1;
    for (int k = 0; k < m->ncraft; k++) {
        motion_craft *c = &m->crafts[k];
        const lcac_fom_InitialConditions *ic =
            lcac_fed_input_static_k(&m->ic, k, m->o->timeout_s, err, err_size);
        if (!ic)
            return lcac_fed_should_stop(m->fed) ? 0 : -1;
        lcac_fed_state_from_fom(&ic->state, &c->initial);
        c->state = c->initial;
        const lcac_fom_WeightBalance *w =
            lcac_fed_input_static_k(&m->weight, k, m->o->timeout_s, err, err_size);
        if (!w)
            return lcac_fed_should_stop(m->fed) ? 0 : -1;
        lcac_fed_mass_from_fom(w, &c->mass);
    }
    if (lcac_fed_run_start(&m->run, m->fed, m->world.frames * LCAC_FRAME_TICKS, m->o->timeout_s, err,
                           err_size) != 0)
        return lcac_fed_should_stop(m->fed) ? 0 : -1;
    lcac_fed_set_state(m->fed, lcac_fom_RUNNING, 0);
    return run_frames(m, err, err_size);
}

static void motion_fed_free(motion_fed *m)
{
    lcac_fed_input *ins[] = {&m->ic, &m->weight, &m->overland, &m->thrust};
    for (int i = 0; i < m->inputs_made; i++)
        lcac_fed_input_destroy(ins[i]);
    lcac_motion_free(m->motion);
    free(m->crafts);
    lcac_fed_standby_destroy(&m->sb);
    lcac_world_destroy(&m->world);
    free(m);
}

int lcac_motion_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    const lcac_fed_standby_options sb = {0, "motion"};
    return lcac_motion_federate_with(o, &sb, err, err_size);
}

int lcac_motion_federate_with(const lcac_fed_options *o, const lcac_fed_standby_options *sb,
                              char *err, size_t err_size)
{
    motion_fed *m = calloc(1, sizeof *m);
    if (!m) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    m->o = o;
    m->ncraft = o->craft_count > 0 ? o->craft_count : 1;
    m->crafts = calloc((size_t)m->ncraft, sizeof *m->crafts);
    if (!m->crafts || (sb->standby && m->ncraft > 1)) {
        snprintf(err, err_size, m->crafts ? "a hot standby runs one craft (--craft-count 1)"
                                          : "out of memory");
        motion_fed_free(m);
        return -1;
    }
    m->held_tick = -1;
    m->writer_profile = sb->standby ? "lcac::forces_owned_standby" : "lcac::forces_owned_primary";
    m->fed = lcac_fed_join(o, err, err_size);
    if (!m->fed) {
        motion_fed_free(m);
        return -1;
    }
    lcac_fed_standby_init(&m->sb, m->fed, sb->standby, sb->primary);
    lcac_fed_set_idle(m->fed, lcac_fed_standby_idle, &m->sb);
    if (sb->standby)
        lcac_fed_log(m->fed, "hot standby of '%s'", sb->primary);
    const int rc = run(m, err, err_size);
    if (rc != 0)
        lcac_fed_log_at(m->fed, LCAC_LOG_ERROR, "%s", err);
    lcac_fed_standby_report(&m->sb);
    lcac_fed_resign(m->fed);
    motion_fed_free(m);
    return rc;
}
