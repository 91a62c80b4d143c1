/*
 * fedl_summary.h - what lcac-federation leaves of a run beside the
 * recorder's files: summary.txt (here) and the plots (fedl_plots.h).
 *
 * summary.txt is read by the tests and the benchmarks line by line (the
 * "federates:" block as one), so its layout is kept as it is.
 */
#ifndef LCAC_FEDL_SUMMARY_H
#define LCAC_FEDL_SUMMARY_H

#include "fedl_args.h"
#include "fedl_federate.h"
#include "fedl_plots.h" /* the plots, which lcac-federation makes after the summary */

/*
 * OUT/summary.txt: the run's options, the frames expected and recorded,
 * the final state and the maximum pressures from the trajectory CSV, what
 * the recorder refused, and each of kids[0..n)'s exit and last counters
 * (real time: each one's release period).  A message on stderr when it
 * cannot be written.
 */
void lcac_fedl_write_summary(const lcac_fedl_options *o, long long frames,
                             const lcac_fedl_federate *kids, int n, double wall_s,
                             double frozen_s);

#endif
