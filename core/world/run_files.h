/*
 * run_files.h - everything a run reads, loaded and checked in one call:
 * the craft, the terrain types, the scenario, and the terrain database
 * and feature file the scenario names.
 *
 * lcac-sim loads its run with it, and lcac-federation calls it before it
 * starts a federate, with the built-in craft and types the federates use:
 * a bad file is then one message naming its file and line, not eight
 * federates failing after they joined.
 */
#ifndef LCAC_RUN_FILES_H
#define LCAC_RUN_FILES_H

#include <stddef.h>

#include "lcac/craft.h"
#include "lcac/scenario.h"

typedef struct lcac_run_files {
    lcac_craft_params craft;
    lcac_terrain_types types;
    lcac_scenario scenario;
} lcac_run_files;

/* The scenario (a built-in name or a file, as lcac_load_scenario), the
 * craft and types files (NULL: the built-in ones), and the ground the
 * scenario names, built once to check it and freed.  0 with out filled
 * (free it with lcac_run_files_destroy), or -1 with err and nothing to free. */
int lcac_run_files_load(const char *scenario, const char *craft_path, const char *types_path,
                        lcac_run_files *out, char *err, size_t err_size);

void lcac_run_files_destroy(lcac_run_files *r);

#endif
