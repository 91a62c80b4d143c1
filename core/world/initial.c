/*
 * initial.c - a run's initial conditions (initial.h).
 */
#include "initial.h"

#include <stdio.h>
#include <string.h>

#include "lcac/media.h"
#include "lcac/trim.h"

int lcac_initial_conditions(const lcac_craft_params *craft, const lcac_scenario *sc,
                            const lcac_ground *ground, const lcac_mass_props *mass,
                            lcac_initial *out, char *err, size_t err_size)
{
    lcac_controls c0;
    lcac_scenario_controls_at(sc, 0.0, &c0);
    lcac_trim_request req = {
        .craft = craft, .mass = *mass, .north_ft = sc->start_north_ft,
        .east_ft = sc->start_east_ft, .heading_rad = sc->start_heading_rad,
        .fan_speed_rpm = c0.lift_throttle * craft->fan_design_speed_rpm,
        .terrain_alt = lcac_ground_alt_ft, .terrain_ctx = ground};
    /* the trim sees the features near the start, as the overland step will */
    lcac_craft_state at_start;
    memset(&at_start, 0, sizeof at_start);
    lcac_state_set_euler(&at_start, 0.0, 0.0, sc->start_heading_rad);
    at_start.pos_ned_ft[0] = sc->start_north_ft;
    at_start.pos_ned_ft[1] = sc->start_east_ft;
    lcac_media_sample near;
    if (lcac_media_step(&ground->terrain, &ground->features, &at_start, mass->gc_offset_body_ft,
                        0, &near) != 0) {
        snprintf(err, err_size, "scenario '%s': %zu features within %.0f ft of the start, at most %d",
                 sc->name, near.n_features_total, LCAC_INFLUENCE_RADIUS_FT,
                 LCAC_MAX_FEATURES_PER_STEP);
        return -1;
    }
    req.features = near.features;
    req.n_features = near.n_features;
    lcac_trim_result trim;
    const int resting = sc->start == LCAC_START_RESTING;
    if ((resting ? lcac_trim_resting(&req, &trim) : lcac_trim_hover(&req, &trim)) != 0) {
        snprintf(err, err_size, "scenario '%s': no %s equilibrium found at N %.1f E %.1f ft",
                 sc->name, resting ? "resting" : "hover", sc->start_north_ft, sc->start_east_ft);
        return -1;
    }
    out->state = trim.state;
    out->state.vel_body_fps[0] = sc->start_speed_fps;
    memcpy(out->p_psf, trim.p_psf, sizeof out->p_psf);
    out->p_bag_psf = trim.p_bag_psf;
    out->fan_speed_rpm = resting ? 0.0 : req.fan_speed_rpm;
    return 0;
}
