/*
 * scenario.c - the scenario federate (scenario.h).
 *
 * Data flow, per frame T = 0, 5, ..., 5 (frames - 1):
 *   CraftState(T - 5) from motion (T = 0: the initial state, as lcac-sim's
 *   state_prev) -> the scenario's timeline at T plus the pilot's heading
 *   and track holds (pilot.h: the pilot acts on the frame before, so the
 *   controls add no step to a frame's critical path) -> PilotControls(T).
 * Before the first frame: the ground and the mass properties -> the
 * initial conditions (lcac_initial_conditions, initial.h) -> InitialConditions.
 */
#include "scenario.h"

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
#include "instructor.h"
#include "fom.h"
#include "lcac/pilot.h"
#include "lcac/weight.h"
#include "initial.h"
#include "world.h"

/* Lockstep: frame T waits for every recorder, every DIS gateway and every
 * entity view to have taken tick T - LCAC_FED_RECORDER_LAG_TICKS
 * (fed_run.h): a reader off the path further behind (300 craft, a recorder
 * not real time beside SCHED_FIFO federates) would lose samples.  Each
 * publishes its tick every 8 frames (40 ticks, recorder.c,
 * dis_federate.c, entity.c), so one that keeps up never holds a frame
 * back. */
#define SCENARIO_WAIT_REPORT_S 2.0 /* a wait for a reader is logged every 2 s */
static const char *const WAITED_ROLES[] = {"recorder", "dis", "entity"};
#define N_WAITED_ROLES (sizeof WAITED_ROLES / sizeof WAITED_ROLES[0])

/* ---- the federate's parts ---------------------------------------------- */

typedef struct scenario_fed {
    const lcac_fed_options *o;
    lcac_fed *f;
    lcac_world world;                    /* the craft, the types, the scenario, its frames */
    lcac_initial ic;
    lcac_fed_input state_in;
    int have_state_in;
    dds_entity_t ic_writer, controls_writer; /* controls_writer 0: an external pilot */
    lcac_fed_run run;
    lcac_instructor instructor;
    lcac_scenario_fed_options so;
    /* per craft of the set (o->craft_count, allocated once): state(T - 5)
     * for its pilot; the initial state at the first frame.  Every craft
     * flies the same scenario from the same initial conditions. */
    lcac_craft_state *prev;
    int ncraft;
    lcac_fed_batch batch;    /* many craft: a frame's controls in few packets (fed_batch.h) */
    long long restored_tick; /* a RESTORE's frame: prev from the save; -1 none */
    int given_up[N_WAITED_ROLES]; /* a reader of WAITED_ROLES stuck for the timeout */
} scenario_fed;

/* Load the scenario and compute its initial conditions (as lcac_sim_init). */
static int load_and_trim(scenario_fed *s, char *err, size_t err_size)
{
    if (lcac_fed_world_load(&s->world, s->o, err, err_size) != 0)
        return -1;
    lcac_mass_props mass;
    if (lcac_scenario_mass(&s->world.craft, &s->world.scenario, &mass, err, err_size) != 0)
        return -1;
    lcac_ground ground;
    if (lcac_ground_build(&s->world.scenario, &ground, err, err_size) != 0)
        return -1;
    const int rc = lcac_initial_conditions(&s->world.craft, &s->world.scenario, &ground, &mass,
                                           &s->ic, err, err_size);
    lcac_ground_destroy(&ground);
    return rc;
}

static int make_entities(scenario_fed *s, char *err, size_t err_size)
{
    s->ic_writer = lcac_fed_open_writer(s->f, &lcac_fom_InitialConditions_desc,
                                        LCAC_TOPIC_INITIAL_CONDITIONS, "lcac::static_data", err,
                                        err_size);
    if (s->ic_writer < 0)
        return -1;
    lcac_fed_batch_init(&s->batch, s->ic_writer, s->ncraft); /* the initial conditions: unbatched */
    lcac_fed_batch_writers(&s->batch, 1);
    if (!s->so.external_pilot)
        s->controls_writer = lcac_fed_open_writer(s->f, &lcac_fom_PilotControls_desc,
                                              LCAC_TOPIC_PILOT_CONTROLS, "lcac::state_30hz", err,
                                              err_size);
    lcac_fed_batch_writers(&s->batch, 0);
    if (s->controls_writer < 0)
        return -1;
    if (lcac_fed_input_open(&s->state_in, s->f, &lcac_fom_CraftState_desc, s->o->craft_id, err,
                            err_size) != 0)
        return -1;
    s->have_state_in = 1;
    return 0;
}

