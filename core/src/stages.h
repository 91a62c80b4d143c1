/*
 * stages.h - the overland step's stages, private to core/src.  Each stage
 * has one file and one entry point; cushion.c runs them in order.  See
 * cushion.h for the pipeline and the paper's sections behind each stage.
 */
#ifndef LCAC_STAGES_H
#define LCAC_STAGES_H

#include "lcac/cushion.h"

/* A special feature seen from the craft: centre in body X, Y from the GC
 * (ft), radius, and the altitude of its top (bump) or bottom (ditch). */
typedef struct lcac_body_feature {
    double x_ft, y_ft;
    double radius_ft;
    double height_ft;         /* > 0 bump, < 0 ditch */
    double limit_alt_ft;      /* bump: top altitude; ditch: bottom altitude */
} lcac_body_feature;

/* feature_geometry.c: features into body axes, and the two intersections
 * the escape areas and volumes need. */
void lcac_features_to_body(const lcac_feature *f, size_t n, const lcac_craft_state *s,
                           const double gc_ned_ft[3], lcac_body_feature *out);
int lcac_circle_chord(double cx, double cy, double r, double ax, double ay, double bx,
                      double by, double *s0, double *s1);
double lcac_circle_rect_area_ft2(double cx, double cy, double r, double x0, double x1,
                                 double y0, double y1);

/* escape.c: gap integral of one segment; see the file's header. */
typedef struct lcac_segment_gap {
    double open_ft2;          /* length x positive part of the gap */
    double deflected_ft2;     /* length x negative part (skirt below the ground) */
} lcac_segment_gap;

lcac_segment_gap lcac_segment_gap_integrate(double ax, double ay, double bx, double by,
                                            double length_ft, double edge_a_alt_ft,
                                            double edge_b_alt_ft, double terrain_a_alt_ft,
                                            double terrain_b_alt_ft,
                                            const lcac_body_feature *features, size_t n);
void lcac_escape_areas(const lcac_craft_params *p, const lcac_cushion_input *in,
                       const lcac_body_feature *bf, lcac_cushion_geometry *g);

/* volume.c */
void lcac_volumes(const lcac_craft_params *p, const lcac_cushion_input *in,
                  const lcac_body_feature *bf, lcac_cushion_geometry *g);

/* flows.c: the flow terms of the continuity equations. */
#define LCAC_ORIFICE_SMOOTH_PSF 0.01
/* sgn(dp) sqrt|dp|, rounded off near zero; its slope in *slope if not NULL. */
double lcac_orifice_root(double dp_psf, double *slope);
double lcac_orifice_cfs(double area_ft2, double cd, double rho_slugft3, double dp_psf);
void lcac_pumping_flows(const lcac_cushion_input *in, const lcac_cushion_geometry *g,
                        const lcac_cushion_memory *mem, double q_craft_cfs[LCAC_COMPARTMENTS],
                        double q_terrain_cfs[LCAC_COMPARTMENTS]);
double lcac_compressibility_cfs(double volume_ft3, double gamma, double p_atm_psf, double p_psf,
                                double p_prev_psf, double dt_s);
double lcac_fan_inflow_cfs(const lcac_fan_flow *fan, double p_bag_psf);
void lcac_flow_terms_evaluate(const lcac_craft_params *p, const lcac_cushion_input *in,
                              const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                              const double p_psf[LCAC_COMPARTMENTS], double p_bag_psf,
                              lcac_flow_terms *q);

/* pressure.c: the paper's real-time solution. */
int lcac_pressures_solve(const lcac_craft_params *p, const lcac_cushion_input *in,
                         const lcac_cushion_geometry *g, const lcac_cushion_memory *mem,
                         int sweeps, double p_psf[LCAC_COMPARTMENTS], double *p_bag_psf);

/* pressure_reference.c: compartment c's volume before_end_s before the
 * frame's end when it moves with the pumping q_pump_cfs (= dV/dt) from the
 * frame geometry's, never below volume.c's floor. */
double lcac_frame_volume_ft3(const lcac_craft_params *p, const lcac_cushion_geometry *g, int c,
                             double q_pump_cfs, double before_end_s);

/* forces.c: what the force parts share.  A body-axes force f at r (from
 * the CG, body axes) into w with its moment r x f; the body point r of a
 * skirt segment's middle at body height z_ft below the GC's plane; and
 * the NED velocity of the body point r (from the CG). */
void lcac_wrench_add_force(lcac_wrench *w, const double f_body[3], const double r_body[3]);
void lcac_segment_point(const lcac_segment *seg, const lcac_mass_props *m, double z_ft,
                        double r[3]);
void lcac_point_velocity_ned(const lcac_craft_state *s, const double r[3], double v_ned[3]);

/* resistance.c: momentum, profile and skirt drag on cushion into
 * out->drag_momentum, drag_profile, drag_skirt and their sum
 * out->resistance (body axes, about the CG); q_fan_cfs is the fans' flow,
 * ft^3/s.  See the file's header for the laws. */
void lcac_resistance_forces(const lcac_craft_params *p, const lcac_cushion_input *in,
                            const lcac_cushion_geometry *g, double q_fan_cfs,
                            lcac_cushion_output *out);

/* cushion.c: the step after its pressures: flows, forces, the outputs and
 * the memory for the next frame, from the solved pressures. */
void lcac_cushion_step_finish(const lcac_craft_params *p, lcac_cushion_memory *mem,
                              const lcac_cushion_input *in, const double p_psf[LCAC_COMPARTMENTS],
                              double p_bag_psf, lcac_cushion_output *out);

#endif
