/*
 * picture_colour.h - the colour each terrain type is drawn in, shared by
 * the raster picture (picture.c) and the annotated map's legend
 * (picture_map.c), so that the legend names the colours the map shows.
 */
#ifndef LCAC_PICTURE_COLOUR_H
#define LCAC_PICTURE_COLOUR_H

#include "lcac/scenario.h"

/* An 8-bit-per-channel colour, held as doubles so shading can scale it. */
typedef struct lcac_rgb {
    double r, g, b;
} lcac_rgb;

/* The colour of types' entry type: by its name (water blue, sand yellow,
 * grass green, marsh olive, concrete grey), any other water type blue,
 * others from a palette by index; black outside the table. */
lcac_rgb lcac_picture_type_colour(const lcac_terrain_types *types, int type);

#endif
