/*
 * load.h - finding the craft, the terrain types and a scenario: a file the
 * user names, or the built-in copy of deploy/ compiled into the program.
 */
#ifndef LCAC_LOAD_H
#define LCAC_LOAD_H

#include <stddef.h>
#include <stdio.h>

#include "lcac/craft.h"
#include "lcac/scenario.h"

/* path NULL: the built-in craft/lcac.yaml.  0, or -1 with err. */
int lcac_load_craft(const char *path, lcac_craft_params *out, char *err, size_t err_size);

/* path NULL: the built-in terrain/types.yaml. */
int lcac_load_types(const char *path, lcac_terrain_types *out, char *err, size_t err_size);

/* A built-in scenario by name ("hover"), or a file when the argument
 * contains a '/' or ends in ".yaml". */
int lcac_load_scenario(const char *name_or_path, const lcac_terrain_types *types,
                       lcac_scenario *out, char *err, size_t err_size);

/* Lists the built-in scenarios, one "  name  description" line each. */
void lcac_list_scenarios(FILE *f, const lcac_terrain_types *types);

#endif
