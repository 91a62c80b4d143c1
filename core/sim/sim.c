/*
 * sim.c - the offline executive (see sim.h for the schedule it follows).
 *
 * Each federate of the federation has its step here as one call:
 * visual (lcac_visual_frame), media (lcac_media_step), propulsion
 * (lcac_propulsion_step), overland (lcac_terrain_feedback, then
 * lcac_cushion_step) and motion (lcac_motion_step).  lcac_sim_frame makes
 * them with exactly the inputs the federation gives them at that tick.
 */
#include "sim.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lcac/overland_input.h"
#include "lcac/pilot.h"
#include "lcac/trim.h"
#include "lcac/vec3.h"
#include "lcac/weight.h"

/* Visual tick t from s, the frame's state: state(sim->tick), the latest
 * with tick <= t, and state(T - 5) before it but at the run's first frame
 * (the visual dead-reckons from them, visual.h). */
static void visual_step(lcac_sim *sim, long long t, const lcac_craft_state *s)
{
    const lcac_visual_source src = {s, sim->tick, sim->tick > 0 ? &sim->state_prev : NULL,
                                    sim->tick - LCAC_FRAME_TICKS};
    if (sim->visual_mode == LCAC_VISUAL_ALL25) {
        lcac_visual_frame_25(&sim->visual_all25, t, &src, sim->mass.gc_offset_body_ft,
                             lcac_ground_alt_ft, &sim->ground);
        return;
    }
    lcac_visual_frame(&sim->visual, t, &src, sim->mass.gc_offset_body_ft, lcac_ground_alt_ft,
                      &sim->ground);
}

/* Overland's input stage at frame sim->tick: the 25 grid heights from what
 * the visual sent, brought to the frame's time with state(T) (visual.h). */
static long long overland_heights(const lcac_sim *sim, double alt_ft[LCAC_GRID_POINTS])
{
    if (sim->visual_mode == LCAC_VISUAL_ALL25) {
        lcac_terrain_feedback_25(&sim->visual_all25, sim->tick, &sim->state,
                                 sim->mass.gc_offset_body_ft, alt_ft);
        return sim->visual_all25.tick;
    }
    lcac_terrain_feedback(&sim->visual, sim->tick, &sim->state, sim->mass.gc_offset_body_ft,
                          alt_ft);
    long long newest = 0;
    for (int i = 0; i < LCAC_VISUAL_POINTS; i++)
        newest = sim->visual.tick[i] > newest ? sim->visual.tick[i] : newest;
    return newest;
}

static int media_step(const lcac_sim *sim, long long T, const lcac_craft_state *s,
                      lcac_media_sample *out, char *err, size_t err_size)
{
    if (lcac_media_step(&sim->ground.terrain, &sim->ground.features, s,
                        sim->mass.gc_offset_body_ft, T, out) != 0) {
        snprintf(err, err_size, "tick %lld: %zu features within %.0f ft of the craft, at most %d",
                 T, out->n_features_total, LCAC_INFLUENCE_RADIUS_FT, LCAC_MAX_FEATURES_PER_STEP);
        return -1;
    }
    return 0;
}

static int initial_state(lcac_sim *sim, char *err, size_t err_size)
{
    lcac_initial ic;
    if (lcac_initial_conditions(sim->craft, sim->scenario, &sim->ground, &sim->mass, &ic, err,
                                err_size) != 0)
        return -1;
    sim->state = ic.state;
    sim->state_prev = sim->state;
    sim->prop_mem.fan_speed_rpm = ic.fan_speed_rpm;
    lcac_cushion_memory_init(&sim->overland_mem, ic.p_psf, ic.p_bag_psf);
    sim->p_bag_prev_psf = ic.p_bag_psf;
    return 0;
}

int lcac_sim_init(lcac_sim *sim, const lcac_craft_params *craft, const lcac_scenario *scenario,
                  enum lcac_visual_mode visual_mode, char *err, size_t err_size)
{
    memset(sim, 0, sizeof *sim);
    sim->craft = craft;
    sim->scenario = scenario;
    sim->visual_mode = visual_mode;
    lcac_solver_init(&sim->solver, LCAC_SOLVER_REALTIME, 1);
    lcac_visual_points_init(&sim->visual);
    if (lcac_scenario_mass(craft, scenario, &sim->mass, err, err_size) != 0)
        return -1;
    if (lcac_ground_build(scenario, &sim->ground, err, err_size) != 0)
        return -1;
    sim->motion = lcac_motion_new();
    if (!sim->motion) {
        snprintf(err, err_size, "cannot create the CVODE integrator");
        lcac_sim_destroy(sim);
        return -1;
    }
    if (initial_state(sim, err, err_size) != 0 ||
        media_step(sim, 0, &sim->state, &sim->media_prev, err, err_size) != 0) {
        lcac_sim_destroy(sim);
        return -1;
    }
    visual_step(sim, 0, &sim->state);
    return 0;
}

