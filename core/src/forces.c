/*
 * forces.c - the forces and moments of the cushion on the craft, body
 * axes, about the CG (the paper, "Skirt Forces and Moments").
 *
 * Cushion: each compartment's gauge pressure times its area, along body
 *   -Z at the compartment's centroid on the hull plane.
 * Jetting: the air escaping under a segment leaves outward through its
 *   escape area; the reaction 2 C_OD A_E dP pushes the craft inward, at the
 *   segment's middle on the skirt edge.  So higher aft pressure pushes
 *   forward and higher port pressure pushes to starboard, as the paper says.
 * Skirt friction: "based on the coefficient of friction of the terrain, the
 *   craft gross weight, the deflection of the skirt, the deflection rate of
 *   change, and the velocity of the craft".  A segment presses on the ground
 *   with its share (by length) of skirt_friction_weight_fraction of W,
 *   scaled by (deflection + skirt_deflection_rate_s x deflection rate) /
 *   skirt_full_deflection_ft, clipped to [0, 1]; the force mu x load
 *   opposes the contact point's horizontal velocity v as
 *   -v / sqrt(|v|^2 + band^2): linear through zero speed, full beyond the
 *   band, so a 30 Hz frame cannot reverse the velocity (craft.c checks the
 *   band against the largest deceleration).
 * Hull contact: off cushion the hull rests on the ground; each of the 25
 *   hull points below the terrain pushes up with a spring and damper (1/25
 *   of the totals, never pulling), with friction as above using the mean of
 *   the segments' coefficients.
 * Resistance: momentum, profile and skirt drag (resistance.c), the fifth
 *   part of the total.
 */
#include <math.h>

#include "lcac/vec3.h"
#include "stages.h"

static void wrench_zero(lcac_wrench *w)
{
    lcac_vec3_set(w->force_body_lbf, 0.0, 0.0, 0.0);
    lcac_vec3_set(w->moment_body_ftlbf, 0.0, 0.0, 0.0);
}

/* Contract in stages.h. */
void lcac_wrench_add_force(lcac_wrench *w, const double f_body[3], const double r_body[3])
{
    double m[3];
    lcac_vec3_cross(m, r_body, f_body);
    lcac_vec3_accumulate(w->force_body_lbf, f_body);
    lcac_vec3_accumulate(w->moment_body_ftlbf, m);
}

/* Position from the CG of a body point given from the GC. */
static void from_cg(double out[3], const lcac_mass_props *m, double x, double y, double z)
{
    out[0] = m->gc_offset_body_ft[0] + x;
    out[1] = m->gc_offset_body_ft[1] + y;
    out[2] = m->gc_offset_body_ft[2] + z;
}

/* Contract in stages.h. */
void lcac_point_velocity_ned(const lcac_craft_state *s, const double r[3], double v_ned[3])
{
    double wxr[3], v_body[3];
    lcac_vec3_cross(wxr, s->rate_body_rps, r);
    lcac_vec3_add(v_body, s->vel_body_fps, wxr);
    lcac_mat3_apply(v_ned, s->c_bn, v_body);
}

/* Horizontal friction (body axes) of magnitude up to mag_lbf at r,
 * opposing the point's NED velocity v as -v / sqrt(|v|^2 + band^2): linear
 * through zero speed, full beyond the band, which craft.c checks so that
 * friction cannot reverse the velocity within a frame. */
static void friction_force(const lcac_craft_params *p, const lcac_craft_state *s,
                           const double r[3], double mag_lbf, double f_body[3])
{
    double v[3];
    lcac_point_velocity_ned(s, r, v);
    const double band = p->friction_speed_band_fps;
    const double scale = -mag_lbf / sqrt(v[0] * v[0] + v[1] * v[1] + band * band);
    const double f_ned[3] = {scale * v[0], scale * v[1], 0.0};
    lcac_mat3_apply_transpose(f_body, s->c_bn, f_ned);
}

static void cushion_pressure_forces(const lcac_cushion_input *in,
                                    const double p_psf[LCAC_COMPARTMENTS], lcac_wrench *w)
{
    const lcac_compartment_geom *comp = lcac_compartments();
    for (int c = 0; c < LCAC_COMPARTMENTS; c++) {
        double r[3];
        from_cg(r, &in->mass, comp[c].centroid_ft[0], comp[c].centroid_ft[1], 0.0);
        const double f[3] = {0.0, 0.0, -p_psf[c] * comp[c].area_ft2};
        lcac_wrench_add_force(w, f, r);
    }
}

