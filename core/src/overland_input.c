/*
 * overland_input.c - the overland step's input from the frame's readings
 * (overland_input.h).
 */
#include "lcac/overland_input.h"

#include <string.h>

void lcac_overland_input(const lcac_craft_state *state,
                         const double terrain_alt_ft[LCAC_GRID_POINTS],
                         const lcac_media_sample *media, const lcac_terrain_types *types,
                         const lcac_fan_flow *fan, const lcac_mass_props *mass, double dt_s,
                         lcac_cushion_input *in)
{
    memset(in, 0, sizeof *in);
    in->state = *state;
    memcpy(in->terrain_alt_ft, terrain_alt_ft, sizeof in->terrain_alt_ft);
    memcpy(in->friction_coef, media->friction_coef, sizeof in->friction_coef);
    for (int i = 0; i < LCAC_SKIRT_SEGMENTS; i++) {
        const int t = media->type[i];
        in->skirt_drag_coef[i] =
            t >= 0 && t < types->n_types ? types->types[t].skirt_drag_coef : 0.0;
    }
    in->features = media->features;
    in->n_features = media->n_features;
    in->fan = *fan;
    in->mass = *mass;
    in->dt_s = dt_s;
}
