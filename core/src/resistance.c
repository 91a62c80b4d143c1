/*
 * resistance.c - what holds the craft back on cushion: momentum drag,
 * profile drag and skirt drag, body axes, about the CG (stages.h,
 * lcac_resistance_forces; forces.c adds the sum to the total).
 *
 * The paper has the trainer's model include momentum drag and air
 * resistance; without them nothing but the propellers' falling thrust
 * would limit the speed.  No wind: the air is at rest in NED.
 *
 * Momentum drag.  The fans take in Q_fan ft^3/s of still air and the
 *   cushion lets it go under the skirt moving with the craft, so every
 *   second rho Q_fan slugs of air are brought to the craft's velocity:
 *       D = -rho Q_fan V,
 *   V the CG's horizontal velocity (body u, v).  It acts at the CG: the
 *   intakes, on the side structures, sit about at its height.
 * Profile drag.  Hull, superstructure and skirt as a bluff body, one drag
 *   area per axis:
 *       D_x = -0.5 rho CdA_x u |u|,   D_y = -0.5 rho CdA_y v |v|,
 *   at the profile's centre of pressure aero_centre_body_ft (from the GC),
 *   so fore-aft drag above the CG pitches the bow up.
 * Skirt drag.  The fingers brush the ground even on cushion, more on soft,
 *   uneven ground than on concrete, and less as the gap opens.  Segment i
 *   carries its share by length of the gross weight W, times its terrain's
 *   coefficient c_i (in->skirt_drag_coef), times a gap factor
 *       f(g) = exp(-g / skirt_drag_gap_scale_ft)  for a mean gap g > 0,
 *       f(g) = 1                                  at or below zero gap,
 *   g the mean of the gaps at the segment's two ends (features are not
 *   seen here; the escape areas see them).  It opposes the horizontal
 *   velocity v of the segment's middle on the skirt edge as
 *       -v |v| / (|v|^2 + band^2),   band skirt_drag_speed_band_fps,
 *   smooth through zero speed like the skirt friction's
 *   -v / sqrt(|v|^2 + band^2) (forces.c) and, like it, all of the drag
 *   well beyond the band, but starting with the square of the speed: on
 *   cushion the fingers ride an air film and a slowly drifting craft
 *   barely drags; the drag builds up as they start to strike the ground's
 *   roughness (and see skirt_drag_force for the roll it would cause).  As
 *   a segment deflects into the ground the drag gives way, in proportion
 *   to its mean deflection over skirt_full_deflection_ft, to the skirt
 *   friction of forces.c, which is the rubbing of a skirt pressed down:
 *   a craft resting on its hull feels the friction, not both.
 */
#include <math.h>

#include "lcac/vec3.h"
#include "stages.h"

static void wrench_clear(lcac_wrench *w)
{
    lcac_vec3_set(w->force_body_lbf, 0.0, 0.0, 0.0);
    lcac_vec3_set(w->moment_body_ftlbf, 0.0, 0.0, 0.0);
}

static void momentum_drag(const lcac_craft_params *p, const lcac_cushion_input *in,
                          double q_fan_cfs, lcac_wrench *w)
{
    const double mdot_slugps = p->air_density_slugft3 * q_fan_cfs;
    const double *v = in->state.vel_body_fps;
    const double f[3] = {-mdot_slugps * v[0], -mdot_slugps * v[1], 0.0};
    const double at_cg[3] = {0.0, 0.0, 0.0};
    lcac_wrench_add_force(w, f, at_cg);
}

static void profile_drag(const lcac_craft_params *p, const lcac_cushion_input *in,
                         lcac_wrench *w)
{
    const double half_rho = 0.5 * p->air_density_slugft3;
    const double u = in->state.vel_body_fps[0], v = in->state.vel_body_fps[1];
    const double f[3] = {-half_rho * p->aero_cda_x_ft2 * u * fabs(u),
                         -half_rho * p->aero_cda_y_ft2 * v * fabs(v), 0.0};
    double r[3];
    lcac_vec3_add(r, p->aero_centre_body_ft, in->mass.gc_offset_body_ft);
    lcac_wrench_add_force(w, f, r);
}

