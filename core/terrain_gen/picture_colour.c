/*
 * picture_colour.c - the terrain types' colours (picture_colour.h).
 */
#include "picture_colour.h"

#include <string.h>

lcac_rgb lcac_picture_type_colour(const lcac_terrain_types *t, int type)
{
    static const struct {
        const char *name;
        lcac_rgb c;
    } named[] = {{"water", {40, 90, 200}},
                 {"sand", {225, 205, 120}},
                 {"grass", {80, 155, 60}},
                 {"marsh", {120, 125, 50}},
                 {"concrete", {165, 165, 165}}};
    static const lcac_rgb palette[] = {
        {200, 120, 80}, {150, 90, 160}, {90, 160, 160}, {200, 170, 60}};
    if (type < 0 || type >= t->n_types)
        return (lcac_rgb){0, 0, 0};
    for (size_t k = 0; k < sizeof named / sizeof named[0]; k++)
        if (strcmp(t->types[type].name, named[k].name) == 0)
            return named[k].c;
    if (t->types[type].is_water)
        return named[0].c;
    return palette[type % (int)(sizeof palette / sizeof palette[0])];
}