/* InitialConditions of every craft of the set (one instance each). */
static int publish_initial(scenario_fed *s, char *err, size_t err_size)
{
    for (int k = 0; k < s->ncraft; k++) {
        lcac_fom_InitialConditions m;
        memset(&m, 0, sizeof m);
        m.craft_id = s->o->craft_id + k;
        lcac_fed_state_to_fom(&s->ic.state, m.craft_id, 0, &m.state);
        memcpy(m.p_cushion_psf, s->ic.p_psf, sizeof m.p_cushion_psf);
        m.p_bag_psf = s->ic.p_bag_psf;
        m.fan_speed_rpm = s->ic.fan_speed_rpm;
        const dds_return_t rc = dds_write(s->ic_writer, &m);
        if (rc != DDS_RETCODE_OK) {
            snprintf(err, err_size, "writing %s of craft %d: %s", LCAC_TOPIC_INITIAL_CONDITIONS,
                     (int)m.craft_id, dds_strretcode(rc));
            return -1;
        }
    }
    return 0;
}

/* controls(T) from state(T - 5), exactly as lcac_sim_frame; the timeline's
 * time is the scenario's (it restarts at a reset). */
static void controls_at(const scenario_fed *s, long long T, const lcac_craft_state *prev,
                        lcac_controls *c)
{
    const lcac_scenario *sc = &s->world.scenario;
    lcac_scenario_controls_at(sc, (double)lcac_fed_run_scenario_tick(&s->run, T) / LCAC_TICKS_PER_S,
                              c);
    if (sc->heading_hold)
        lcac_pilot_hold_heading(prev, sc->heading_hold_rad, c);
    if (sc->heading_hold && sc->track_hold)
        lcac_pilot_hold_track(prev, sc->start_north_ft, sc->start_east_ft, sc->heading_hold_rad,
                              s->world.craft.bow_thruster_max_lbf, c);
}

static int publish_controls(scenario_fed *s, int k, long long T, const lcac_controls *c,
                            char *err, size_t err_size)
{
    lcac_fom_PilotControls m;
    memset(&m, 0, sizeof m);
    m.craft_id = s->o->craft_id + k;
    m.tick = T;
    m.lift_throttle = c->lift_throttle;
    memcpy(m.prop_pitch, c->prop_pitch, sizeof m.prop_pitch);
    memcpy(m.bow_thrust, c->bow_thrust, sizeof m.bow_thrust);
    memcpy(m.bow_azimuth_rad, c->bow_azimuth_rad, sizeof m.bow_azimuth_rad);
    m.rudder_deg = c->rudder_deg;
    const dds_return_t rc = dds_write(s->controls_writer, &m);
    if (rc != DDS_RETCODE_OK) {
        snprintf(err, err_size, "writing %s tick %lld: %s", LCAC_TOPIC_PILOT_CONTROLS, T,
                 dds_strretcode(rc));
        return -1;
    }
    lcac_fed_batch_craft_done(&s->batch);
    return 0;
}

static void report_counters(scenario_fed *s)
{
    lcac_fed_input *const ins[] = {&s->state_in};
    lcac_fed_inputs_report(s->f, ins, 1, 0);
}

/* state(T - 5) of craft k for frame T (the initial state at the run's first frame). */
static int state_before(scenario_fed *s, int k, long long T, double release_s, char *err,
                        size_t err_size)
{
    if (T <= s->run.origin) {
        s->prev[k] = s->ic.state;
        return 0;
    }
    const lcac_fom_CraftState *st = lcac_fed_input_frame_k(
        &s->state_in, k, T - LCAC_FRAME_TICKS, s->o->mode,
        release_s + LCAC_FED_BUDGET_SCENARIO * LCAC_FRAME_TICKS / (double)LCAC_TICKS_PER_S,
        s->o->timeout_s, err, err_size);
    if (!st)
        return -1;
    lcac_fed_state_from_fom(st, &s->prev[k]);
    return 0;
}