/* The skirt drag's gap factor: 1 at or below zero gap, falling with it. */
static double skirt_gap_factor(const lcac_craft_params *p, double gap_ft)
{
    return gap_ft > 0.0 ? exp(-gap_ft / p->skirt_drag_gap_scale_ft) : 1.0;
}

/*
 * The horizontal skirt drag at the body point r (from the CG), body axes:
 * -mag v |v| / (|v|^2 + band^2), v the point's horizontal NED velocity.
 * The drag starts with the square of the speed and is C1 through zero, so
 * a hovering craft has no drag linear in a small drift: the skirt edge
 * is 11 ft below the CG and the cushion resists roll with only about
 * 6 W ft/rad (jets included; from the growth of a drift under the linear
 * law, e^(0.07 t) at 300,000 lb), so a linear drag rolls the craft into
 * its drift (the side force's moment) and the weight's share along the
 * tilted Y pushes it on harder than the drag slows it: the smallest
 * drift grew.  Its slope never exceeds 0.65 mag / band, within craft.c's
 * bound.
 */
static void skirt_drag_force(const lcac_craft_params *p, const lcac_craft_state *s,
                             const double r[3], double mag_lbf, double f_body[3])
{
    double v[3];
    lcac_point_velocity_ned(s, r, v);
    const double vh2 = v[0] * v[0] + v[1] * v[1];
    const double band = p->skirt_drag_speed_band_fps;
    const double scale = -mag_lbf * sqrt(vh2) / (vh2 + band * band);
    const double f_ned[3] = {scale * v[0], scale * v[1], 0.0};
    lcac_mat3_apply_transpose(f_body, s->c_bn, f_ned);
}

static void skirt_drag(const lcac_craft_params *p, const lcac_cushion_input *in,
                       const lcac_cushion_geometry *g, lcac_wrench *w)
{
    const lcac_segment *skirt = lcac_skirt_segments();
    double perimeter_ft = 0.0;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        perimeter_ft += skirt[i].length_ft;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        if (!(in->skirt_drag_coef[i] > 0.0))
            continue;
        const double gap_ft = 0.5 * (g->gap_ft[skirt[i].a] + g->gap_ft[skirt[i].b]);
        /* a deflected skirt rubs instead: its friction (forces.c) takes over */
        const double on_cushion =
            fmax(0.0, 1.0 - g->deflection_ft[i] / p->skirt_full_deflection_ft);
        const double mag_lbf = in->mass.gross_weight_lbf * (skirt[i].length_ft / perimeter_ft) *
                               in->skirt_drag_coef[i] * skirt_gap_factor(p, gap_ft) * on_cushion;
        double r[3], f[3];
        lcac_segment_point(&skirt[i], &in->mass, p->skirt_height_ft, r);
        skirt_drag_force(p, &in->state, r, mag_lbf, f);
        lcac_wrench_add_force(w, f, r);
    }
}

void lcac_resistance_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                            const lcac_cushion_geometry *g, double q_fan_cfs,
                            lcac_cushion_output *out)
{
    wrench_clear(&out->drag_momentum);
    wrench_clear(&out->drag_profile);
    wrench_clear(&out->drag_skirt);
    momentum_drag(p, in, q_fan_cfs, &out->drag_momentum);
    profile_drag(p, in, &out->drag_profile);
    skirt_drag(p, in, g, &out->drag_skirt);

    const lcac_wrench *parts[3] = {&out->drag_momentum, &out->drag_profile, &out->drag_skirt};
    wrench_clear(&out->resistance);
    for (int i = 0; i < 3; i++) {
        lcac_vec3_accumulate(out->resistance.force_body_lbf, parts[i]->force_body_lbf);
        lcac_vec3_accumulate(out->resistance.moment_body_ftlbf, parts[i]->moment_body_ftlbf);
    }
}
