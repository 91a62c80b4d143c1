/*
 * bench_stats.h - the clock and the median the benchmarks quote
 * (figures are medians, so one preempted run does not move them).
 */
#ifndef LCAC_BENCH_STATS_H
#define LCAC_BENCH_STATS_H

#include <stddef.h>

/* CLOCK_MONOTONIC now, in seconds. */
double bench_now_s(void);

/* The median of v[0..n) (n > 0); sorts v in place. */
double bench_median(double *v, size_t n);

#endif
