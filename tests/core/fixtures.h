/*
 * fixtures.h - what the core tests share: the shipped craft, its mass
 * properties, and an overland input for a level craft over flat ground.
 */
#ifndef LCAC_TEST_FIXTURES_H
#define LCAC_TEST_FIXTURES_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>

#include <cmocka.h>

#include "lcac/craft.h"
#include "lcac/cushion.h"
#include "lcac/state.h"
#include "sim.h"

/* The built-in craft (deploy/craft/lcac.yaml); fails the test if it does not load. */
lcac_craft_params fixture_craft(void);

/* Mass properties for a gross weight, CG above the GC. */
lcac_mass_props fixture_mass(const lcac_craft_params *p, double weight_lbf);

/* A level craft, heading north, GC's skirt edge gap_ft above flat ground at
 * altitude 0, fans at design speed at bag pressure p_bag_psf, friction mu. */
void fixture_level_input(const lcac_craft_params *p, double weight_lbf, double gap_ft,
                         double p_bag_psf, lcac_cushion_input *in);

/* Steps the overland model with in held until the pressures stop changing
 * (at most max_frames); returns the frames taken.  When in's fan flow is
 * positive the fans run at design speed, their curve linearised at each
 * frame's previous bag pressure, as the propulsion model does. */
int fixture_settle(const lcac_craft_params *p, lcac_cushion_memory *mem,
                   const lcac_cushion_input *in, lcac_cushion_output *out, int max_frames);

/* A scenario run through lcac-sim's executive with the shipped craft and
 * terrain types. */
typedef struct fixture_run {
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario sc;
    lcac_sim sim;
} fixture_run;

/* Start the scenario text (name stands for its file in messages) or, text
 * NULL, the built-in scenario or scenario file name; fails the test on
 * any error. */
void fixture_run_start(fixture_run *r, const char *name, const char *text,
                       enum lcac_visual_mode visual);
/* One frame; fails the test when the executive refuses it. */
void fixture_run_frame(fixture_run *r, lcac_frame_record *rec);
void fixture_run_end(fixture_run *r);

/* |a - b| <= tol * max(1, |a|, |b|) */
void assert_close(double a, double b, double tol, const char *what);

#endif