/* SAVE before frame tick: the state each craft's pilot acts on at tick. */
static int save_state(void *ctx, FILE *f, long long tick)
{
    scenario_fed *s = ctx;
    for (int k = 0; k < s->ncraft; k++) {
        char err[256];
        if (state_before(s, k, tick, lcac_fed_monotonic_s(), err, sizeof err) != 0) {
            lcac_fed_log_at(s->f, LCAC_LOG_ERROR, "SAVE: %s", err);
            return -1;
        }
        if (lcac_fed_save_put(f, &s->prev[k], sizeof s->prev[k]) != 0)
            return -1;
    }
    return 0;
}

static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    scenario_fed *s = ctx;
    (void)from_tick;
    for (int k = 0; k < s->ncraft; k++)
        if (lcac_fed_save_get(f, &s->prev[k], sizeof s->prev[k]) != 0)
            return -1;
    s->restored_tick = at_tick;
    return 0;
}

static const lcac_fed_run_hooks scenario_hooks = {save_state, restore_state};

/* Lockstep: hold frame T until the readers of role WAITED_ROLES[i] are
 * close enough behind (LCAC_FED_RECORDER_LAG_TICKS).  One stuck for the
 * timeout is logged and no longer waited for, as one that died: the run
 * goes on without it. */
static int wait_for_role(scenario_fed *s, size_t i, long long T, char *err, size_t err_size)
{
    const char *role = WAITED_ROLES[i];
    const long long need = T - LCAC_FED_RECORDER_LAG_TICKS;
    for (double waited_s = 0.0; !s->given_up[i]; waited_s += SCENARIO_WAIT_REPORT_S) {
        const double left_s = s->o->timeout_s - waited_s;
        long long at = -1;
        const int rc = lcac_fed_wait_role_tick(
            s->f, role, need, left_s < SCENARIO_WAIT_REPORT_S ? left_s : SCENARIO_WAIT_REPORT_S,
            &at, err, err_size);
        if (rc != 1)
            return rc;
        if (left_s <= SCENARIO_WAIT_REPORT_S) {
            lcac_fed_log_at(s->f, LCAC_LOG_WARNING,
                            "a %s is still at tick %lld after %.0f s (tick %lld needs %lld): "
                            "no longer waited for", role, at, s->o->timeout_s, T, need);
            s->given_up[i] = 1;
            return 0;
        }
        lcac_fed_log_at(s->f, LCAC_LOG_WARNING,
                        "waiting %.0f s for a %s at tick %lld (tick %lld needs %lld)",
                        waited_s + SCENARIO_WAIT_REPORT_S, role, at, T, need);
    }
    return 0;
}

static int wait_recorders(void *ctx, long long T, char *err, size_t err_size)
{
    scenario_fed *s = ctx;
    if (s->o->mode != LCAC_FED_LOCKSTEP)
        return 0;
    for (size_t i = 0; i < N_WAITED_ROLES; i++) {
        const int rc = wait_for_role(s, i, T, err, err_size);
        if (rc != 0)
            return rc;
    }
    return 0;
}

/* Frame T: state(T - 5) of every craft (the initial state at the run's
 * first frame and at a reset), the instructor's commands now due, then
 * each craft's PilotControls(T), the same scenario's pilot for each. */
static int scenario_frame(void *ctx, long long T, double release_s, char *err, size_t err_size)
{
    scenario_fed *s = ctx;
    for (int k = 0; k < s->ncraft && T != s->restored_tick; k++)
        if (state_before(s, k, T, release_s, err, err_size) != 0)
            return -1;
    if (lcac_instructor_frame(&s->instructor, T, err, err_size) != 0)
        return -1;
    lcac_fed_batch_begin(&s->batch);
    for (int k = 0; k < s->ncraft; k++) {
        lcac_controls c;
        controls_at(s, T, &s->prev[k], &c);
        if (s->controls_writer > 0 && publish_controls(s, k, T, &c, err, err_size) != 0)
            return -1;
    }
    lcac_fed_batch_end(&s->batch);
    return 0;
}

