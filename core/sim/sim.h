/*
 * sim.h - the offline executive: the whole model in one process, no DDS,
 * run through exactly the federation's schedule (federates/README.md, "The
 * schedule every federate follows").
 *
 * Logical time is an integer tick of 1/150 s.  Frames T = 0, 5, 10, ...
 * (30 Hz); visual ticks t = 0, 3, 6, ... (50 Hz).  What each step reads:
 *   visual(t)     the latest state with tick <= t and the one a frame
 *                 before: 5 of the 15 points (all
 *                 15 at t = 0), turned into the 25 grid heights by the
 *                 terrain feedback model in overland's input stage (or, in
 *                 the all-25 mode, the 25 measured directly)
 *   media(T)      state(T): friction under each skirt segment, features in
 *                 the influence region (NED)
 *   scenario(T)   controls(T): the timeline at T, and the pilot's heading
 *                 hold from state(T-5) (state(0) at T = 0)
 *   propulsion(T) bag pressure(T-5), controls(T)
 *   overland(T)   state(T), the visual sample with tick < T, media(T-5),
 *                 fan flow(T), weight
 *   motion        state(T) + overland forces(T) + thrust(T) -> state(T+5)
 * At T = 0 the inputs from before the start are the initial conditions: the
 * trim's bag pressure, media(0) and the visual's tick-0 sample.
 */
#ifndef LCAC_SIM_H
#define LCAC_SIM_H

#include <stdio.h>

#include "ground.h"
#include "lcac/coupled.h"
#include "lcac/craft.h"
#include "lcac/cushion.h"
#include "lcac/media.h"
#include "lcac/motion.h"
#include "lcac/propulsion.h"
#include "lcac/scenario.h"
#include "lcac/solver.h"
#include "lcac/state.h"
#include "lcac/visual.h"
#include "initial.h"
#include "world.h"


/* Everything one frame produced, for the CSV and the tests. */
typedef struct lcac_frame_record {
    long long tick;
    lcac_craft_state state;        /* state(T) */
    lcac_controls controls;        /* controls(T) */
    lcac_fan_flow fan;             /* fan flow(T) */
    double fan_speed_rpm;          /* at T */
    lcac_wrench thrust;            /* propulsion forces(T), rudders included */
    lcac_wrench rudder;            /* the rudders' part of thrust (lcac_rudder_wrench) */
    lcac_cushion_output overland;  /* overland(T) */
    long long visual_tick;         /* newest tick of the visual points overland(T) read */
    long long media_tick;          /* tick of the media sample overland(T) read */
    size_t n_collisions;           /* collision volumes the footprint reaches at T */
    size_t collisions[LCAC_MAX_COLLISIONS];
    int water_segments;
} lcac_frame_record;

enum lcac_visual_mode {
    LCAC_VISUAL_FEEDBACK = 0,      /* 15 points, 5 per 50 Hz frame, weighted into 25 (default) */
    LCAC_VISUAL_ALL25 = 1,         /* all 25 points measured every 50 Hz frame */
};

typedef struct lcac_sim {
    const lcac_craft_params *craft;
    const lcac_scenario *scenario;
    enum lcac_visual_mode visual_mode;
    lcac_ground ground;
    lcac_mass_props mass;
    lcac_motion *motion;
    long long tick;                /* the next frame's T */
    lcac_craft_state state;        /* state(T) */
    lcac_craft_state state_prev;   /* state(T - 5), what the pilot acts on */
    lcac_cushion_memory overland_mem;
    lcac_propulsion_memory prop_mem;
    double p_bag_prev_psf;         /* bag pressure(T-5) */
    lcac_media_sample media_prev;  /* media(T-5) */
    lcac_visual_points visual;     /* the 15 points as measured so far, each with its previous */
    lcac_visual_grid visual_all25; /* all-25 mode: the latest two measurements */
    lcac_solver solver;            /* overland's pressure solution (default: realtime) */
    lcac_coupled *coupled;         /* the coupled reference in place of the frame; NULL: none */
    lcac_coupled_state coupled_state;
} lcac_sim;

/* Build the ground and set up the scenario's initial state (trim or
 * resting).  Returns 0, or -1 with a message in err. */
