/*
 * fuzz_scenario - libFuzzer target: any bytes as a scenario file.  The
 * reader must answer with a scenario or an error message, never a crash,
 * a hang or a leak.
 */
#include <stddef.h>
#include <stdint.h>

#include "lcac/config.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const lcac_terrain_types types = {
        .types = {{.name = "concrete", .friction_coef = 0.35, .skirt_drag_coef = 0.05},
                  {.name = "sand", .friction_coef = 0.55, .skirt_drag_coef = 0.06},
                  {.name = "grass", .friction_coef = 0.3, .skirt_drag_coef = 0.055}},
        .n_types = 3};
    lcac_scenario sc;
    char err[LCAC_ERR_LEN];
    if (lcac_config_parse_scenario("fuzz.yaml", (const char *)data, size, &types, &sc, err,
                                   sizeof err) == 0)
        lcac_scenario_destroy(&sc);
    return 0;
}
