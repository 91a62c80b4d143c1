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

#include "fed_batch.h"
#include "fed_fom.h"
#include "fed_input.h"
#include "fed_run.h"
#include "fed_standby.h"
#include "fom.h"
#include "fom_checks.h"
#include "lcac/vec3.h"
#include "load.h"
#include "sim.h"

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
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario scenario;
    int scenario_loaded;
    motion_craft *crafts;     /* o->craft_count, allocated once at the start */
    int ncraft;
    lcac_motion *motion;
    lcac_fed_input ic, weight, overland, thrust;
    int inputs_made;
    dds_entity_t state_writer;
    long long frames;
    lcac_fed_run run;
    lcac_fed_standby sb;      /* a standby's kept states (fed_standby.h) */
    lcac_fed_batch batch;     /* many craft: a frame's states in few packets (fed_batch.h) */
    const char *writer_profile;
    double release_s;  /* when the current frame was released (monotonic s) */
    long long held_tick;    /* real time: the tick of every craft's held state; -1 none */
} motion_fed;

/* ---- inputs and time ------------------------------------------------------- */

static void release(motion_fed *m, long long tick)
{
    lcac_fed_release_tick(m->fed, tick);
    m->release_s = lcac_fed_monotonic_s();
}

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
    if (lcac_load_craft(NULL, &m->craft, err, err_size) != 0 ||
        lcac_load_types(NULL, &m->types, err, err_size) != 0 ||
        lcac_load_scenario(m->o->scenario, &m->types, &m->scenario, err, err_size) != 0)
        return -1;
    m->scenario_loaded = 1;
    m->frames = lcac_sim_frame_count(&m->scenario);
    if (m->frames < 1) {
        snprintf(err, err_size, "scenario '%s' has no frame", m->scenario.name);
        return -1;
    }
    m->motion = lcac_motion_new();
    if (!m->motion) {
        snprintf(err, err_size, "cannot create the CVODE integrator");
        return -1;
    }
    return 0;
}

static int make_endpoints(motion_fed *m, char *err, size_t err_size)
{
    const int c = m->o->craft_id;
    if (lcac_fed_input_init(&m->ic, m->fed, &lcac_fom_InitialConditions_desc,
                            LCAC_TOPIC_INITIAL_CONDITIONS, "lcac::static_data",
                            sizeof(lcac_fom_InitialConditions), LCAC_FED_NO_OFFSET,
                            offsetof(lcac_fom_InitialConditions, craft_id), c, lcac_fed_validate_initial, err,
                            err_size) != 0)
        return -1;
    m->inputs_made = 1;
    if (lcac_fed_input_init(&m->weight, m->fed, &lcac_fom_WeightBalance_desc,
                            LCAC_TOPIC_WEIGHT_BALANCE, "lcac::static_data",
                            sizeof(lcac_fom_WeightBalance), offsetof(lcac_fom_WeightBalance, tick),
                            offsetof(lcac_fom_WeightBalance, craft_id), c, lcac_fed_validate_weight, err,
                            err_size) != 0)
        return -1;
    m->inputs_made = 2;
    if (lcac_fed_input_init(&m->overland, m->fed, &lcac_fom_OverlandForces_desc,
                            LCAC_TOPIC_OVERLAND_FORCES, "lcac::forces_owned_primary",
                            sizeof(lcac_fom_OverlandForces),
                            offsetof(lcac_fom_OverlandForces, tick),
                            offsetof(lcac_fom_OverlandForces, craft_id), c, lcac_fed_validate_overland, err,
                            err_size) != 0)
        return -1;
    m->inputs_made = 3;
    if (lcac_fed_input_init(&m->thrust, m->fed, &lcac_fom_PropulsionForces_desc,
                            LCAC_TOPIC_PROPULSION_FORCES, "lcac::state_30hz",
                            sizeof(lcac_fom_PropulsionForces),
                            offsetof(lcac_fom_PropulsionForces, tick),
                            offsetof(lcac_fom_PropulsionForces, craft_id), c, lcac_fed_validate_thrust, err,
                            err_size) != 0)
        return -1;
    m->inputs_made = 4;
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
        lcac_fed_log(m->fed, "frozen at tick %lld: %s", tick, err);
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

/* 1: the loop should end here (stop, refusal: rc in *rc), 0: go on. */
static int frame_end(motion_fed *m, long long T, int *rc, char *err, size_t err_size)
{
    lcac_fed_set_state(m->fed, lcac_fom_RUNNING, T);
    report_counters(m, 0);
    if (lcac_fed_poll_peers(m->fed, err, err_size) != 0) {
        lcac_fed_set_state(m->fed, lcac_fom_REFUSED, T);
        *rc = -1;
        return 1;
    }
    return lcac_fed_should_stop(m->fed);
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

static int run_frames(motion_fed *m, char *err, size_t err_size)
{
    lcac_fed_run_set_hooks(&m->run, &motion_hooks, m);
    for (long long T = 0;; T += LCAC_FRAME_TICKS) {
        if (lcac_fed_run_gate(&m->run, T, motion_frozen, m) == LCAC_FED_END)
            return 0;
        release(m, T);
        lcac_fed_batch_begin(&m->batch);
        if (publish_held(m, T, err, err_size) != 0)
            return -1;
        for (int k = 0; T == 0 && k < m->ncraft; k++)
            if (publish_state(m, k, &m->crafts[k].state, 0, err, err_size) != 0)
                return -1;
        if (T == 0) /* frame 0's steps wait for what state(0) causes: out with it first */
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
                    return lcac_fed_should_stop(m->fed) ? 0 : -1;
        }
        lcac_fed_batch_end(&m->batch);
        int rc = 0;
        if (frame_end(m, T, &rc, err, err_size))
            return rc;
    }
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
    if (lcac_fed_run_start(&m->run, m->fed, m->frames * LCAC_FRAME_TICKS, m->o->timeout_s, err,
                           err_size) != 0)
        return lcac_fed_should_stop(m->fed) ? 0 : -1;
    lcac_fed_set_state(m->fed, lcac_fom_RUNNING, 0);
    const int rc = run_frames(m, err, err_size);
    lcac_fed_batch_end(&m->batch); /* a frame left early: what it wrote goes out */
    report_counters(m, 1); /* before the ack wait: deadlines run on once the frames end */
    /* the last states reach their readers before the writer goes */
    const dds_return_t ack = dds_wait_for_acks(m->state_writer, DDS_SECS(5));
    if (ack != DDS_RETCODE_OK)
        lcac_fed_log(m->fed, "%s: not all readers acknowledged within 5 s (%s)",
                     LCAC_TOPIC_CRAFT_STATE, dds_strretcode(ack));
    return rc;
}

static void motion_fed_free(motion_fed *m)
{
    lcac_fed_input *ins[] = {&m->ic, &m->weight, &m->overland, &m->thrust};
    for (int i = 0; i < m->inputs_made; i++)
        lcac_fed_input_fini(ins[i]);
    lcac_motion_free(m->motion);
    free(m->crafts);
    lcac_fed_standby_fini(&m->sb);
    if (m->scenario_loaded)
        lcac_scenario_free(&m->scenario);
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
        lcac_fed_log(m->fed, "%s", err);
    lcac_fed_standby_report(&m->sb);
    lcac_fed_resign(m->fed);
    motion_fed_free(m);
    return rc;
}