int lcac_sim_set_solver(lcac_sim *sim, enum lcac_solver_kind kind, int substeps, char *err,
                        size_t err_size)
{
    lcac_solver_destroy(&sim->solver);
    if (lcac_solver_init(&sim->solver, kind, substeps) == 0)
        return 0;
    if (kind == LCAC_SOLVER_REFERENCE)
        snprintf(err, err_size, "cannot create the CVODE memory of the reference solver");
    else
        snprintf(err, err_size, "substeps %d: expected 1 to %d", substeps,
                 LCAC_SOLVER_MAX_SUBSTEPS);
    return -1;
}

int lcac_sim_set_coupled(lcac_sim *sim, char *err, size_t err_size)
{
    lcac_coupled_free(sim->coupled);
    sim->coupled = lcac_coupled_new();
    if (sim->coupled == NULL) {
        snprintf(err, err_size, "cannot create the CVODE memory of the coupled reference");
        return -1;
    }
    lcac_coupled_state *cs = &sim->coupled_state;
    cs->craft = sim->state;
    memcpy(cs->p_psf, sim->overland_mem.p_psf, sizeof cs->p_psf);
    cs->p_bag_psf = sim->overland_mem.p_bag_psf;
    cs->fan_speed_rpm = sim->prop_mem.fan_speed_rpm;
    return 0;
}

void lcac_sim_destroy(lcac_sim *sim)
{
    lcac_coupled_free(sim->coupled);
    sim->coupled = NULL;
    lcac_solver_destroy(&sim->solver);
    lcac_motion_free(sim->motion);
    sim->motion = NULL;
    lcac_ground_destroy(&sim->ground);
}

