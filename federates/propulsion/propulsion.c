/*
 * propulsion.c - the propulsion federate (propulsion.h).
 *
 * Data flow, per frame T = 0, 5, ..., 5 (frames - 1):
 *   BagPressure(T - 5)  overland (T = 0: InitialConditions.p_bag_psf)
 *     -> lcac_propulsion_fan_step (fan flow at the previous bag pressure
 *        and the fan speed at T)
 *     -> FanFlow(T) for overland(T), at the frame's start;
 *   PilotControls(T)    scenario
 *   CraftState(T)       motion (the body velocity for the propellers)
 *   WeightBalance       weight (the CG, for the thrusters' moments)
 *     -> lcac_propulsion_finish_step (the thrust wrench, the fan speed
 *        advanced over the frame)
 *     -> PropulsionForces(T) for motion(T).
 * Together the two halves are lcac-sim's lcac_propulsion_step, bit for
 * bit; split, the frame's critical path is two hops (state -> overland ->
 * forces -> motion), not three, and in real time FanFlow(T) and
 * CraftState(T) both go out at T's release: state -> forces is one hop.
 * The fan speed is this federate's memory, started from
 * InitialConditions.fan_speed_rpm, exactly as lcac-sim's prop_mem.
 * With --craft-count N each craft of the set has its own (prop_craft),
 * and each frame runs craft after craft.
 */
#include "propulsion.h"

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
#include "fom.h"
#include "fom_checks.h"
#include "world.h"


enum { IN_IC, IN_WEIGHT, IN_CONTROLS, IN_STATE, IN_BAG, IN_COUNT };

/* ---- conversions --------------------------------------------------------- */

static void controls_from_fom(const lcac_fom_PilotControls *in, lcac_controls *c)
{
    c->lift_throttle = in->lift_throttle;
    memcpy(c->prop_pitch, in->prop_pitch, sizeof c->prop_pitch);
    memcpy(c->bow_thrust, in->bow_thrust, sizeof c->bow_thrust);
    memcpy(c->bow_azimuth_rad, in->bow_azimuth_rad, sizeof c->bow_azimuth_rad);
    c->rudder_deg = in->rudder_deg;
}

/* ---- the federate ---------------------------------------------------------- */

/* One craft of the set: its mass, fan speed and bag pressure memory. */
typedef struct prop_craft {
    lcac_mass_props mass;
    lcac_propulsion_memory mem;
    double p_bag_prev_psf;
    double ic_fan_speed_rpm, ic_bag_psf; /* the initial conditions: frame 0 and a reset */
} prop_craft;

typedef struct prop_fed {
    const lcac_fed_options *o;
    prop_craft *crafts;                  /* o->craft_count, allocated once at the start */
    int ncraft;
    lcac_fed *f;
    lcac_world world;                    /* the craft, the types, the scenario, its frames */
    lcac_fed_input in[IN_COUNT];
    int have_in[IN_COUNT];
    dds_entity_t fan_writer, thrust_writer;
    lcac_fed_batch batch;                /* many craft: a frame's outputs in few packets */
    lcac_fed_run run;
    double budget_end_s;                 /* the inputs of this pass waited for until (monotonic s) */
    long long restored_tick;             /* a RESTORE's frame: the bag pressure from the save */
} prop_fed;

/* Its inputs' topics (fom_topics.h), by the index the frames use. */
static const dds_topic_descriptor_t *const input_topics[IN_COUNT] = {
    [IN_IC] = &lcac_fom_InitialConditions_desc, [IN_WEIGHT] = &lcac_fom_WeightBalance_desc,
    [IN_CONTROLS] = &lcac_fom_PilotControls_desc, [IN_STATE] = &lcac_fom_CraftState_desc,
    [IN_BAG] = &lcac_fom_BagPressure_desc};

static dds_entity_t make_writer(prop_fed *p, const dds_topic_descriptor_t *desc, const char *name,
                                char *err, size_t err_size)
{
    return lcac_fed_open_writer(p->f, desc, name, "lcac::state_30hz", err, err_size);
}