static void scenario_frozen(void *ctx, long long tick)
{
    scenario_fed *s = ctx;
    lcac_instructor_frozen(&s->instructor, tick);
}

static void report(void *ctx, int last)
{
    if (!last)
        report_counters(ctx);
}

/* The frames to the run's end (fed_run.h).  0, or -1 with err (an input
 * timed out, a write failed, a peer refused). */
static int run_frames(scenario_fed *s, char *err, size_t err_size)
{
    s->restored_tick = -1;
    lcac_fed_run_set_hooks(&s->run, &scenario_hooks, s);
    const lcac_fed_frames frames = {
        .fed = s->f, .run = &s->run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
        .budget = LCAC_FED_BUDGET_SCENARIO, .ncraft = s->ncraft, .batch = &s->batch, .ctx = s,
        .frozen = scenario_frozen, .before = wait_recorders, .frame = scenario_frame,
        .report = report, .ack = {s->controls_writer, s->ic_writer}, .nack = 2};
    return lcac_fed_frames_run(&frames, err, err_size);
}

static void cleanup(scenario_fed *s)
{
    if (s->have_state_in)
        lcac_fed_input_destroy(&s->state_in);
    lcac_world_destroy(&s->world);
    free(s->prev);
    lcac_fed_resign(s->f);
}

int lcac_scenario_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    const lcac_scenario_fed_options so = LCAC_SCENARIO_FED_OPTIONS_DEFAULT;
    return lcac_scenario_federate_with(o, &so, err, err_size);
}

int lcac_scenario_federate_with(const lcac_fed_options *o, const lcac_scenario_fed_options *so,
                                char *err, size_t err_size)
{
    scenario_fed s;
    memset(&s, 0, sizeof s);
    s.o = o;
    s.so = *so;
    s.ncraft = o->craft_count > 0 ? o->craft_count : 1;
    s.prev = calloc((size_t)s.ncraft, sizeof *s.prev);
    if (!s.prev) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    s.f = lcac_fed_join(o, err, err_size);
    if (!s.f) {
        free(s.prev);
        return -1;
    }
    /* the timeline flies the craft: its controls are the pilot's, and no
     * one else may claim the pilot while it runs */
    if (!s.so.external_pilot && lcac_fed_hold_role(s.f, "pilot") != 0)
        lcac_fed_log_at(s.f, LCAC_LOG_WARNING, "cannot hold the pilot role (name too long)");
    if (load_and_trim(&s, err, err_size) != 0 || make_entities(&s, err, err_size) != 0 ||
        publish_initial(&s, err, err_size) != 0) {
        cleanup(&s);
        return -1;
    }
    lcac_fed_set_state(s.f, lcac_fom_READY, 0);
    lcac_instructor_init(&s.instructor, s.f, &s.world.scenario, &s.run, o->timeout_s,
                         so->snapshot_every_s);
    /* START goes out once every role has joined and every federate's
     * control reader is matched, so that every one applies the same
     * commands (the control topic is kept for late joiners as well) */
    if (lcac_fed_wait_all_joined(s.f, o->timeout_s, err, err_size) != 0 ||
        (s.controls_writer > 0 &&
         lcac_fed_wait_matched(s.f, s.controls_writer, LCAC_TOPIC_PILOT_CONTROLS,
                               1 + LCAC_FED_RECORDER_READERS,
                               o->timeout_s, err, err_size) != 0) ||
        lcac_instructor_start(&s.instructor, err, err_size) != 0 ||
        lcac_fed_wait_matched(s.f, lcac_fed_control_writer(s.f), LCAC_TOPIC_FEDERATION_CONTROL,
                              LCAC_FED_N_ROLES, o->timeout_s, err, err_size) != 0 ||
        lcac_fed_run_start(&s.run, s.f, s.world.frames * LCAC_FRAME_TICKS,
                           o->timeout_s, err, err_size) != 0) {
        cleanup(&s);
        return -1;
    }
    lcac_fed_set_state(s.f, lcac_fom_RUNNING, 0);
    if (run_frames(&s, err, err_size) != 0) {
        cleanup(&s);
        return -1;
    }
    lcac_fed_set_state(s.f, lcac_fom_RUNNING, s.run.end - LCAC_FRAME_TICKS);
    cleanup(&s);
    return 0;
}
