/*
 * config_types.c - the terrain-type table (deploy/terrain/types.yaml): the
 * friction coefficient of skirt and hull on each kind of ground (the
 * paper's "Surface Data"), the skirt drag coefficient on cushion (the drag
 * of the skirt's fingers brushing the ground, as a share of the weight at
 * zero gap; resistance.c has the drag law; a type without the key has
 * none), and which kinds are water.
 *
 *     types:
 *       - {name: concrete, friction_coef: 0.35, skirt_drag_coef: 0.02}
 *       - {name: water,    friction_coef: 0.0, skirt_drag_coef: 0.0, water: true}
 *
 * A type's index in the table is its number everywhere else (terrain
 * bands, the triangle database, the media topic), so the order of the file
 * matters and names must be unique.
 */
#include <stdlib.h>
#include <string.h>

#include "lcac/config.h"
#include "yaml_doc.h"

/* Friction coefficients outside this range are taken for typing errors. */
#define TYPES_FRICTION_MAX LCAC_FRICTION_COEF_MAX
/* A skirt drag above half the weight is no ground a craft hovers over. */
#define TYPES_SKIRT_DRAG_MAX LCAC_SKIRT_DRAG_COEF_MAX

static int read_type(const lcac_ymap *root, yaml_node_t *seq, size_t i, lcac_terrain_types *t)
{
    static const char *const keys[] = {"name", "friction_coef", "skirt_drag_coef", "water", NULL};
    lcac_terrain_type *ty = &t->types[i];
    lcac_ymap m;
    int prev;

    if (lcac_ymap_item(root, "types", seq, i, keys, &m) != 0 ||
        lcac_ymap_string(&m, "name", ty->name, sizeof ty->name) != 0 ||
        lcac_ymap_number(&m, "friction_coef", &ty->friction_coef) != 0 ||
        lcac_ymap_number_opt(&m, "skirt_drag_coef", &ty->skirt_drag_coef) != 0 ||
        lcac_ymap_bool_opt(&m, "water", &ty->is_water) != 0)
        return -1;
    if (ty->name[0] == '\0')
        return lcac_ymap_fail(&m, "name", "a type needs a name");
    prev = lcac_terrain_types_find(t, ty->name);
    if (prev >= 0)
        return lcac_ymap_fail(&m, "name", "duplicate type name '%s' (first as types[%d])", ty->name,
                              prev);
    if (!(ty->friction_coef >= 0.0 && ty->friction_coef <= TYPES_FRICTION_MAX))
        return lcac_ymap_fail(&m, "friction_coef", "must be in [0, %g], got %g", TYPES_FRICTION_MAX,
                              ty->friction_coef);
    if (!(ty->skirt_drag_coef >= 0.0 && ty->skirt_drag_coef <= TYPES_SKIRT_DRAG_MAX))
        return lcac_ymap_fail(&m, "skirt_drag_coef", "must be in [0, %g], got %g",
                              TYPES_SKIRT_DRAG_MAX, ty->skirt_drag_coef);
    return 0;
}

/* Contract (config.h): 1..LCAC_MAX_TERRAIN_TYPES types; on error *out is zeroed. */
int lcac_config_parse_types(const char *name, const char *text, size_t len, lcac_terrain_types *out,
                            char *err, size_t err_size)
{
    static const char *const keys[] = {"types", "format", NULL};
    lcac_terrain_types t;
    lcac_ydoc d;
    lcac_ymap root;
    yaml_node_t *seq = NULL;
    size_t i, n = 0;
    int rc;

    memset(out, 0, sizeof *out);
    memset(&t, 0, sizeof t);
    if (lcac_ydoc_parse(&d, name, text, len, err, err_size) != 0)
        return -1;
    rc = lcac_ydoc_root(&d, keys, &root);
    if (rc == 0)
        rc = lcac_ymap_format(&root, LCAC_TYPES_FORMAT);
    if (rc == 0)
        rc = lcac_ymap_seq(&root, "types", &seq, &n);
    if (rc == 0 && n == 0)
        rc = lcac_ymap_fail(&root, "types", "at least one terrain type is needed");
    if (rc == 0 && n > LCAC_MAX_TERRAIN_TYPES)
        rc = lcac_ymap_fail(&root, "types", "%zu types, at most %d", n, LCAC_MAX_TERRAIN_TYPES);
    for (i = 0; rc == 0 && i < n; i++) {
        rc = read_type(&root, seq, i, &t);
        t.n_types = (int)i + 1;
    }
    lcac_ydoc_destroy(&d);
    if (rc == 0)
        *out = t;
    return rc;
}

/* Contract (config.h): the file's path labels messages; on error *out is zeroed. */
static int parse_types(void *out, const char *path, const char *text, size_t len, char *err,
                       size_t err_size)
{
    return lcac_config_parse_types(path, text, len, out, err, err_size);
}

int lcac_config_load_types(const char *path, lcac_terrain_types *out, char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    return lcac_ydoc_load(path, parse_types, out, err, err_size);
}
