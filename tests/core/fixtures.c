#include "fixtures.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "lcac/config.h"
#include "lcac/propulsion.h"
#include "lcac/weight.h"
#include "load.h"

lcac_craft_params fixture_craft(void)
{
    lcac_craft_params p;
    char err[512];
    if (lcac_load_craft(NULL, &p, err, sizeof err) != 0)
        fail_msg("craft: %s", err);
    return p;
}

lcac_mass_props fixture_mass(const lcac_craft_params *p, double weight_lbf)
{
    lcac_mass_props m;
    const double no_shift[3] = {0.0, 0.0, 0.0};
    assert_int_equal(lcac_mass_props_from_weight(p, weight_lbf, no_shift, &m), 0);
    return m;
}

void fixture_level_input(const lcac_craft_params *p, double weight_lbf, double gap_ft,
                         double p_bag_psf, lcac_cushion_input *in)
{
    memset(in, 0, sizeof *in);
    in->mass = fixture_mass(p, weight_lbf);
    lcac_state_set_euler(&in->state, 0.0, 0.0, 0.0);
    /* GC altitude = skirt height + gap; the CG is gc_offset above it */
    in->state.pos_ned_ft[2] = -(p->skirt_height_ft + gap_ft) - in->mass.gc_offset_body_ft[2];
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++)
        in->friction_coef[i] = 0.35;
    lcac_fans_flow(p, p->fan_design_speed_rpm, p_bag_psf, &in->fan);
    in->dt_s = 1.0 / 30.0;
}

int fixture_settle(const lcac_craft_params *p, lcac_cushion_memory *mem,
                   const lcac_cushion_input *in, lcac_cushion_output *out, int max_frames)
{
    lcac_cushion_input frame = *in;
    const int fans_on = in->fan.q_cfs > 0.0;
    for (int f = 1; f <= max_frames; f++) {
        const double before = mem->p_psf[0] + mem->p_psf[1] + mem->p_psf[2] + mem->p_bag_psf;
        /* as propulsion does: the fan curve linearised at the last bag pressure */
        if (fans_on)
            lcac_fans_flow(p, p->fan_design_speed_rpm, mem->p_bag_psf, &frame.fan);
        assert_int_equal(lcac_cushion_step(p, mem, &frame, out), LCAC_OK);
        const double after = mem->p_psf[0] + mem->p_psf[1] + mem->p_psf[2] + mem->p_bag_psf;
        if (fabs(after - before) < 1e-11 * fabs(after))
            return f;
    }
    return max_frames;
}

void assert_close(double a, double b, double tol, const char *what)
{
    double scale = fabs(a) > fabs(b) ? fabs(a) : fabs(b);
    if (scale < 1.0)
        scale = 1.0;
    if (!(fabs(a - b) <= tol * scale))
        fail_msg("%s: %.17g vs %.17g (tolerance %g)", what, a, b, tol);
}

void fixture_run_start(fixture_run *r, const char *name, const char *text,
                       enum lcac_visual_mode visual)
{
    char err[LCAC_ERR_LEN];
    r->craft = fixture_craft();
    assert_int_equal(lcac_load_types(NULL, &r->types, err, sizeof err), 0);
    const int rc = text ? lcac_config_parse_scenario(name, text, strlen(text), &r->types, &r->sc,
                                                     err, sizeof err)
                        : lcac_load_scenario(name, &r->types, &r->sc, err, sizeof err);
    if (rc != 0)
        fail_msg("%s", err);
    if (lcac_sim_init(&r->sim, &r->craft, &r->sc, visual, err, sizeof err) != 0)
        fail_msg("%s", err);
}

void fixture_run_frame(fixture_run *r, lcac_frame_record *rec)
{
    char err[LCAC_ERR_LEN];
    if (lcac_sim_frame(&r->sim, rec, err, sizeof err) != 0)
        fail_msg("%s", err);
}

void fixture_run_end(fixture_run *r)
{
    lcac_sim_destroy(&r->sim);
    lcac_scenario_destroy(&r->sc);
}
