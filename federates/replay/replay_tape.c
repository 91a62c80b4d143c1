/*
 * replay_tape.c - a recording loaded for the replay (replay_tape.h).
 */
#include "replay_tape.h"

#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fom.h"
#include "rec_read.h"
#include "world.h" /* LCAC_FRAME_TICKS */

/* The topics the replay does not republish: each exercise has its own
 * statuses and its own commands. */
int replay_tape_replays(int topic)
{
    return topic != T_STATUS && topic != T_CONTROL;
}

/* A TerrainMedia's features in a buffer of their own (the scratch sample's
 * holds MAX_FEATURES); 0, or -1 out of memory. */
static int own_features(lcac_fom_TerrainMedia *m)
{
    dds_sequence_lcac_fom_Feature *seq = &m->features;
    lcac_fom_Feature *copy = NULL;
    if (seq->_length > 0) {
        copy = malloc(seq->_length * sizeof *copy);
        if (!copy)
            return -1;
        memcpy(copy, seq->_buffer, seq->_length * sizeof *copy);
    }
    seq->_buffer = copy;
    seq->_maximum = seq->_length;
    seq->_release = false;
    return 0;
}

/* Room for one more sample; 0, or -1 out of memory. */
static int grow(replay_tape *t, size_t *cap)
{
    if (t->n < *cap)
        return 0;
    const size_t want = *cap ? 2 * *cap : 4096;
    replay_sample *s = realloc(t->s, want * sizeof *s);
    if (!s)
        return -1;
    t->s = s;
    *cap = want;
    return 0;
}

/* One sample read into scratch, kept as the tape's next. */
static int keep(replay_tape *t, size_t *cap, int topic, const void *scratch, long long rowid)
{
    const rec_topic *rt = &rec_topics[topic];
    void *data = malloc(rt->fom->size);
    if (!data || grow(t, cap) != 0) {
        free(data);
        return -1;
    }
    memcpy(data, scratch, rt->fom->size);
    if (topic == T_MEDIA && own_features(data) != 0) {
        free(data);
        return -1;
    }
    t->s[t->n++] = (replay_sample){topic, rec_get_i64(data, rt->tick_off), rowid, data};
    return 0;
}

/* Every row of one topic onto the tape; 0, or -1 with a message. */
static int load_topic(replay_tape *t, size_t *cap, sqlite3 *db, int topic, const char *path,
                      char *err, size_t err_size)
{
    const rec_topic *rt = &rec_topics[topic];
    rec_cursor c;
    char why[512];
    if (rec_cursor_open(&c, db, rt, why, sizeof why) != 0)
        return lcac_fed_fail(err, err_size, "'%s' is no recording of lcac-recorder: %s", path,
                             why);
    void *scratch = calloc(1, rt->fom->size);
    lcac_fom_Feature features[lcac_fom_MAX_FEATURES];
    int rc = scratch ? 0 : lcac_fed_fail(err, err_size, "out of memory");
    long long rowid;
    while (rc == 0) {
        if (topic == T_MEDIA) {
            lcac_fom_TerrainMedia *m = scratch;
            m->features = (dds_sequence_lcac_fom_Feature){lcac_fom_MAX_FEATURES, 0, features, false};
        }
        const int got = rec_cursor_next(&c, scratch, &rowid, why, sizeof why);
        if (got == 0)
            break;
        if (got < 0)
            rc = lcac_fed_fail(err, err_size, "the recording '%s': %s", path, why);
        else if (keep(t, cap, topic, scratch, rowid) != 0)
            rc = lcac_fed_fail(err, err_size, "out of memory loading '%s'", path);
    }
    free(scratch);
    rec_cursor_close(&c);
    return rc;
}

static int by_tick(const void *a, const void *b)
{
    const replay_sample *x = a, *y = b;
    if (x->tick != y->tick)
        return x->tick < y->tick ? -1 : 1;
    if (x->topic != y->topic)
        return x->topic < y->topic ? -1 : 1;
    return x->rowid < y->rowid ? -1 : x->rowid > y->rowid;
}

/* The run's frames and craft, from its forces and its states. */
static int measure(replay_tape *t, const char *path, char *err, size_t err_size)
{
    long long last_forces = -1;
    int lo = 0, hi = -1;
    for (size_t i = 0; i < t->n; i++) {
        const replay_sample *s = &t->s[i];
        if (s->topic == T_OVERLAND && s->tick > last_forces)
            last_forces = s->tick;
        if (s->topic != T_STATE)
            continue;
        const int craft = rec_get_i32(s->data, rec_topics[T_STATE].fom->craft_offset);
        lo = hi < lo || craft < lo ? craft : lo;
        hi = craft > hi ? craft : hi;
    }
    if (last_forces < 0 || hi < lo)
        return lcac_fed_fail(err, err_size, "the recording '%s' holds no frame (no %s and %s)",
                             path, LCAC_TOPIC_OVERLAND_FORCES, LCAC_TOPIC_CRAFT_STATE);
    t->frames = last_forces / LCAC_FRAME_TICKS + 1;
    t->craft_first = lo;
    t->craft_count = hi - lo + 1;
    return 0;
}

/* The recording's object model is this program's, else refused. */
static int same_object_model(replay_tape *t, sqlite3 *db, const char *path, char *err,
                             size_t err_size)
{
    if (rec_read_fom_hash(db, path, &t->fom_hash, err, err_size) != 0)
        return -1;
    if (t->fom_hash == lcac_fom_hash())
        return 0;
    return lcac_fed_fail(err, err_size,
                         "the recording '%s' was made with object model hash 0x%016" PRIx64
                         ", this program's is 0x%016" PRIx64
                         ": recorded by a build of another idl/lcac.idl, its samples would be "
                         "misread",
                         path, t->fom_hash, lcac_fom_hash());
}

int replay_tape_load(replay_tape *t, const char *path, char *err, size_t err_size)
{
    memset(t, 0, sizeof *t);
    sqlite3 *db = rec_read_open(path, err, err_size);
    if (!db)
        return -1;
    int rc = same_object_model(t, db, path, err, err_size);
    size_t cap = 0;
    for (int i = 0; rc == 0 && i < T_COUNT; i++)
        if (replay_tape_replays(i))
            rc = load_topic(t, &cap, db, i, path, err, err_size);
    sqlite3_close(db);
    if (rc == 0) {
        qsort(t->s, t->n, sizeof *t->s, by_tick);
        rc = measure(t, path, err, err_size);
    }
    if (rc != 0)
        replay_tape_free(t);
    return rc;
}

size_t replay_tape_seek(const replay_tape *t, long long tick)
{
    size_t lo = 0, hi = t->n; /* the first of tick >= tick lies in [lo, hi] */
    while (lo < hi) {
        const size_t mid = lo + (hi - lo) / 2;
        if (t->s[mid].tick < tick)
            lo = mid + 1;
        else
            hi = mid;
    }
    return lo;
}

long long replay_tape_last_tick(const replay_tape *t)
{
    return t->n > 0 ? t->s[t->n - 1].tick : -1;
}

void replay_tape_free(replay_tape *t)
{
    for (size_t i = 0; i < t->n; i++) {
        if (t->s[i].topic == T_MEDIA)
            free(((lcac_fom_TerrainMedia *)t->s[i].data)->features._buffer);
        free(t->s[i].data);
    }
    free(t->s);
    memset(t, 0, sizeof *t);
}
