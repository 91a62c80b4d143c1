/*
 * propulsion.c - lift fans, propellers, rudders and bow thrusters (propulsion.h).
 *
 * The paper (section on the interfaces) has the propulsion system receive
 * the bag pressure from the overland dynamics and send back the lift-fan
 * airflow; this file is that exchange plus the thrust the craft moves on.
 *
 * Lift fans.  Four fans turn together and feed one bag.  Each follows a
 * quadratic curve scaled by the fan laws (pressure with the square of
 * speed, flow with speed):
 *     P = P0 ((N/Nd)^2 - (Q/Q0)^2)   =>   Q = Q0 sqrt((N/Nd)^2 - Pb/P0),
 * clipped at zero, because the paper allows no reverse flow from the bag to
 * the fans.  The overland model solves the bag equation implicitly, so it
 * gets the flow at the previous frame's bag pressure and its slope
 *     dQ/dPb = -Q0^2 / (2 P0 Q)   per fan.
 * The slope grows without bound as the fan nears shutoff (Q -> 0), so it is
 * evaluated with the per-fan flow floored at fan_min_slope_flow_cfs /
 * fan_count (the parameter is a total for all fans): finite at and beyond
 * shutoff, exact wherever the flow is above the floor.  A stopped fan
 * (N <= 0) passes no air either way: flow and slope are both zero, which is
 * also what lets a craft with its fans off rest on the ground.
 *
 * Fan speed follows the throttle command through a first-order lag, and the
 * lag is advanced with its exact solution, so the result does not depend
 * on how a time interval is cut into frames.
 *
 * Propellers, rudders and bow thrusters.  Two aft ducted propellers push
 * along body +X with the thrust of momentum theory at the craft's forward
 * speed, scaled by pitch (astern: mirrored; propeller.c); two rudders in
 * their slipstream push sideways (rudder.c).  Two bow thrusters push in
 * body XY at their azimuth.  Positions are given from the
 * cushion's geometric centre (GC) for the starboard unit, the port unit
 * mirrored in Y; the GC sits at mass->gc_offset_body_ft from the CG, and
 * every moment is r x F about the CG.
 */
#include "lcac/propulsion.h"

#include <math.h>

#include "lcac/vec3.h"

/* Flow of one fan at speed ratio n = N/Nd and bag pressure Pb, >= 0. */
static double fan_unit_flow(const lcac_craft_params *p, double n, double p_bag_psf)
{
    const double head = n * n - p_bag_psf / p->fan_shutoff_pressure_psf;
    return head > 0.0 ? p->fan_flow_scale_cfs * sqrt(head) : 0.0;
}

/*
 * Total flow of the fan_count fans at speed fan_speed_rpm and bag pressure
 * p_bag_psf (gauge; below ambient is allowed, the curve holds) as a line
 * for the overland model's bag equation: its flow q_cfs at p_ref_psf and
 * its slope.  While each fan passes at least fan_min_slope_flow_cfs /
 * fan_count the line is the curve's tangent at p_bag_psf; below that it is
 * the line through the shutoff pressure that meets the curve at that floor
 * (q_cfs 0 at p_ref_psf = shutoff), so nothing flows above shutoff.  A
 * stopped fan (speed <= 0) gives flow 0 and slope 0, as does a craft
 * description with no fans.  Inputs are expected finite.
 */
