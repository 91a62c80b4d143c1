/*
 * propulsion.h - lift fans, propellers, rudders and bow thrusters.
 *
 * Four lift fans feed one bag.  Each fan follows the fan laws: pressure
 * rise with the square of speed, flow with speed,
 *     P = P0 ((N/Nd)^2 - (Q/Q0)^2),
 * so at bag pressure Pb one fan delivers Q = Q0 sqrt((N/Nd)^2 - Pb/P0), and
 * never a negative flow (the paper: no reverse flow from bag to fans).
 * Fan speed follows its command with a first-order lag.  The propellers
 * follow momentum theory (propeller.c), the rudders sit in their
 * slipstream (rudder.c).  The overland model
 * gets the flow and its slope with bag pressure at the previous frame's bag
 * pressure so it can solve the bag equation implicitly.
 */
#ifndef LCAC_PROPULSION_H
#define LCAC_PROPULSION_H

#include "lcac/craft.h"
#include "lcac/cushion.h"
#include "lcac/state.h"

/* Pilot controls, one frame's worth. */
typedef struct lcac_controls {
    double lift_throttle;          /* fan speed command, fraction of design speed, 0..1 */
    double prop_pitch[2];          /* port, starboard propeller pitch, -1 (astern) .. 1 */
    double bow_thrust[2];          /* port, starboard bow thruster, 0..1 */
    double bow_azimuth_rad[2];     /* direction of each thruster's force in body XY, 0 = forward, +pi/2 = starboard */
    double rudder_deg;             /* both rudders, +-LCAC_RUDDER_MAX_DEG; + trailing edges to
                                    * starboard: the bow turns to starboard (yaw rate r > 0) */
} lcac_controls;

typedef struct lcac_propulsion_memory {
    double fan_speed_rpm;          /* all four fans turn together */
} lcac_propulsion_memory;

/* Total flow of all fans at bag pressure p_bag_psf and speed, with slope. */
void lcac_fans_flow(const lcac_craft_params *p, double fan_speed_rpm, double p_bag_psf,
                    lcac_fan_flow *out);

/* One ducted propeller by momentum theory (propeller.c). */
typedef struct lcac_prop_flow {
    double thrust_lbf;             /* along body +X; negative astern */
    double slipstream_fps;         /* exit speed relative to the craft, along the thrust, >= 0 */
    double mass_flow_slugps;       /* rho A v_e through the disc, slug/s */
} lcac_prop_flow;

/*
 * Thrust and slipstream of one propeller at pitch -1..1 and body forward
 * speed u_fps: at full pitch the shaft power's ideal share eta P goes into
 * the slipstream, eta P = 0.5 mdot (v_e^2 - V^2), T = mdot (v_e - V),
 * mdot = rho A v_e, with V the speed along the thrust (u ahead, -u astern;
 * held at 0 when the craft moves against its thrust, where momentum
 * theory's flow does not exist).  Pitch scales the thrust; the slipstream
 * is the one that carries that thrust.  Inputs are expected finite.
 */
void lcac_prop_momentum(const lcac_craft_params *p, double pitch, double u_fps,
                        lcac_prop_flow *out);

/* The rudders' lift coefficient at deflection rudder_deg (rudder.c): the
 * lift slope up to the stall, then falling to the post-stall fraction of
 * the peak at full travel; odd in the deflection, held past the travel. */
double lcac_rudder_lift_coef(const lcac_craft_params *p, double rudder_deg);

/* The two rudders' side force and its moments about the CG (body axes),
 * each in its propeller's slipstream (rudder.c).  *out is overwritten. */
void lcac_rudder_wrench(const lcac_craft_params *p, const lcac_controls *c,
                        const lcac_craft_state *s, const lcac_mass_props *mass, lcac_wrench *out);

/* Propeller, rudder and bow-thruster forces for controls at body velocity, about the CG. */
void lcac_thrust_wrench(const lcac_craft_params *p, const lcac_controls *c,
                        const lcac_craft_state *s, const lcac_mass_props *mass, lcac_wrench *out);

/*
 * One propulsion frame: fan flow at the current fan speed and the previous
 * frame's bag pressure, thrust forces, then the fan speed advanced over
 * dt_s toward the throttle command (exact solution of the lag).
 * Returns 0, or -1 for non-finite or out-of-range controls (mem untouched).
 */
int lcac_propulsion_step(const lcac_craft_params *p, lcac_propulsion_memory *mem,
                         const lcac_controls *c, double p_bag_prev_psf, const lcac_craft_state *s,
                         const lcac_mass_props *mass, double dt_s, lcac_fan_flow *fan,
                         lcac_wrench *thrust);

/*
 * lcac_propulsion_step in two halves, for a caller that has the fan flow's
 * inputs before the frame's controls and craft state (the federation: the
 * flow needs only the fan speed and the previous frame's bag pressure, so
 * it goes out at the frame's start, and overland waits for no hop of
 * this federate's).  lcac_propulsion_fan_step: -1 (*fan untouched) when
 * p_bag_prev_psf, dt_s or the remembered fan speed is bad (see
 * lcac_propulsion_step), else *fan; mem is not changed.
 * lcac_propulsion_finish_step: -1 (mem and *thrust untouched) for bad
 * controls or dt_s, else *thrust and the fan speed advanced over dt_s.
 * A fan step and then a finish step of 0 compute what lcac_propulsion_step
 * does, bit for bit; the step's refusals are the union of theirs.
 */
int lcac_propulsion_fan_step(const lcac_craft_params *p, const lcac_propulsion_memory *mem,
                             double p_bag_prev_psf, double dt_s, lcac_fan_flow *fan);
int lcac_propulsion_finish_step(const lcac_craft_params *p, lcac_propulsion_memory *mem,
                                const lcac_controls *c, const lcac_craft_state *s,
                                const lcac_mass_props *mass, double dt_s, lcac_wrench *thrust);

#endif
