/*
 * run_files.c - loading and checking every file of a run (run_files.h).
 */
#include "run_files.h"

#include <string.h>

#include "ground.h"
#include "load.h"

int lcac_run_files_load(const char *scenario, const char *craft_path, const char *types_path,
                        lcac_run_files *out, char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    if (lcac_load_types(types_path, &out->types, err, err_size) != 0 ||
        lcac_load_craft(craft_path, &out->craft, err, err_size) != 0 ||
        lcac_load_scenario(scenario, &out->types, &out->scenario, err, err_size) != 0)
        return -1;
    /* the terrain database and the feature file are read only when the
     * ground is built: build it here so that their errors come now */
    lcac_ground g;
    if (lcac_ground_build(&out->scenario, &g, err, err_size) != 0) {
        lcac_scenario_destroy(&out->scenario);
        return -1;
    }
    lcac_ground_destroy(&g);
    return 0;
}

void lcac_run_files_destroy(lcac_run_files *r)
{
    lcac_scenario_destroy(&r->scenario);
}