void lcac_fans_flow(const lcac_craft_params *p, double fan_speed_rpm, double p_bag_psf,
                    lcac_fan_flow *out)
{
    out->p_ref_psf = p_bag_psf;
    out->q_cfs = 0.0;
    out->dq_dp_cfs_per_psf = 0.0;
    if (!(fan_speed_rpm > 0.0) || p->fan_count <= 0)
        return;
    const double count = (double)p->fan_count;
    const double ratio = fan_speed_rpm / p->fan_design_speed_rpm;
    const double q_fan = fan_unit_flow(p, ratio, p_bag_psf);
    const double q_min = p->fan_min_slope_flow_cfs / count;
    const double q0 = p->fan_flow_scale_cfs, p0 = p->fan_shutoff_pressure_psf;
    if (q_fan >= q_min) {
        /* the fan curve's tangent at the bag pressure */
        out->q_cfs = count * q_fan;
        out->dq_dp_cfs_per_psf = -count * q0 * q0 / (2.0 * p0 * q_fan);
        return;
    }
    /*
     * Near or past shutoff the tangent is too steep to extrapolate: the
     * line through the shutoff pressure P0 (N/Nd)^2 that meets the curve at
     * the floor flow q_min instead.  Above shutoff it gives nothing (the
     * overland model clips at zero), so a slowing fan cannot feed a bag
     * whose pressure drops below last frame's.
     */
    out->p_ref_psf = p0 * ratio * ratio;
    out->q_cfs = 0.0;
    out->dq_dp_cfs_per_psf = -count * q0 * q0 / (p0 * q_min);
}

/* Position from the CG of a unit given from the GC for starboard (side 1),
 * mirrored in Y for port (side 0). */
static void unit_position(double r[3], const lcac_mass_props *mass, const double pos_gc[3],
                          int side)
{
    const double y = side == 0 ? -pos_gc[1] : pos_gc[1];
    lcac_vec3_set(r, pos_gc[0], y, pos_gc[2]);
    lcac_vec3_accumulate(r, mass->gc_offset_body_ft);
}

/* Add force f at r (from the CG) to the wrench, with its moment r x f. */
static void add_point_force(lcac_wrench *w, const double r[3], const double f[3])
{
    double m[3];
    lcac_vec3_cross(m, r, f);
    lcac_vec3_accumulate(w->force_body_lbf, f);
    lcac_vec3_accumulate(w->moment_body_ftlbf, m);
}

/*
 * Force and moment about the CG (body axes) of the two propellers, the two
 * rudders and the two bow thrusters for controls c, with the propellers'
 * speed effect taken at the CG's forward speed s->vel_body_fps[0].  Index
 * 0 of each control pair is port, 1 starboard.  Propeller thrust: that of
 * lcac_prop_momentum, along body +X (negative pitch: astern); rudders:
 * lcac_rudder_wrench, added last; bow thruster force = bow_thrust *
 * bow_thruster_max_lbf along (cos az, sin az, 0).  *out is overwritten.
 * Controls are expected in range (lcac_propulsion_step checks them).
 */
void lcac_thrust_wrench(const lcac_craft_params *p, const lcac_controls *c,
                        const lcac_craft_state *s, const lcac_mass_props *mass, lcac_wrench *out)
{
    lcac_vec3_set(out->force_body_lbf, 0.0, 0.0, 0.0);
    lcac_vec3_set(out->moment_body_ftlbf, 0.0, 0.0, 0.0);
    const double u = s->vel_body_fps[0];
    for (int side = 0; side < 2; side++) {
        double r[3], f[3];
        lcac_prop_flow prop;
        lcac_prop_momentum(p, c->prop_pitch[side], u, &prop);
        unit_position(r, mass, p->prop_position_body_ft, side);
        lcac_vec3_set(f, prop.thrust_lbf, 0.0, 0.0);
        add_point_force(out, r, f);

        const double bow = c->bow_thrust[side] * p->bow_thruster_max_lbf;
        const double az = c->bow_azimuth_rad[side];
        unit_position(r, mass, p->bow_thruster_position_body_ft, side);
        lcac_vec3_set(f, bow * cos(az), bow * sin(az), 0.0);
        add_point_force(out, r, f);
    }
    lcac_wrench rudders;
    lcac_rudder_wrench(p, c, s, mass, &rudders);
    lcac_vec3_accumulate(out->force_body_lbf, rudders.force_body_lbf);
    lcac_vec3_accumulate(out->moment_body_ftlbf, rudders.moment_body_ftlbf);
}

/* True when x is a finite number in [lo, hi]. */
static int in_range(double x, double lo, double hi)
{
    return isfinite(x) && x >= lo && x <= hi;
}

