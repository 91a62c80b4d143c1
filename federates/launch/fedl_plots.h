/*
 * fedl_plots.h - lcac-federation's plots of a run (the list and the
 * files: fedl_plot_script.h).
 */
#ifndef LCAC_FEDL_PLOTS_H
#define LCAC_FEDL_PLOTS_H

#include "fedl_args.h"

/* OUT/plots.gp and OUT/plot-data/ from the trajectory CSV (craft 1's with
 * several craft), the scenario's ground and the craft, and, when gnuplot
 * is on PATH, the PNGs it draws; a message on stderr either way. */
void lcac_fedl_plots(const lcac_fedl_options *o);

#endif
