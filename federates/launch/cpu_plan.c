/*
 * cpu_plan.c - where each federate runs (cpu_plan.h).
 */
#define _GNU_SOURCE /* sched_getaffinity, CPU_* */
#include "cpu_plan.h"

#include <errno.h>
#include <sched.h>
#include <stdio.h>
#include <string.h>

int lcac_cpu_plan_on_path(const char *role, int standby)
{
    return !standby && (strcmp(role, "motion") == 0 || strcmp(role, "overland") == 0 ||
                        strcmp(role, "propulsion") == 0);
}

int lcac_cpu_plan_below_path(const char *role)
{
    return strcmp(role, "scenario") == 0 || strcmp(role, "media") == 0 ||
           strcmp(role, "weight") == 0;
}

/* Append "A" or "A-B" (with a comma after the first) to buf; -1 if it does not fit. */
static int append_range(char *buf, size_t size, size_t *len, int a, int b)
{
    const int w = a == b ? snprintf(buf + *len, size - *len, "%s%d", *len ? "," : "", a)
                         : snprintf(buf + *len, size - *len, "%s%d-%d", *len ? "," : "", a, b);
    if (w < 0 || (size_t)w >= size - *len)
        return -1;
    *len += (size_t)w;
    return 0;
}

int lcac_cpu_plan(char *path, size_t path_size, char *rest, size_t rest_size, char *err,
                  size_t err_size)
{
    cpu_set_t set;
    if (sched_getaffinity(0, sizeof set, &set) != 0) {
        snprintf(err, err_size, "--pin: sched_getaffinity: %s", strerror(errno));
        return -1;
    }
    if (CPU_COUNT(&set) < 2) {
        snprintf(err, err_size, "--pin needs at least 2 CPUs, this process may use %d",
                 CPU_COUNT(&set));
        return -1;
    }
    int first = -1;
    size_t len = 0;
    rest[0] = '\0';
    for (int c = 0; c < CPU_SETSIZE; c++) {
        if (!CPU_ISSET(c, &set))
            continue;
        if (first < 0) {
            first = c;
            continue;
        }
        int last = c; /* a run of consecutive CPUs: one range */
        while (last + 1 < CPU_SETSIZE && CPU_ISSET(last + 1, &set))
            last++;
        if (append_range(rest, rest_size, &len, c, last) != 0) {
            snprintf(err, err_size, "--pin: the list of CPUs is too long");
            return -1;
        }
        c = last;
    }
    if (snprintf(path, path_size, "%d", first) >= (int)path_size) {
        snprintf(err, err_size, "--pin: the list of CPUs is too long");
        return -1;
    }
    return 0;
}
