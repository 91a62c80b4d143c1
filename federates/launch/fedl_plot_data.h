/*
 * fedl_plot_data.h - the series lcac-federation's plots draw that the
 * trajectory CSV does not hold as columns, derived from it, the craft and
 * the run's ground, into OUT/plot-data/ (whitespace-separated text, one
 * line per CSV row unless said):
 *
 * track.dat, the columns
 *    1 t_s                 2 north_ft            3 east_ft (the CG)
 *    4 cg_alt_ft           5 ground_alt_ft (the terrain under the CG)
 *    6 cg_height_ft        the CG above that ground: the heave over the terrain
 *    7 skirt_gap_min_ft    8 skirt_gap_mean_ft: the skirt edge above the
 *                          terrain at the 25 grid points (geometry.h), the
 *                          least and the mean; negative where the skirt is
 *                          pressed into the ground
 *    9 escape_gap_ft       the model's escape area (CSV escape_area_ft2) over
 *                          the skirt's perimeter: its mean effective gap
 *   10 speed_kn            over the ground (horizontal, NED)
 *   11 forward_speed_kn    body u
 *   12 heading_deg         the CSV's yaw, -180..180 from north
 *   13 course_deg          the direction of travel; NaN below 0.5 kn
 *
 * footprints.dat: the hard structure (the hull's 80 x 40 ft rectangle of
 * grid points, geometry.h) at intervals along the track, as NED from the
 * CG's position and attitude: each its outline "east north" (5 points,
 * closed), a blank line, a line from the GC to the bow, a blank line.
 * footprint-labels.dat: "east north t_s" beside each footprint.
 */
#ifndef LCAC_FEDL_PLOT_DATA_H
#define LCAC_FEDL_PLOT_DATA_H

#include <stddef.h>

#include "fedl_plot_track.h"
#include "ground.h"
#include "lcac/craft.h"
#include "lcac/state.h"

#define LCAC_FEDL_KNOT_FPS (6076.12 / 3600.0) /* one knot, ft/s */
#define LCAC_FEDL_MAX_FOOTPRINTS 60

/* track.dat at path, and into *moving_rows how many rows have a course
 * (0: the course would be a plot of nothing).  0, or -1 with err. */
int lcac_fedl_series_write(const lcac_fedl_track *t, const lcac_ground *g,
                           const lcac_craft_params *craft, const lcac_mass_props *mass,
                           const char *path, size_t *moving_rows, char *err, size_t err_size);

/* footprints.dat and footprint-labels.dat: one at the start, then one each
 * time the CG has gone spacing_ft on (widened so that a long run has at
 * most LCAC_FEDL_MAX_FOOTPRINTS) or turned 20 deg, and one at the end.
 * The count drawn into *count, and the spacing used into *spacing_ft.
 * 0, or -1 with err. */
int lcac_fedl_footprints_write(const lcac_fedl_track *t, const lcac_mass_props *mass,
                               const char *outline_path, const char *label_path,
                               double *spacing_ft, int *count, char *err, size_t err_size);

/* The hard structure's length (bow to stern) and beam, ft. */
double lcac_fedl_craft_length_ft(void);
double lcac_fedl_craft_beam_ft(void);

#endif