static int make_entities(prop_fed *p, char *err, size_t err_size)
{
    for (int i = 0; i < IN_COUNT; i++) {
        if (lcac_fed_input_open(&p->in[i], p->f, input_topics[i], p->o->craft_id, err,
                                err_size) != 0)
            return -1;
        p->have_in[i] = 1;
    }
    lcac_fed_batch_init(&p->batch, p->in[IN_IC].reader, p->ncraft);
    lcac_fed_batch_writers(&p->batch, 1);
    p->fan_writer = make_writer(p, &lcac_fom_FanFlow_desc, LCAC_TOPIC_FAN_FLOW, err, err_size);
    if (p->fan_writer < 0) {
        lcac_fed_batch_writers(&p->batch, 0);
        return -1;
    }
    p->thrust_writer = make_writer(p, &lcac_fom_PropulsionForces_desc,
                                   LCAC_TOPIC_PROPULSION_FORCES, err, err_size);
    lcac_fed_batch_writers(&p->batch, 0);
    return p->thrust_writer < 0 ? -1 : 0;
}

static void report_counters(prop_fed *p)
{
    lcac_fed_input *ins[IN_COUNT];
    for (int i = 0; i < IN_COUNT; i++)
        ins[i] = &p->in[i];
    lcac_fed_inputs_report(p->f, ins, IN_COUNT, 0);
}

/* A static input's sample of craft k (tick 0), or NULL with err naming the topic. */
static const void *need(prop_fed *p, int i, int k, char *err, size_t err_size)
{
    return lcac_fed_input_static_k(&p->in[i], k, p->o->timeout_s, err, err_size);
}

/* A frame input of craft k and this tick, within the pass's real-time
 * budget (lcac_fed_input_frame_k), or NULL with err naming topic and tick.
 * The bag pressure is the fan flow's input, which overland waits for
 * (LCAC_FED_BUDGET_PROPULSION); the controls and the state are the
 * thrust's, which only motion waits for (LCAC_FED_BUDGET_THRUST). */
static const void *frame_input(prop_fed *p, int i, int k, long long tick, char *err,
                               size_t err_size)
{
    return lcac_fed_input_frame_k(&p->in[i], k, tick, p->o->mode, p->budget_end_s,
                                  p->o->timeout_s, err, err_size);
}

/* Before frame 0: every craft's mass, fan speed and bag pressure at 0. */
static int start_values(prop_fed *p, char *err, size_t err_size)
{
    for (int k = 0; k < p->ncraft; k++) {
        prop_craft *c = &p->crafts[k];
        const lcac_fom_InitialConditions *ic = need(p, IN_IC, k, err, err_size);
        if (!ic)
            return -1;
        c->ic_fan_speed_rpm = ic->fan_speed_rpm;
        c->ic_bag_psf = ic->p_bag_psf;
        c->mem.fan_speed_rpm = c->ic_fan_speed_rpm;
        c->p_bag_prev_psf = c->ic_bag_psf;
        const lcac_fom_WeightBalance *w = need(p, IN_WEIGHT, k, err, err_size);
        if (!w)
            return -1;
        lcac_fed_mass_from_fom(w, &c->mass);
    }
    return 0;
}

static int write_failed(long long T, const char *topic, dds_return_t rc, char *err,
                        size_t err_size)
{
    snprintf(err, err_size, "writing %s tick %lld: %s", topic, T, dds_strretcode(rc));
    return -1;
}

static int publish_fan(prop_fed *p, int k, long long T, double fan_speed_rpm,
                       const lcac_fan_flow *fan, char *err, size_t err_size)
{
    lcac_fom_FanFlow ff;
    memset(&ff, 0, sizeof ff);
    ff.craft_id = p->o->craft_id + k;
    ff.tick = T;
    ff.q_cfs = fan->q_cfs;
    ff.dq_dp_cfs_per_psf = fan->dq_dp_cfs_per_psf;
    ff.p_ref_psf = fan->p_ref_psf;
    ff.fan_speed_rpm = fan_speed_rpm;
    const dds_return_t rc = dds_write(p->fan_writer, &ff);
    if (rc != DDS_RETCODE_OK)
        return write_failed(T, LCAC_TOPIC_FAN_FLOW, rc, err, err_size);
    return 0;
}

static int publish_thrust(prop_fed *p, int k, long long T, const lcac_wrench *thrust,
                          double rudder_fy_lbf, char *err, size_t err_size)
{
    lcac_fom_PropulsionForces pf;
    memset(&pf, 0, sizeof pf);
    pf.craft_id = p->o->craft_id + k;
    pf.tick = T;
    memcpy(pf.force_body_lbf, thrust->force_body_lbf, sizeof pf.force_body_lbf);
    memcpy(pf.moment_body_ftlbf, thrust->moment_body_ftlbf, sizeof pf.moment_body_ftlbf);
    pf.rudder_fy_lbf = rudder_fy_lbf;
    const dds_return_t rc = dds_write(p->thrust_writer, &pf);
    if (rc != DDS_RETCODE_OK)
        return write_failed(T, LCAC_TOPIC_PROPULSION_FORCES, rc, err, err_size);
    return 0;
}

