/*
 * fed_rt.c - SCHED_FIFO, locked memory, CPUs and the CPU latency request
 * of a federate (fed_rt.h).
 */
#define _GNU_SOURCE /* pthread_setschedparam on the calling thread alone */
#include "fed_rt.h"

#include <errno.h>
#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/mman.h>
#include <unistd.h>

int lcac_fed_rt_apply(int priority, char *err, size_t err_size, char *warning,
                      size_t warning_size)
{
    warning[0] = '\0';
    if (priority < 1 || priority > LCAC_FED_RT_PRIORITY_MAX) {
        snprintf(err, err_size, "--rt-priority %d: a priority 1..%d", priority,
                 LCAC_FED_RT_PRIORITY_MAX);
        return -1;
    }
    /* the thread, not the process: federates hosted as threads of one
     * lcac-host each set their own */
    const struct sched_param sp = {.sched_priority = priority};
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) {
        snprintf(err, err_size, "--rt-priority %d: SCHED_FIFO refused: %s (needs root or "
                 "CAP_SYS_NICE, or RLIMIT_RTPRIO >= %d: ulimit -r)", priority, strerror(rc),
                 priority);
        return -1;
    }
    /* MCL_ONFAULT: pages are locked as they are touched, not all faulted
     * in now (a sanitizer's terabytes of reserved shadow would be) */
#ifdef MCL_ONFAULT
    const int flags = MCL_CURRENT | MCL_FUTURE | MCL_ONFAULT;
#else
    const int flags = MCL_CURRENT | MCL_FUTURE;
#endif
    if (mlockall(flags) != 0)
        snprintf(warning, warning_size, "mlockall: %s (memory not locked: page faults may "
                 "delay a frame; needs CAP_IPC_LOCK or ulimit -l)", strerror(errno));
    return 0;
}

/* One CPU number at *s, 0..LCAC_FED_CPU_MAX; s advanced past it. */
static int cpu_number(const char **s, int *cpu)
{
    if (**s < '0' || **s > '9')
        return -1;
    char *end;
    const long v = strtol(*s, &end, 10);
    if (v > LCAC_FED_CPU_MAX)
        return -1;
    *cpu = (int)v;
    *s = end;
    return 0;
}

/* list -> set: comma-separated CPUs and ranges LO-HI, LO <= HI. */
static int cpus_parse(const char *list, cpu_set_t *set)
{
    CPU_ZERO(set);
    const char *s = list;
    if (!s || !*s)
        return -1;
    for (;;) {
        int lo, hi;
        if (cpu_number(&s, &lo) != 0)
            return -1;
        hi = lo;
        if (*s == '-') {
            s++;
            if (cpu_number(&s, &hi) != 0 || hi < lo)
                return -1;
        }
        for (int c = lo; c <= hi; c++)
            CPU_SET(c, set);
        if (*s == '\0')
            return 0;
        if (*s++ != ',')
            return -1;
    }
}

int lcac_fed_cpus_check(const char *list, char *err, size_t err_size)
{
    cpu_set_t set;
    if (cpus_parse(list, &set) == 0)
        return 0;
    snprintf(err, err_size, "not a list of CPUs 0..%d such as 1, 0-3 or 0,2-3: '%s'",
             LCAC_FED_CPU_MAX, list ? list : "");
    return -1;
}

int lcac_fed_cpus_apply(const char *list, char *err, size_t err_size)
{
    cpu_set_t set;
    if (cpus_parse(list, &set) != 0) {
        char why[160];
        lcac_fed_cpus_check(list, why, sizeof why);
        snprintf(err, err_size, "--cpus: %s", why);
        return -1;
    }
    /* the thread, as the priority: federates of one lcac-host set their own */
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (rc != 0) {
        snprintf(err, err_size, "--cpus %s: %s (none of them a CPU this process may use? "
                 "see nproc, taskset -p)", list, strerror(rc));
        return -1;
    }
    return 0;
}

int lcac_fed_cpu_latency_hold(int latency_us, char *err, size_t err_size)
{
    if (latency_us < 0 || latency_us > LCAC_FED_CPU_LATENCY_US_MAX) {
        snprintf(err, err_size, "--cpu-latency-us %d: microseconds 0..%d", latency_us,
                 LCAC_FED_CPU_LATENCY_US_MAX);
        return -1;
    }
    const int fd = open(LCAC_FED_CPU_LATENCY_PATH, O_WRONLY | O_CLOEXEC);
    if (fd < 0) {
        const int denied = errno == EACCES || errno == EPERM;
        snprintf(err, err_size, "--cpu-latency-us %d: cannot open %s: %s%s", latency_us,
                 LCAC_FED_CPU_LATENCY_PATH, strerror(errno), denied ? " (needs root)" : "");
        return -1;
    }
    /* the kernel takes the request as a binary 32-bit integer */
    const int32_t value = latency_us;
    if (write(fd, &value, sizeof value) != (ssize_t)sizeof value) {
        snprintf(err, err_size, "--cpu-latency-us %d: writing %s: %s", latency_us,
                 LCAC_FED_CPU_LATENCY_PATH, strerror(errno));
        close(fd);
        return -1;
    }
    return fd;
}

void lcac_fed_cpu_latency_release(int fd)
{
    if (fd >= 0)
        close(fd);
}