long long lcac_sim_overland_input(const lcac_sim *sim, const lcac_fan_flow *fan,
                                  lcac_cushion_input *in)
{
    double alt_ft[LCAC_GRID_POINTS];
    const long long newest = overland_heights(sim, alt_ft);
    lcac_overland_input(&sim->state, alt_ft, &sim->media_prev, &sim->scenario->types, fan,
                        &sim->mass, (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S, in);
    return newest;
}

/* Overland(T) reads media(T - 5): water or the database's edge ends the run. */
static int ground_stop(const lcac_sim *sim, long long T, char *err, size_t err_size)
{
    return lcac_media_stop_reason(&sim->media_prev, T, sim->state.pos_ned_ft, err, err_size) != 0
               ? -1
               : 0;
}

/* scenario(T): the timeline at T, the pilot acting on state(T - 5). */
static void frame_controls(const lcac_sim *sim, long long T, lcac_controls *c)
{
    const lcac_scenario *sc = sim->scenario;
    lcac_scenario_controls_at(sc, (double)T / LCAC_TICKS_PER_S, c);
    if (sc->heading_hold)
        lcac_pilot_hold_heading(&sim->state_prev, sc->heading_hold_rad, c);
    if (sc->heading_hold && sc->track_hold)
        lcac_pilot_hold_track(&sim->state_prev, sc->start_north_ft, sc->start_east_ft,
                              sc->heading_hold_rad, sim->craft->bow_thruster_max_lbf, c);
}

/* Frame T of the coupled reference: the media and controls of T held,
 * the record evaluated at state(T), the whole system integrated to T + 5. */
static int coupled_frame(lcac_sim *sim, lcac_frame_record *rec, char *err, size_t err_size)
{
    const long long T = sim->tick;
    lcac_media_sample media_now;
    if (media_step(sim, T, &sim->state, &media_now, err, err_size) != 0 ||
        lcac_media_stop_reason(&media_now, T, sim->state.pos_ned_ft, err, err_size) != 0)
        return -1;
    rec->n_collisions = media_now.n_collisions;
    memcpy(rec->collisions, media_now.collisions, sizeof rec->collisions);
    frame_controls(sim, T, &rec->controls);
    const lcac_coupled_frame f = {sim->craft,         sim->mass,           rec->controls,
                                  &media_now,         &sim->scenario->types, lcac_ground_alt_ft,
                                  &sim->ground};
    lcac_coupled_state *cs = &sim->coupled_state;
    rec->fan_speed_rpm = cs->fan_speed_rpm;
    /* the rudders' part of the thrust, for the record (as the real-time frame's) */
    lcac_rudder_wrench(sim->craft, &rec->controls, &sim->state, &sim->mass, &rec->rudder);
    if (lcac_coupled_evaluate(&f, cs, &rec->overland, &rec->thrust, &rec->fan) != LCAC_OK) {
        snprintf(err, err_size, "tick %lld: the coupled reference refused the state", T);
        return -1;
    }
    rec->visual_tick = T;
    rec->media_tick = T;
    rec->water_segments = media_now.water_segments;
    long steps = 0;
    if (lcac_coupled_step(sim->coupled, &f, (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S, cs,
                          &steps) != 0) {
        snprintf(err, err_size, "tick %lld: the coupled reference (CVODE) failed", T);
        return -1;
    }
    rec->overland.pressure_iterations = (int)steps;
    sim->media_prev = media_now;
    sim->state_prev = sim->state;
    sim->state = cs->craft;
    sim->prop_mem.fan_speed_rpm = cs->fan_speed_rpm;
    sim->tick = T + LCAC_FRAME_TICKS;
    return 0;
}

int lcac_sim_frame(lcac_sim *sim, lcac_frame_record *rec, char *err, size_t err_size)
{
    const long long T = sim->tick;
    const double dt_s = (double)LCAC_FRAME_TICKS / LCAC_TICKS_PER_S;
    memset(rec, 0, sizeof *rec);
    rec->tick = T;
    rec->state = sim->state;
    if (sim->coupled)
        return coupled_frame(sim, rec, err, err_size);
    if (ground_stop(sim, T, err, err_size) != 0)
        return -1;

    lcac_media_sample media_now;
    if (media_step(sim, T, &sim->state, &media_now, err, err_size) != 0)
        return -1;
    rec->n_collisions = media_now.n_collisions;
    memcpy(rec->collisions, media_now.collisions, sizeof rec->collisions);

    frame_controls(sim, T, &rec->controls);
    rec->fan_speed_rpm = sim->prop_mem.fan_speed_rpm;
    if (lcac_propulsion_step(sim->craft, &sim->prop_mem, &rec->controls, sim->p_bag_prev_psf,
                             &sim->state, &sim->mass, dt_s, &rec->fan, &rec->thrust) != 0) {
        snprintf(err, err_size, "tick %lld: propulsion refused its controls", T);
        return -1;
    }
    lcac_rudder_wrench(sim->craft, &rec->controls, &sim->state, &sim->mass, &rec->rudder);

    /* overland(T): the visual points with tick < T (tick 0 at T = 0), media(T - 5) */
    lcac_cushion_input in;
    rec->visual_tick = lcac_sim_overland_input(sim, &rec->fan, &in);
    const int rc =
        lcac_cushion_step_solver(sim->craft, &sim->solver, &sim->overland_mem, &in, &rec->overland);
    if (rc == LCAC_ERR_SOLVER) {
        snprintf(err, err_size, "tick %lld: the reference pressure solver (CVODE) failed", T);
        return -1;
    }
    if (rc != LCAC_OK) {
        snprintf(err, err_size, "tick %lld: overland refused its input (status %d)", T, rc);
        return -1;
    }
    rec->water_segments = sim->media_prev.water_segments;
    rec->media_tick = sim->media_prev.tick;

    lcac_wrench applied = rec->overland.total;
    lcac_vec3_accumulate(applied.force_body_lbf, rec->thrust.force_body_lbf);
    lcac_vec3_accumulate(applied.moment_body_ftlbf, rec->thrust.moment_body_ftlbf);
    lcac_craft_state next;
    if (lcac_motion_step(sim->motion, &sim->mass, &applied, dt_s, &sim->state, &next) != 0) {
        snprintf(err, err_size, "tick %lld: the equations of motion failed", T);
        return -1;
    }

    /* visual ticks t in [T, T + 5) read the latest state with tick <= t: state(T) */
    for (long long t = T; t < T + LCAC_FRAME_TICKS; t++)
        if (t % LCAC_VISUAL_TICKS == 0 && t > 0)
            visual_step(sim, t, &sim->state);

    sim->p_bag_prev_psf = rec->overland.p_bag_psf;
    sim->media_prev = media_now;
    sim->state_prev = sim->state;
    sim->state = next;
    sim->tick = T + LCAC_FRAME_TICKS;
    return 0;
}