/* True when every control is finite and within its documented range. */
static int controls_valid(const lcac_controls *c)
{
    if (!in_range(c->lift_throttle, 0.0, 1.0) ||
        !in_range(c->rudder_deg, -LCAC_RUDDER_MAX_DEG, LCAC_RUDDER_MAX_DEG))
        return 0;
    for (int i = 0; i < 2; i++) {
        if (!in_range(c->prop_pitch[i], -1.0, 1.0) || !in_range(c->bow_thrust[i], 0.0, 1.0))
            return 0;
        if (!isfinite(c->bow_azimuth_rad[i]))
            return 0;
    }
    return 1;
}

/* True when the fan flow may be computed (see lcac_propulsion_fan_step). */
static int fan_inputs_valid(const lcac_propulsion_memory *mem, double p_bag_prev_psf, double dt_s)
{
    const double n = mem->fan_speed_rpm;
    return isfinite(p_bag_prev_psf) && isfinite(dt_s) && dt_s > 0.0 && isfinite(n) && n >= 0.0;
}

/* True when the thrust and the fan lag may be computed. */
static int finish_inputs_valid(const lcac_controls *c, double dt_s)
{
    return controls_valid(c) && isfinite(dt_s) && dt_s > 0.0;
}

/* Fan speed after dt_s of the first-order lag toward n_cmd, exactly. */
static double fan_speed_after(const lcac_craft_params *p, double n, double n_cmd, double dt_s)
{
    if (!(p->fan_lag_s > 0.0))
        return n_cmd;
    return n + (n_cmd - n) * -expm1(-dt_s / p->fan_lag_s);
}

/*
 * One propulsion frame (see propulsion.h): *fan is the flow at the current
 * fan speed and p_bag_prev_psf, *thrust the propeller and bow-thruster
 * wrench, then mem->fan_speed_rpm advances over dt_s toward
 * lift_throttle * fan_design_speed_rpm.  Returns -1, leaving mem, *fan and
 * *thrust untouched, when a control is non-finite or out of range, when
 * p_bag_prev_psf is not finite, when dt_s is not a finite positive number,
 * or when the remembered fan speed is not a finite number >= 0; else 0.
 */
int lcac_propulsion_step(const lcac_craft_params *p, lcac_propulsion_memory *mem,
                         const lcac_controls *c, double p_bag_prev_psf, const lcac_craft_state *s,
                         const lcac_mass_props *mass, double dt_s, lcac_fan_flow *fan,
                         lcac_wrench *thrust)
{
    /* both halves' checks first: a refused step leaves everything as it was */
    if (!fan_inputs_valid(mem, p_bag_prev_psf, dt_s) || !finish_inputs_valid(c, dt_s))
        return -1;
    (void)lcac_propulsion_fan_step(p, mem, p_bag_prev_psf, dt_s, fan);
    (void)lcac_propulsion_finish_step(p, mem, c, s, mass, dt_s, thrust);
    return 0;
}

int lcac_propulsion_fan_step(const lcac_craft_params *p, const lcac_propulsion_memory *mem,
                             double p_bag_prev_psf, double dt_s, lcac_fan_flow *fan)
{
    if (!fan_inputs_valid(mem, p_bag_prev_psf, dt_s))
        return -1;
    lcac_fans_flow(p, mem->fan_speed_rpm, p_bag_prev_psf, fan);
    return 0;
}

int lcac_propulsion_finish_step(const lcac_craft_params *p, lcac_propulsion_memory *mem,
                                const lcac_controls *c, const lcac_craft_state *s,
                                const lcac_mass_props *mass, double dt_s, lcac_wrench *thrust)
{
    if (!finish_inputs_valid(c, dt_s))
        return -1;
    lcac_thrust_wrench(p, c, s, mass, thrust);
    const double n_cmd = c->lift_throttle * p->fan_design_speed_rpm;
    mem->fan_speed_rpm = fan_speed_after(p, mem->fan_speed_rpm, n_cmd, dt_s);
    return 0;
}
