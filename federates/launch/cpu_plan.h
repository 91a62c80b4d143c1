/*
 * cpu_plan.h - where each federate runs: lcac-federation --pin (which
 * CPUs) and --rt-priority (which priority, off the path one lower).
 *
 * On a host with few cores a lockstep frame is bound by its critical path,
 * CraftState(T) -> overland and propulsion -> their forces -> motion
 * (federates/README.md).  With those three on a core of their own, each
 * hop wakes a thread on a core that is awake, not a halted one, and no
 * federate off the path (scenario, media, visual, weight, the recorder,
 * a standby) preempts them; those share the other cores.  Measured in
 * tests/bench/README.md ("Pinned").
 */
#ifndef LCAC_CPU_PLAN_H
#define LCAC_CPU_PLAN_H

#include <stddef.h>

/* The roles on the critical path's core (a standby is not). */
int lcac_cpu_plan_on_path(const char *role, int standby);

/* With --rt-priority P, the federate processes that run at P - 1:
 * nothing waits for their output before the next frame (scenario: the
 * controls feed only propulsion's thrust; media; weight), so at a release
 * the critical path runs first.  Measured in tests/bench/README.md (state
 * -> forces p50 0.70 -> 0.36 ms). */
int lcac_cpu_plan_below_path(const char *role);

/* From the CPUs this process may use (sched_getaffinity): path gets the
 * first, rest the others, as --cpus lists ("1-3").  0; or -1 with a
 * message in err when there are fewer than 2 or a list does not fit. */
int lcac_cpu_plan(char *path, size_t path_size, char *rest, size_t rest_size, char *err,
                  size_t err_size);

#endif