/* The frame period, s. */
static const double FRAME_S = (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S;

/* Craft k's record for a step of the frame, whose inputs are waited for
 * until budget_end_s. */
static prop_craft *craft_frame_begin(prop_fed *p, int k, double budget_end_s)
{
    p->budget_end_s = budget_end_s;
    return &p->crafts[k];
}

/* Frame T of craft k, as lcac_sim_frame's propulsion call, in its two
 * halves (lcac_propulsion_fan_step, then _finish_step): the fan flow needs
 * only the fan speed and the bag pressure of T - 5, so FanFlow(T) goes out
 * at the frame's start, before PilotControls(T) and CraftState(T) are in,
 * and overland's frame T waits for no hop of this federate's; the
 * controls and the state are needed for the thrust and the fan lag.  0,
 * or -1 with err.  The runtime runs the halves one pass each over the
 * craft (fed_frames.h), each pass's writes sent before the next waits. */
static int fan_frame(void *ctx, int k, long long T, double budget_end_s, char *err,
                     size_t err_size)
{
    prop_fed *p = ctx;
    prop_craft *pc = craft_frame_begin(p, k, budget_end_s);
    /* at frame 0 and a reset: the initial conditions' bag pressure; at a
     * restore's frame: the saved one */
    if (T > p->run.origin && T != p->restored_tick) {
        const lcac_fom_BagPressure *bm =
            frame_input(p, IN_BAG, k, T - LCAC_FRAME_TICKS, err, err_size);
        if (!bm)
            return -1;
        pc->p_bag_prev_psf = bm->p_bag_psf;
    }
    lcac_fan_flow fan;
    if (lcac_propulsion_fan_step(&p->world.craft, &pc->mem, pc->p_bag_prev_psf, FRAME_S, &fan) !=
        0) {
        snprintf(err, err_size, "tick %lld: craft %d: propulsion refused the bag pressure %g psf",
                 T, p->o->craft_id + k, pc->p_bag_prev_psf);
        return -1;
    }
    /* the speed at T, before the finish step advances it */
    return publish_fan(p, k, T, pc->mem.fan_speed_rpm, &fan, err, err_size);
}

static int thrust_frame(void *ctx, int k, long long T, double budget_end_s, char *err,
                        size_t err_size)
{
    prop_fed *p = ctx;
    prop_craft *pc = craft_frame_begin(p, k, budget_end_s);
    const lcac_fom_PilotControls *cm = frame_input(p, IN_CONTROLS, k, T, err, err_size);
    if (!cm)
        return -1;
    const lcac_fom_CraftState *sm = frame_input(p, IN_STATE, k, T, err, err_size);
    if (!sm)
        return -1;
    lcac_controls c;
    controls_from_fom(cm, &c);
    lcac_craft_state s;
    lcac_fed_state_from_fom(sm, &s);
    lcac_wrench thrust;
    if (lcac_propulsion_finish_step(&p->world.craft, &pc->mem, &c, &s, &pc->mass, FRAME_S,
                                    &thrust) != 0) {
        snprintf(err, err_size, "tick %lld: craft %d: propulsion refused its controls", T,
                 p->o->craft_id + k);
        return -1;
    }
    /* the rudders' part on its own, as lcac-sim's frame record has it */
    lcac_wrench rudder;
    lcac_rudder_wrench(&p->world.craft, &c, &s, &pc->mass, &rudder);
    return publish_thrust(p, k, T, &thrust, rudder.force_body_lbf[1], err, err_size);
}

/* SAVE before frame tick: every craft's fan speed and the bag pressure
 * frame tick reads, in craft order. */
static int save_state(void *ctx, FILE *f, long long tick)
{
    prop_fed *p = ctx;
    for (int k = 0; k < p->ncraft; k++) {
        const prop_craft *pc = &p->crafts[k];
        double p_bag_psf = pc->p_bag_prev_psf;
        if (tick > p->run.origin) {
            char err[256];
            const lcac_fom_BagPressure *bm =
                frame_input(p, IN_BAG, k, tick - LCAC_FRAME_TICKS, err, sizeof err);
            if (!bm) {
                lcac_fed_log_at(p->f, LCAC_LOG_ERROR, "SAVE: %s", err);
                return -1;
            }
            p_bag_psf = bm->p_bag_psf;
        }
        if (lcac_fed_save_put(f, &pc->mem, sizeof pc->mem) != 0 ||
            lcac_fed_save_put(f, &p_bag_psf, sizeof p_bag_psf) != 0)
            return -1;
    }
    return 0;
}

static int restore_state(void *ctx, FILE *f, long long from_tick, long long at_tick)
{
    prop_fed *p = ctx;
    (void)from_tick;
    for (int k = 0; k < p->ncraft; k++) {
        prop_craft *pc = &p->crafts[k];
        if (lcac_fed_save_get(f, &pc->mem, sizeof pc->mem) != 0 ||
            lcac_fed_save_get(f, &pc->p_bag_prev_psf, sizeof pc->p_bag_prev_psf) != 0)
            return -1;
    }
    p->restored_tick = at_tick;
    return 0;
}

static const lcac_fed_run_hooks prop_hooks = {save_state, restore_state};

/* RESET: the fan speed and the bag pressure start from the initial
 * conditions again. */
static void reset(void *ctx, long long T)
{
    prop_fed *p = ctx;
    (void)T;
    for (int k = 0; k < p->ncraft; k++) {
        p->crafts[k].mem.fan_speed_rpm = p->crafts[k].ic_fan_speed_rpm;
        p->crafts[k].p_bag_prev_psf = p->crafts[k].ic_bag_psf;
    }
}

static void report(void *ctx, int last)
{
    if (!last)
        report_counters(ctx);
}

/* The frames to the run's end (fed_run.h): every craft's fan flow, then
 * every craft's thrust. */
static int run_frames(prop_fed *p, char *err, size_t err_size)
{
    p->restored_tick = -1;
    lcac_fed_run_set_hooks(&p->run, &prop_hooks, p);
    const lcac_fed_frames frames = {
        .fed = p->f, .run = &p->run, .first = 0, .period_ticks = LCAC_FRAME_TICKS,
        .budget = LCAC_FED_BUDGET_PROPULSION, .ncraft = p->ncraft, .batch = &p->batch, .ctx = p,
        .reset = reset, .craft = fan_frame, .craft_then = thrust_frame,
        .budget_then = LCAC_FED_BUDGET_THRUST, .report = report,
        .ack = {p->fan_writer, p->thrust_writer}, .nack = 2};
    return lcac_fed_frames_run(&frames, err, err_size);
}

static void cleanup(prop_fed *p)
{
    for (int i = 0; i < IN_COUNT; i++)
        if (p->have_in[i])
            lcac_fed_input_destroy(&p->in[i]);
    lcac_world_destroy(&p->world);
    free(p->crafts);
    lcac_fed_resign(p->f);
}

int lcac_propulsion_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    prop_fed p;
    memset(&p, 0, sizeof p);
    p.o = o;
    p.ncraft = o->craft_count > 0 ? o->craft_count : 1;
    p.crafts = calloc((size_t)p.ncraft, sizeof *p.crafts);
    if (!p.crafts) {
        snprintf(err, err_size, "out of memory");
        return -1;
    }
    p.f = lcac_fed_join(o, err, err_size);
    if (!p.f) {
        free(p.crafts);
        return -1;
    }
    if (lcac_fed_world_load(&p.world, o, err, err_size) != 0) {
        cleanup(&p);
        return -1;
    }
    if (make_entities(&p, err, err_size) != 0) {
        cleanup(&p);
        return -1;
    }
    lcac_fed_set_state(p.f, lcac_fom_READY, 0);
    if (lcac_fed_wait_all_joined(p.f, o->timeout_s, err, err_size) != 0 ||
        lcac_fed_wait_matched(p.f, p.fan_writer, LCAC_TOPIC_FAN_FLOW,
                              1 + LCAC_FED_RECORDER_READERS, o->timeout_s, err, err_size) != 0 ||
        lcac_fed_wait_matched(p.f, p.thrust_writer, LCAC_TOPIC_PROPULSION_FORCES,
                              1 + LCAC_FED_RECORDER_READERS,
                              o->timeout_s, err, err_size) != 0 ||
        start_values(&p, err, err_size) != 0 ||
        lcac_fed_run_start(&p.run, p.f, p.world.frames * LCAC_FRAME_TICKS,
                           o->timeout_s, err, err_size) != 0) {
        cleanup(&p);
        return -1;
    }
    lcac_fed_set_state(p.f, lcac_fom_RUNNING, 0);
    const int rc = run_frames(&p, err, err_size);
    cleanup(&p);
    return rc;
}