int lcac_sim_init(lcac_sim *sim, const lcac_craft_params *craft, const lcac_scenario *scenario,
                  enum lcac_visual_mode visual_mode, char *err, size_t err_size);
void lcac_sim_destroy(lcac_sim *sim);

/* Choose overland's pressure solution (solver.h) before the first frame:
 * LCAC_SOLVER_REALTIME with substeps 1 is the default and the federation's;
 * substeps 5 is the scheme at 150 Hz; LCAC_SOLVER_REFERENCE the CVODE
 * reference.  Returns 0, or -1 with a message in err (the solver is left
 * the default). */
int lcac_sim_set_solver(lcac_sim *sim, enum lcac_solver_kind kind, int substeps, char *err,
                        size_t err_size);

/* Run the coupled reference (coupled.h) instead of the federation's
 * frame: the whole craft integrated as one system from the initial
 * conditions; the frame only samples it for the CSV and steps the pilot's
 * controls.  Before the first frame.  Returns 0, or -1 with a message. */
int lcac_sim_set_coupled(lcac_sim *sim, char *err, size_t err_size);

/* The overland input frame sim->tick will use, fan flow given (propulsion
 * makes it within the frame): for replaying or timing the overland step
 * outside lcac_sim_frame.  in->features points into sim.  Returns the
 * newest visual tick it reads. */
long long lcac_sim_overland_input(const lcac_sim *sim, const lcac_fan_flow *fan,
                                  lcac_cushion_input *in);

/* Run frame T = sim->tick and advance to T + 5.  Returns 0, or -1 with a
 * message in err when a model refuses its input or the cushion reaches
 * water (the overwater model is outside this project: the run stops and
 * says where). */
int lcac_sim_frame(lcac_sim *sim, lcac_frame_record *rec, char *err, size_t err_size);

/* ---- the CSV (csv.c) ------------------------------------------------------
 * Header and one row per frame, every number %.17g.  A row is a plain
 * struct of its numbers, so that it can be filled from a frame record
 * (lcac-sim) or from the federation's topic samples (the recorder) and
 * written by the one function; both give the same bytes for the same
 * numbers. */

/* Exactly the numbers of one CSV row, in column order (t_s is tick / 150).
 * A struct tag only: lcac_csv_row is also the name of the row function. */
struct lcac_csv_row {
    long long tick;
    double north_ft, east_ft, alt_ft;             /* CG; alt = -Down */
    double roll_rad, pitch_rad, yaw_rad;          /* 3-2-1, lcac_state_euler of the quaternion */
    double vel_body_fps[3];                       /* u, v, w */
    double rate_body_rps[3];                      /* p, q, r */
    double p_bag_psf;
    double p_psf[LCAC_COMPARTMENTS];              /* forward, aft port, aft starboard */
    double q_fan_cfs;
    double force_body_lbf[3];                     /* overland total */
    double moment_body_ftlbf[3];
    double cushion_fz_lbf;
    double jet_force_lbf[2];                      /* X, Y */
    double friction_force_lbf[2];                 /* X, Y */
    double hull_fz_lbf;
    double drag_momentum_lbf[2];                  /* X, Y: the fans' air brought to speed */
    double drag_profile_lbf[2];                   /* X, Y: hull and superstructure */
    double drag_skirt_lbf[2];                     /* X, Y: skirt drag on cushion */
    double thrust_fx_lbf, thrust_mz_ftlbf;        /* propulsion */
    double rudder_fy_lbf;                         /* the rudders' side force, in thrust's */
    double fan_speed_rpm;
    double escape_area_ft2, volume_ft3, q_escape_cfs; /* sums over the compartments, c = 0, 1, 2 */
    int water_segments;
    size_t collisions;
};

void lcac_csv_header(FILE *f);

/* The row of one frame record (the Euler angles from r->state.quat_bn). */
void lcac_csv_row_from_record(const lcac_frame_record *r, struct lcac_csv_row *out);

/* Write one row ("tick,t_s,...\n"). */
void lcac_csv_write_row(FILE *f, const struct lcac_csv_row *row);

/* lcac_csv_row_from_record then lcac_csv_write_row. */
void lcac_csv_row(FILE *f, const lcac_frame_record *rec);

#endif
