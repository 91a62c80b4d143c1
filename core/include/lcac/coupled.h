/*
 * coupled.h - the coupled reference: the whole craft as one ODE system,
 * integrated by SUNDIALS CVODE (BDF, tight tolerances), the yardstick the
 * real-time scheme is measured against.
 *
 * The real-time scheme cuts the model at the federation's seams: overland
 * computes the frame's pressures and forces from state(T), motion holds
 * those forces over the frame.  Here nothing is cut: the 6-DOF motion, the
 * three cushion pressures, the bag pressure and the fan speed are one
 * state of 18 numbers, and at every right-hand-side evaluation the grid
 * pose, the terrain under all 25 grid points (straight from the database),
 * the escape areas, volumes and features, the flows and every force are
 * computed from that state.  The same stage functions of the overland
 * step are used (cushion.h), so the two differ only in how time is cut.
 *
 *   y = [pos_ned_ft 3, quat_bn 4, vel_body_fps 3, rate_body_rps 3,
 *        p_psf 3, p_bag_psf, fan_speed_rpm]
 *   motion:    lcac_motion_derivative with the overland wrench + thrust
 *   cushion c: dP_c/dt = -gamma (P_atm + P_c) / V_c
 *                        (Q_AE + sum_m Q_c-m + Q_CP + Q_TP - Q_I)
 *   bag:       dP_B/dt = -gamma (P_atm + P_B) / V_B (sum_c Q_I,c - Q_F)
 *   fan:       dN/dt = (N_cmd - N) / fan_lag_s
 * with Q_TP = -A_c d(mean terrain under c)/dt, the terrain's rate under
 * the moving grid (slope times the grid's velocity, features included),
 * and the skirt's deflection rate likewise: both are central differences
 * of the geometry along the state's motion over LCAC_COUPLED_RATE_DT_S.
 * The fan flow is the fan curve at the bag pressure of the moment.
 *
 * A frame only holds what the pilot and the media give: the controls and
 * the media sample (friction, skirt drag, the features of the influence
 * region) of the frame's start.  CVODE is re-initialised at each frame,
 * since the controls step there.
 */
#ifndef LCAC_COUPLED_H
#define LCAC_COUPLED_H

#include "lcac/craft.h"
#include "lcac/cushion.h"
#include "lcac/media.h"
#include "lcac/propulsion.h"
#include "lcac/trim.h"

/* Time step of the geometry's central differences (terrain pumping,
 * deflection rate), s: 0.1 ft of travel at 100 ft/s. */
#define LCAC_COUPLED_RATE_DT_S 1e-3

typedef struct lcac_coupled lcac_coupled;

/* The length of the system's state vector y (the layout above). */
#define LCAC_COUPLED_STATES 18

/* What the coupled system carries from frame to frame. */
typedef struct lcac_coupled_state {
    lcac_craft_state craft;
    double p_psf[LCAC_COMPARTMENTS]; /* cushion pressures, gauge lb/ft^2 */
    double p_bag_psf;                /* gauge lb/ft^2 */
    double fan_speed_rpm;
} lcac_coupled_state;

/* What is held over a frame. */
typedef struct lcac_coupled_frame {
    const lcac_craft_params *craft;
    lcac_mass_props mass;
    lcac_controls controls;
    const lcac_media_sample *media;   /* of the frame's start */
    const lcac_terrain_types *types;
    lcac_terrain_alt_fn ground;       /* terrain altitude at (north, east), ft */
    const void *ground_ctx;
} lcac_coupled_frame;

/* CVODE's memory, made once; NULL on failure.  No allocation per frame. */
lcac_coupled *lcac_coupled_new(void);
void lcac_coupled_free(lcac_coupled *c);

/* Everything the model gives at state s: the overland output (pressures,
 * forces, flows, geometry), the thrust, and the fan's flow line at the
 * bag pressure.  Returns 0, or a negative lcac_status when the cushion
 * input is refused (a terrain height not finite, for one). */
int lcac_coupled_evaluate(const lcac_coupled_frame *f, const lcac_coupled_state *s,
                          lcac_cushion_output *out, lcac_wrench *thrust, lcac_fan_flow *fan);

/* The right-hand side dy/dt at s, in the layout of y above (for
 * linearisations).  Returns 0, or -1 where the model refuses the state. */
int lcac_coupled_derivative(const lcac_coupled_frame *f, const lcac_coupled_state *s,
                            double ydot[LCAC_COUPLED_STATES]);

/* Integrate s over dt_s with frame f held.  Returns 0 (s advanced,
 * *steps CVODE's internal steps), or -1 when CVODE fails (s untouched). */
int lcac_coupled_step(lcac_coupled *c, const lcac_coupled_frame *f, double dt_s,
                      lcac_coupled_state *s, long *steps);

#endif
