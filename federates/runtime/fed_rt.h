/*
 * fed_rt.h - opt-in real-time scheduling of a federate's thread
 * (--rt-priority N, --spin-us US, --cpus LIST, --cpu-latency-us US; README.md,
 * "Benchmarks").
 *
 * On a shared, loaded host a frame's release is late by however long the
 * kernel keeps the woken thread off a core (ms under a load of 7 on 2
 * cores), and so is every sample's delivery.  SCHED_FIFO puts the
 * federate's thread ahead of every ordinary task; applied before the DDS
 * participant is created, Cyclone's receive and event threads, created
 * then with the default (inherited) scheduling, run at the same priority,
 * so delivery is not held back either.  mlockall keeps page faults out of
 * the frame.  A spin of the last US microseconds before a release
 * (lcac_fed_release_tick) leaves out the timer's wake-up latency, at the
 * price of that much CPU per release.
 */
#ifndef LCAC_FED_RT_H
#define LCAC_FED_RT_H

#include <stddef.h>

#define LCAC_FED_RT_PRIORITY_MAX 98 /* 99 is left to the kernel's own threads */
#define LCAC_FED_CPUS_LEN 64        /* a --cpus list, terminator included */
#define LCAC_FED_CPU_MAX 1023       /* the highest CPU number a list may name */
#define LCAC_FED_SPIN_US_MAX 1000
#define LCAC_FED_CPU_LATENCY_US_MAX 1000000
#define LCAC_FED_CPU_LATENCY_PATH "/dev/cpu_dma_latency"

/*
 * The calling thread to SCHED_FIFO at priority (1..LCAC_FED_RT_PRIORITY_MAX)
 * and the process's memory locked.  0; or -1 with a message in err when
 * SCHED_FIFO is refused (not root, no CAP_SYS_NICE, RLIMIT_RTPRIO too low).
 * A refused mlockall is not fatal: *warning gets a message (else "").
 */
int lcac_fed_rt_apply(int priority, char *err, size_t err_size, char *warning,
                      size_t warning_size);

/*
 * --cpus LIST: the CPUs the federate runs on, as taskset(1) lists them
 * ("1", "0-3", "0,2-3").  On a host with few cores the frame's critical
 * path (motion, overland, propulsion) runs faster on a core of its own:
 * its hops wake a thread on the same core instead of a halted one, and
 * nothing off the path preempts it (lcac-federation --pin).  Applied, like
 * the priority, before the participant, so Cyclone's threads inherit it.
 *
 * lcac_fed_cpus_check: 0 for a well-formed list, else -1 with a message.
 * lcac_fed_cpus_apply: the calling thread to those CPUs; 0, or -1 with a
 * message (a bad list, or one naming no CPU this process may use).
 */
int lcac_fed_cpus_check(const char *list, char *err, size_t err_size);
int lcac_fed_cpus_apply(const char *list, char *err, size_t err_size);

/*
 * --cpu-latency-us US: hold Linux's CPU latency request (PM QoS,
 * LCAC_FED_CPU_LATENCY_PATH) at US microseconds while the federate runs.
 * An idle CPU then takes no idle state slower than that to leave; at 0 it
 * polls instead of halting.  On a virtual machine a halted vCPU is woken
 * by the hypervisor, tens of microseconds, and every hop of a frame wakes
 * one (a sample's receive thread, the federate waiting for it): lockstep
 * in one lcac-host went from 8,363 to 10,695 and from 8,702 to 9,346
 * frames/s here with the request at 0, at the medians of two benchmark
 * runs (tests/bench/README.md, "Measured 2026-12-21").  The price is an idle CPU
 * that spins (power, and on a VM the host's CPU) for as long as it is held.
 * The request is the system's, the strictest of all those open wins, and
 * it ends when the file is closed (by lcac_fed_cpu_latency_release or the
 * process's exit).  Needs root (the file is the kernel's, mode 0600).
 *
 * lcac_fed_cpu_latency_hold: the open file (>= 0) that holds the request,
 * or -1 with a message in err.
 */
int lcac_fed_cpu_latency_hold(int latency_us, char *err, size_t err_size);
void lcac_fed_cpu_latency_release(int fd);

#endif
