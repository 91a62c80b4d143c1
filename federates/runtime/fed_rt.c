/*
 * fed_rt.c - SCHED_FIFO and locked memory for a federate (fed_rt.h).
 */
#define _GNU_SOURCE /* pthread_setschedparam on the calling thread alone */
#include "fed_rt.h"

#include <errno.h>
#include <pthread.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>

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