/* Contract in stages.h. */
void lcac_segment_point(const lcac_segment *seg, const lcac_mass_props *m, double z_ft,
                        double r[3])
{
    const double x = 0.5 * (lcac_grid_x_ft(seg->a) + lcac_grid_x_ft(seg->b));
    const double y = 0.5 * (lcac_grid_y_ft(seg->a) + lcac_grid_y_ft(seg->b));
    from_cg(r, m, x, y, z_ft);
}

static void jetting_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                           const lcac_cushion_geometry *g, const double p_psf[LCAC_COMPARTMENTS],
                           lcac_wrench *w)
{
    const lcac_segment *skirt = lcac_skirt_segments();
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        const double dp = p_psf[skirt[i].compartment];
        const double mag = 2.0 * p->discharge_coef * g->escape_area_ft2[i] * (dp > 0.0 ? dp : 0.0);
        const double f[3] = {-mag * skirt[i].outward[0], -mag * skirt[i].outward[1], 0.0};
        double r[3];
        lcac_segment_point(&skirt[i], &in->mass, p->skirt_height_ft, r);
        lcac_wrench_add_force(w, f, r);
    }
}

static void skirt_friction_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                                  const lcac_cushion_geometry *g,
                                  const double prev_deflection_ft[LCAC_SKIRT_SEGMENTS],
                                  int has_history, lcac_wrench *w)
{
    const lcac_segment *skirt = lcac_skirt_segments();
    const double perimeter_ft = 240.0;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        const double rate = has_history
                                ? (g->deflection_ft[i] - prev_deflection_ft[i]) / in->dt_s
                                : 0.0;
        double share = (g->deflection_ft[i] + p->skirt_deflection_rate_s * rate) /
                       p->skirt_full_deflection_ft;
        share = share < 0.0 ? 0.0 : (share > 1.0 ? 1.0 : share);
        if (share == 0.0)
            continue;
        const double load = in->mass.gross_weight_lbf * p->skirt_friction_weight_fraction *
                            (skirt[i].length_ft / perimeter_ft) * share;
        double r[3], f[3];
        lcac_segment_point(&skirt[i], &in->mass, p->skirt_height_ft, r);
        friction_force(p, &in->state, r, in->friction_coef[i] * load, f);
        lcac_wrench_add_force(w, f, r);
    }
}

static void hull_contact_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                                const lcac_cushion_geometry *g, lcac_wrench *w)
{
    double mu = 0.0;
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        mu += in->friction_coef[i] / LCAC_SKIRT_SEGMENTS;
    const double k = p->hull_stiffness_lbfft / LCAC_GRID_POINTS;
    const double c = p->hull_damping_lbfsft / LCAC_GRID_POINTS;
    for (int pt = 0; pt < LCAC_GRID_POINTS; pt++) {
        if (g->hull_depth_ft[pt] <= 0.0)
            continue;
        double r[3], v[3];
        from_cg(r, &in->mass, lcac_grid_x_ft(pt), lcac_grid_y_ft(pt), 0.0);
        lcac_point_velocity_ned(&in->state, r, v);
        double normal = k * g->hull_depth_ft[pt] + c * v[2];
        if (normal <= 0.0)
            continue;
        double f_fric[3], f_body[3];
        const double up_ned[3] = {0.0, 0.0, -normal};
        lcac_mat3_apply_transpose(f_body, in->state.c_bn, up_ned);
        friction_force(p, &in->state, r, mu * normal, f_fric);
        lcac_vec3_accumulate(f_body, f_fric);
        lcac_wrench_add_force(w, f_body, r);
    }
}

void lcac_cushion_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                         const lcac_cushion_geometry *g, const double p_psf[LCAC_COMPARTMENTS],
                         const double prev_deflection_ft[LCAC_SKIRT_SEGMENTS], int has_history,
                         lcac_cushion_output *out)
{
    wrench_zero(&out->cushion);
    wrench_zero(&out->jetting);
    wrench_zero(&out->friction);
    wrench_zero(&out->hull);
    cushion_pressure_forces(in, p_psf, &out->cushion);
    jetting_forces(p, in, g, p_psf, &out->jetting);
    skirt_friction_forces(p, in, g, prev_deflection_ft, has_history, &out->friction);
    hull_contact_forces(p, in, g, &out->hull);
    lcac_resistance_forces(p, in, g, out->flows.fan_cfs, out);

    const lcac_wrench *parts[5] = {&out->cushion, &out->jetting, &out->friction, &out->hull,
                                   &out->resistance};
    wrench_zero(&out->total);
    for (int i = 0; i < 5; i++) {
        lcac_vec3_accumulate(out->total.force_body_lbf, parts[i]->force_body_lbf);
        lcac_vec3_accumulate(out->total.moment_body_ftlbf, parts[i]->moment_body_ftlbf);
    }
}
