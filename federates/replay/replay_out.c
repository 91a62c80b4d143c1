/*
 * replay_out.c - the replay's recorder on a thread of its own (replay_out.h).
 */
#include "replay_out.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

/* mkdir -p dir: 0, or -1 with a message. */
static int make_dir(const char *dir, char *err, size_t err_size)
{
    char path[4096];
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
        return lcac_fed_fail(err, err_size, "--out: the folder's name is too long");
    for (char *p = path + 1;; p++) {
        const char c = *p;
        if (c != '/' && c != '\0')
            continue;
        *p = '\0';
        if (mkdir(path, 0755) != 0 && errno != EEXIST)
            return lcac_fed_fail(err, err_size, "cannot make the folder '%s': %s", path,
                                 strerror(errno));
        *p = c;
        if (c == '\0')
            return 0;
    }
}

static void *recorder_main(void *arg)
{
    replay_out *out = arg;
    out->rc = lcac_recorder_run(&out->o, &out->files, out->err, sizeof out->err);
    return NULL;
}

int replay_out_start(replay_out *out, const lcac_fed_options *base, const replay_tape *tape,
                     const char *dir, char *err, size_t err_size)
{
    memset(out, 0, sizeof *out);
    if (make_dir(dir, err, err_size) != 0)
        return -1;
    if (snprintf(out->db, sizeof out->db, "%s/recording.sqlite", dir) >= (int)sizeof out->db ||
        snprintf(out->csv, sizeof out->csv, "%s/trajectory.csv", dir) >= (int)sizeof out->csv)
        return lcac_fed_fail(err, err_size, "--out: the folder's name is too long");
    out->o = *base;
    snprintf(out->o.role, sizeof out->o.role, "recorder");
    snprintf(out->o.name, sizeof out->o.name, "recorder");
    out->o.craft_id = tape->craft_first;
    out->o.craft_count = tape->craft_count;
    out->files = (lcac_recorder_files){out->db, out->csv, tape->frames};
    if (pthread_create(&out->thread, NULL, recorder_main, out) != 0)
        return lcac_fed_fail(err, err_size, "cannot start the recorder's thread");
    return 0;
}

int replay_out_join(replay_out *out)
{
    pthread_join(out->thread, NULL);
    return out->rc;
}
