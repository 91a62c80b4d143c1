/*
 * propeller.c - the two shrouded propellers by momentum theory
 * (propulsion.h, lcac_prop_momentum).
 *
 * A ducted propeller whose duct leaves the slipstream as wide as the disc
 * (area A = pi D^2 / 4) passes mdot = rho A v_e, v_e being the slipstream's
 * speed relative to the craft at the disc and at the exit alike.  The air
 * arrives at the craft's speed V along the thrust and leaves at v_e, so
 *     thrust          T = mdot (v_e - V)
 *     ideal power     eta P = 0.5 mdot (v_e^2 - V^2)
 * where P is the shaft power and eta the share of it that reaches the
 * slipstream (profile drag of the blades, swirl, duct losses).  For a given
 * power the second is a cubic in v_e,
 *     v_e^3 - V^2 v_e - K = 0,   K = 2 eta P / (rho A),
 * with one root above V.  At rest v_e = K^(1/3) and
 *     T0 = rho A v_e^2 = (rho A)^(1/3) (2 eta P)^(2/3);
 * as V grows the slipstream speeds up a little while its excess over V,
 * and so the thrust, falls: the curve holds from static to any forward
 * speed, with no zero-thrust speed of its own.
 *
 * Pitch scales the thrust; astern (negative pitch) is the mirror image,
 * the speed along the thrust being -u.  A craft moving against its thrust
 * (braking) gets the static thrust: there the slipstream meets the oncoming
 * air and momentum theory's one-way flow does not exist, and the static
 * value bounds the thrust as the earlier linear model did.  The rudders
 * (rudder.c) need the slipstream of the thrust actually given, which comes
 * from T = rho A v_e (v_e - V) solved for v_e.
 */
#include "lcac/propulsion.h"

#include <math.h>

/* Horsepower to ft lbf/s. */
#define PROP_FTLBF_PER_HP 550.0
/* Newton's steps on the cubic: it converges quadratically from above, so
 * a handful reach the last bit; the bound only guards a runaway. */
#define PROP_NEWTON_MAX 40

static double disc_area_ft2(const lcac_craft_params *p)
{
    const double d = p->prop_disc_diameter_ft;
    return 0.25 * 3.14159265358979323846 * d * d;
}

/*
 * The root v_e > V >= 0 of v^3 - V^2 v - K = 0 (K > 0).  Newton's method
 * from v = V + K^(1/3), where the cubic is positive (2 V^2 c + 3 V c^2 >= 0
 * with c = K^(1/3)) and convex, so every step stays above the root and
 * moves down to it; it stops when a step no longer lowers v.
 */
static double full_pitch_slipstream_fps(double v_along_fps, double k)
{
    const double vv = v_along_fps * v_along_fps;
    double v = v_along_fps + cbrt(k);
    for (int i = 0; i < PROP_NEWTON_MAX; i++) {
        const double next = v - (v * v * v - vv * v - k) / (3.0 * v * v - vv);
        if (!(next < v))
            break;
        v = next;
    }
    return v;
}

/* Contract in propulsion.h. */
void lcac_prop_momentum(const lcac_craft_params *p, double pitch, double u_fps,
                        lcac_prop_flow *out)
{
    const double rho_a = p->air_density_slugft3 * disc_area_ft2(p);
    const double along = pitch >= 0.0 ? u_fps : -u_fps;
    const double v_along = along > 0.0 ? along : 0.0;
    const double k = 2.0 * p->prop_efficiency * p->prop_shaft_power_hp * PROP_FTLBF_PER_HP / rho_a;
    const double v_full = full_pitch_slipstream_fps(v_along, k);
    const double t_full = rho_a * v_full * (v_full - v_along);
    const double t_mag = fabs(pitch) * t_full;
    /* the slipstream of this thrust: T = rho A v_e (v_e - V) for v_e */
    const double v_e = 0.5 * (v_along + sqrt(v_along * v_along + 4.0 * t_mag / rho_a));
    out->thrust_lbf = pitch >= 0.0 ? t_mag : -t_mag;
    out->slipstream_fps = v_e;
    out->mass_flow_slugps = rho_a * v_e;
}
