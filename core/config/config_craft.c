/*
 * config_craft.c - the craft parameter file (deploy/craft/lcac.yaml) into
 * an lcac_craft_params.
 *
 * The file is one flat mapping whose keys are exactly the field names of
 * lcac_craft_params (craft.h): every key required, no other key allowed,
 * numbers as plain YAML numbers, the vectors as sequences of 3 numbers and
 * fan_count an integer.  After reading, lcac_craft_params_check judges the
 * values, and its message gets the file and the line of the offending key.
 *
 * The list of fields below is the one place that maps keys to fields; the
 * size check after it fails to compile when a field is added to the struct
 * and not here.
 */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "lcac/config.h"
#include "yaml_doc.h"

enum field_kind { FIELD_NUMBER, FIELD_INT, FIELD_VEC3 };

/* X(name, kind): every field of lcac_craft_params, in the order of craft.h. */
#define CRAFT_FIELDS(X)                                 \
    X(air_density_slugft3, FIELD_NUMBER)                \
    X(p_atm_psf, FIELD_NUMBER)                          \
    X(gamma, FIELD_NUMBER)                              \
    X(discharge_coef, FIELD_NUMBER)                     \
    X(skirt_height_ft, FIELD_NUMBER)                    \
    X(seal_lift_ft, FIELD_NUMBER)                       \
    X(deform_loss_factor, FIELD_NUMBER)                 \
    X(skirt_leak_area_ft2, FIELD_NUMBER)                \
    X(min_depth_ft, FIELD_NUMBER)                       \
    X(bag_volume_ft3, FIELD_NUMBER)                     \
    X(feed_area_ft2, FIELD_NUMBER)                      \
    X(skirt_friction_weight_fraction, FIELD_NUMBER)     \
    X(skirt_full_deflection_ft, FIELD_NUMBER)           \
    X(skirt_deflection_rate_s, FIELD_NUMBER)            \
    X(friction_speed_band_fps, FIELD_NUMBER)            \
    X(hull_stiffness_lbfft, FIELD_NUMBER)               \
    X(hull_damping_lbfsft, FIELD_NUMBER)                \
    X(fan_count, FIELD_INT)                             \
    X(fan_shutoff_pressure_psf, FIELD_NUMBER)           \
    X(fan_flow_scale_cfs, FIELD_NUMBER)                 \
    X(fan_design_speed_rpm, FIELD_NUMBER)               \
    X(fan_lag_s, FIELD_NUMBER)                          \
    X(fan_min_slope_flow_cfs, FIELD_NUMBER)             \
    X(prop_shaft_power_hp, FIELD_NUMBER)                \
    X(prop_disc_diameter_ft, FIELD_NUMBER)              \
    X(prop_efficiency, FIELD_NUMBER)                    \
    X(prop_position_body_ft, FIELD_VEC3)                \
    X(bow_thruster_max_lbf, FIELD_NUMBER)               \
    X(bow_thruster_position_body_ft, FIELD_VEC3)        \
    X(rudder_area_ft2, FIELD_NUMBER)                    \
    X(rudder_lift_slope_per_rad, FIELD_NUMBER)          \
    X(rudder_stall_deg, FIELD_NUMBER)                   \
    X(rudder_post_stall_lift_fraction, FIELD_NUMBER)    \
    X(rudder_position_body_ft, FIELD_VEC3)              \
    X(aero_cda_x_ft2, FIELD_NUMBER)                     \
    X(aero_cda_y_ft2, FIELD_NUMBER)                     \
    X(aero_centre_body_ft, FIELD_VEC3)                  \
    X(skirt_drag_gap_scale_ft, FIELD_NUMBER)            \
    X(skirt_drag_speed_band_fps, FIELD_NUMBER)          \
    X(gyration_radius_ft, FIELD_VEC3)                   \
    X(gc_height_below_cg_ft, FIELD_NUMBER)              \
    X(pressure_sweeps, FIELD_INT)

/* The fields' sizes add up to the struct's (the two ints share one double's place). */
#define FIELD_SIZE(name, kind) +sizeof(((lcac_craft_params *)0)->name)
_Static_assert(sizeof(lcac_craft_params) - (0 CRAFT_FIELDS(FIELD_SIZE)) < sizeof(double),
               "a field of lcac_craft_params is missing from CRAFT_FIELDS");
#undef FIELD_SIZE

typedef struct craft_field {
    const char *name;
    size_t offset;
    enum field_kind kind;
} craft_field;

#define FIELD_ENTRY(name, kind) {#name, offsetof(lcac_craft_params, name), kind},
#define FIELD_NAME(name, kind) #name,

static int read_field(const lcac_ymap *root, const craft_field *f, lcac_craft_params *out)
{
    char *at = (char *)out + f->offset;

    switch (f->kind) {
    case FIELD_INT:
        return lcac_ymap_int(root, f->name, (int *)(void *)at);
    case FIELD_VEC3:
        return lcac_ymap_numbers(root, f->name, 3, (double *)(void *)at);
    case FIELD_NUMBER:
    default:
        return lcac_ymap_number(root, f->name, (double *)(void *)at);
    }
}

/*
 * The check's message begins "key 'NAME': "; put "FILE:LINE: " in front,
 * LINE being that of NAME's value in the file.
 */
static int check_fail(const lcac_ymap *root, const char *msg)
{
    char key[LCAC_YDOC_PATH_LEN] = "";
    const char *start = strchr(msg, '\'');
    const char *end = start ? strchr(start + 1, '\'') : NULL;
    int line;

    if (start && end && (size_t)(end - start - 1) < sizeof key) {
        memcpy(key, start + 1, (size_t)(end - start - 1));
        key[end - start - 1] = '\0';
    }
    line = lcac_ymap_line(root, key);
    return lcac_ydoc_fail(root->d, line, NULL, "%s", msg);
}

/* Contract (config.h): name labels messages; on error *out is zeroed. */
int lcac_config_parse_craft(const char *name, const char *text, size_t len, lcac_craft_params *out,
                            char *err, size_t err_size)
{
    static const craft_field fields[] = {CRAFT_FIELDS(FIELD_ENTRY)};
    static const char *const keys[] = {CRAFT_FIELDS(FIELD_NAME) "format", NULL};
    char msg[LCAC_ERR_LEN];
    lcac_craft_params p;
    lcac_ydoc d;
    lcac_ymap root;
    size_t i;
    int rc = 0;

    memset(out, 0, sizeof *out);
    memset(&p, 0, sizeof p);
    if (lcac_ydoc_parse(&d, name, text, len, err, err_size) != 0)
        return -1;
    rc = lcac_ydoc_root(&d, keys, &root);
    if (rc == 0)
        rc = lcac_ymap_format(&root, LCAC_CRAFT_FORMAT);
    for (i = 0; rc == 0 && i < sizeof fields / sizeof fields[0]; i++)
        rc = read_field(&root, &fields[i], &p);
    if (rc == 0 && lcac_craft_params_check(&p, msg, (int)sizeof msg) != 0)
        rc = check_fail(&root, msg);
    lcac_ydoc_destroy(&d);
    if (rc == 0)
        *out = p;
    return rc;
}

/* Contract (config.h): the file's path labels messages; on error *out is zeroed. */
static int parse_craft(void *out, const char *path, const char *text, size_t len, char *err,
                       size_t err_size)
{
    return lcac_config_parse_craft(path, text, len, out, err, err_size);
}

int lcac_config_load_craft(const char *path, lcac_craft_params *out, char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    return lcac_ydoc_load(path, parse_craft, out, err, err_size);
}

#undef FIELD_ENTRY
#undef FIELD_NAME
