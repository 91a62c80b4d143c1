/*
 * scenario.c - what a loaded scenario answers during a run: the pilot's
 * controls at a time (the scenario federate publishes them each frame,
 * lcac-sim feeds them to the propulsion step), the terrain-type look-up by
 * name, and the release of what the reader allocated.
 */
#include <stdlib.h>
#include <string.h>

#include "lcac/scenario.h"

/*
 * Contract (scenario.h): index of the type called name, or -1 when there
 * is none (or t or name is NULL).  Names compare exactly, case included.
 */
int lcac_terrain_types_find(const lcac_terrain_types *t, const char *name)
{
    int i;

    if (!t || !name)
        return -1;
    for (i = 0; i < t->n_types && i < LCAC_MAX_TERRAIN_TYPES; i++)
        if (strcmp(t->types[i].name, name) == 0)
            return i;
    return -1;
}

static double lerp(double a, double b, double f)
{
    return a + f * (b - a);
}

static void controls_lerp(const lcac_controls *a, const lcac_controls *b, double f,
                          lcac_controls *out)
{
    int i;

    out->lift_throttle = lerp(a->lift_throttle, b->lift_throttle, f);
    out->rudder_deg = lerp(a->rudder_deg, b->rudder_deg, f);
    for (i = 0; i < 2; i++) {
        out->prop_pitch[i] = lerp(a->prop_pitch[i], b->prop_pitch[i], f);
        out->bow_thrust[i] = lerp(a->bow_thrust[i], b->bow_thrust[i], f);
        out->bow_azimuth_rad[i] = lerp(a->bow_azimuth_rad[i], b->bow_azimuth_rad[i], f);
    }
}

/*
 * Contract (scenario.h): the controls at t_s.  Before the first keyframe
 * (and for a NaN time) the first keyframe's; at or after the last the
 * last's; between two keyframes every field linearly interpolated, the
 * bow azimuths as plain numbers (no wrap at +-pi: a keyframe pair turns a
 * thruster the way its numbers say).  With no keyframes, all zero.
 */
void lcac_scenario_controls_at(const lcac_scenario *s, double t_s, lcac_controls *out)
{
    const lcac_control_keyframe *k;
    size_t lo, hi;

    memset(out, 0, sizeof *out);
    if (!s || !s->keyframes || s->n_keyframes == 0)
        return;
    k = s->keyframes;
    if (!(t_s > k[0].t_s)) {
        *out = k[0].controls;
        return;
    }
    if (t_s >= k[s->n_keyframes - 1].t_s) {
        *out = k[s->n_keyframes - 1].controls;
        return;
    }
    /* k[lo].t_s < t_s < k[hi].t_s, hi = lo + 1 when done */
    lo = 0;
    hi = s->n_keyframes - 1;
    while (hi - lo > 1) {
        size_t mid = lo + (hi - lo) / 2;
        if (k[mid].t_s <= t_s)
            lo = mid;
        else
            hi = mid;
    }
    controls_lerp(&k[lo].controls, &k[hi].controls, (t_s - k[lo].t_s) / (k[hi].t_s - k[lo].t_s),
                  out);
}

/* Contract (scenario.h): frees the features and keyframes and zeroes *s;
 * safe on a zeroed scenario, twice, and on NULL. */
void lcac_scenario_destroy(lcac_scenario *s)
{
    if (!s)
        return;
    free(s->features);
    free(s->keyframes);
    free(s->collisions);
    free(s->instructor);
    memset(s, 0, sizeof *s);
}
