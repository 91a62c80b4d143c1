/*
 * fed_snapshots.c - the snapshots' names, the instructor's book of them
 * and each federate's pruning of its files (fed_snapshots.h).
 */
#include "fed_snapshots.h"

#include <dirent.h>
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void lcac_fed_snapshot_name(long long tick, char *name, size_t size)
{
    snprintf(name, size, LCAC_FED_SNAPSHOT_PREFIX "%lld", tick);
}

long long lcac_fed_snapshot_tick(const char *name)
{
    const size_t n = strlen(LCAC_FED_SNAPSHOT_PREFIX);
    if (strncmp(name, LCAC_FED_SNAPSHOT_PREFIX, n) != 0 || name[n] < '0' || name[n] > '9')
        return -1;
    char *end;
    errno = 0;
    const long long tick = strtoll(name + n, &end, 10);
    return errno || *end != '\0' ? -1 : tick;
}

void lcac_fed_snapshot_note(lcac_fed_snapshot_book *b, long long tick, long long origin)
{
    if (b->n == LCAC_FED_SNAPSHOTS_KEPT) {
        memmove(&b->kept[0], &b->kept[1], (size_t)(b->n - 1) * sizeof b->kept[0]);
        b->n--;
    }
    b->kept[b->n].tick = tick;
    b->kept[b->n].origin = origin;
    b->n++;
}

int lcac_fed_snapshot_find(const lcac_fed_snapshot_book *b, long long run_tick,
                           long long before_tick)
{
    int best = -1;
    for (int i = 0; i < b->n; i++) {
        const long long t = b->kept[i].tick - b->kept[i].origin;
        if (t <= run_tick && b->kept[i].tick < before_tick &&
            (best < 0 || t >= b->kept[best].tick - b->kept[best].origin))
            best = i; /* i is newer than best: of equal run times the newest */
    }
    return best;
}

static int descending(const void *a, const void *b)
{
    const long long x = *(const long long *)a, y = *(const long long *)b;
    return (x < y) - (x > y);
}

/* The snapshot ticks of save_dir's folders, newest first, into ticks
 * (at most max): how many, or -1. */
static int snapshot_ticks(const char *save_dir, long long *ticks, int max)
{
    DIR *d = opendir(save_dir);
    if (!d)
        return -1;
    int n = 0;
    for (struct dirent *e; (e = readdir(d)) != NULL && n < max;) {
        const long long t = lcac_fed_snapshot_tick(e->d_name);
        if (t >= 0)
            ticks[n++] = t;
    }
    closedir(d);
    qsort(ticks, (size_t)n, sizeof ticks[0], descending);
    return n;
}

int lcac_fed_snapshot_prune(const char *save_dir, const char *federate)
{
    /* a day of snapshots at 1 s is 86,400: far more than any folder
     * holds, since every snapshot beyond the kept is pruned as it comes */
    enum { MAX_SEEN = 4096 };
    long long ticks[MAX_SEEN];
    const int n = snapshot_ticks(save_dir, ticks, MAX_SEEN);
    int deleted = 0;
    for (int i = LCAC_FED_SNAPSHOTS_KEPT + 1; i < n; i++) {
        char name[64], path[4096];
        lcac_fed_snapshot_name(ticks[i], name, sizeof name);
        snprintf(path, sizeof path, "%s/%s/%s.save", save_dir, name, federate);
        if (unlink(path) == 0)
            deleted++;
        snprintf(path, sizeof path, "%s/%s", save_dir, name);
        (void)rmdir(path); /* fails, as it should, while another federate's file is there */
    }
    return n < 0 ? -1 : deleted;
}
