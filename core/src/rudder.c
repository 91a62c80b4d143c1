/*
 * rudder.c - the aerodynamic rudders in the propellers' slipstream
 * (propulsion.h, lcac_rudder_wrench).
 *
 * One rudder (the blades behind one duct, rudder_area_ft2) sits in each
 * propeller's slipstream, both turned together by the rudder control.  The
 * air over a rudder is the slipstream of its propeller's thrust, from the
 * same momentum theory as the thrust (propeller.c), so the rudders steer
 * at zero forward speed as long as the propellers push ahead.  With zero
 * or astern pitch the rudders see only the craft's forward speed through
 * the duct (a reversed propeller draws its air forward past them; that
 * flow is not modelled).
 *
 * Side force: the lift 0.5 rho v^2 A C_L(delta), across the slipstream,
 * i.e. along body Y, with no drag term.  The lift curve is linear, slope
 * rudder_lift_slope_per_rad, up to the stall at rudder_stall_deg; past it
 * the lift falls along a line to rudder_post_stall_lift_fraction of its
 * peak at full travel (LCAC_RUDDER_MAX_DEG), and is odd in the deflection.
 *
 * Sign: a positive deflection puts the trailing edges to starboard; the
 * slipstream leaves turned to starboard and pushes the rudders, aft of the
 * CG, to port: body -Y, a positive yaw moment (x < 0 times F_y < 0), the
 * bow swinging to starboard like a boat's under right rudder.
 */
#include "lcac/propulsion.h"

#include <math.h>

#include "lcac/vec3.h"

#define RUDDER_RAD_PER_DEG (3.14159265358979323846 / 180.0)

/* Contract in propulsion.h. */
double lcac_rudder_lift_coef(const lcac_craft_params *p, double rudder_deg)
{
    const double a = fmin(fabs(rudder_deg), LCAC_RUDDER_MAX_DEG);
    const double stall = p->rudder_stall_deg;
    const double peak = p->rudder_lift_slope_per_rad * stall * RUDDER_RAD_PER_DEG;
    double cl;
    if (a <= stall) {
        cl = p->rudder_lift_slope_per_rad * a * RUDDER_RAD_PER_DEG;
    } else {
        const double past = (a - stall) / (LCAC_RUDDER_MAX_DEG - stall);
        cl = peak * (1.0 - (1.0 - p->rudder_post_stall_lift_fraction) * past);
    }
    return rudder_deg < 0.0 ? -cl : cl;
}

/* Speed of the air over one rudder, ft/s: its propeller's slipstream when
 * the pitch pushes ahead, else the forward speed through the duct. */
static double rudder_flow_fps(const lcac_craft_params *p, double pitch, double u_fps)
{
    if (pitch > 0.0) {
        lcac_prop_flow f;
        lcac_prop_momentum(p, pitch, u_fps, &f);
        return f.slipstream_fps;
    }
    return u_fps > 0.0 ? u_fps : 0.0;
}

/* Contract in propulsion.h.  Index 0 of the pitch pair is port, 1 starboard. */
void lcac_rudder_wrench(const lcac_craft_params *p, const lcac_controls *c,
                        const lcac_craft_state *s, const lcac_mass_props *mass, lcac_wrench *out)
{
    lcac_vec3_set(out->force_body_lbf, 0.0, 0.0, 0.0);
    lcac_vec3_set(out->moment_body_ftlbf, 0.0, 0.0, 0.0);
    const double cl = lcac_rudder_lift_coef(p, c->rudder_deg);
    const double u = s->vel_body_fps[0];
    for (int side = 0; side < 2; side++) {
        const double v = rudder_flow_fps(p, c->prop_pitch[side], u);
        const double fy = -0.5 * p->air_density_slugft3 * v * v * p->rudder_area_ft2 * cl;
        const double *pos = p->rudder_position_body_ft;
        double r[3], f[3], m[3];
        lcac_vec3_set(r, pos[0], side == 0 ? -pos[1] : pos[1], pos[2]);
        lcac_vec3_accumulate(r, mass->gc_offset_body_ft);
        lcac_vec3_set(f, 0.0, fy, 0.0);
        lcac_vec3_cross(m, r, f);
        lcac_vec3_accumulate(out->force_body_lbf, f);
        lcac_vec3_accumulate(out->moment_body_ftlbf, m);
    }
}
