/*
 * world.c - the craft, the terrain types, the scenario and its frames
 * (world.h).
 */
#include "world.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "ground.h"
#include "load.h"

long long lcac_sim_frame_count(const lcac_scenario *scenario)
{
    return (long long)floor(scenario->duration_s * LCAC_TICKS_PER_S / LCAC_FRAME_TICKS + 1e-9);
}

int lcac_world_load(lcac_world *w, const char *scenario, char *err, size_t err_size)
{
    memset(w, 0, sizeof *w);
    if (lcac_load_craft(NULL, &w->craft, err, err_size) != 0 ||
        lcac_load_types(NULL, &w->types, err, err_size) != 0 ||
        lcac_load_scenario(scenario, &w->types, &w->scenario, err, err_size) != 0)
        return -1;
    w->loaded = 1;
    if (lcac_ground_take_origin(&w->scenario, err, err_size) != 0)
        return -1;
    w->frames = lcac_sim_frame_count(&w->scenario);
    if (w->frames < 1) {
        snprintf(err, err_size, "scenario '%s' has no frame", w->scenario.name);
        return -1;
    }
    return 0;
}

int lcac_world_set_duration(lcac_world *w, double duration_s, char *err, size_t err_size)
{
    if (duration_s <= 0.0)
        return 0;
    w->scenario.duration_s = duration_s;
    w->frames = lcac_sim_frame_count(&w->scenario);
    if (w->frames < 1) {
        snprintf(err, err_size, "scenario '%s' has no frame in %g s", w->scenario.name, duration_s);
        return -1;
    }
    return 0;
}

int lcac_scenario_mass(const lcac_craft_params *craft, const lcac_scenario *sc,
                       lcac_mass_props *mass, char *err, size_t err_size)
{
    if (lcac_mass_props_from_weight(craft, sc->gross_weight_lbf, sc->cg_shift_body_ft, mass) != 0) {
        snprintf(err, err_size, "scenario '%s': bad weight %g lbf", sc->name,
                 sc->gross_weight_lbf);
        return -1;
    }
    return 0;
}

void lcac_world_destroy(lcac_world *w)
{
    if (w->loaded)
        lcac_scenario_destroy(&w->scenario);
    w->loaded = 0;
}
