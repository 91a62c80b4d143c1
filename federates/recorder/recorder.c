/*
 * recorder.c - the recorder federate's intake (recorder.h): it joins,
 * takes every topic's samples and records each as a row, or as a refusal,
 * follows the run's frames to know when it holds them all, and at the end
 * writes the CSV (rec_export.h) and resigns.  The tables are rec_schema.h's,
 * their columns as recorder.h lists them: a column per array element
 * (pos_ned_ft_0 ..), plain INTEGER, REAL and TEXT any SQL tool reads.
 *
 * Data flow: it reads every topic of the object model (idl/README.md, the
 * reader part of each topic's profile), takes what each reader holds, and
 * inserts every sample as a row of the topic's table.
 * It knows the run's length from the scenario (lcac_sim_frame_count) and
 * keeps, for each craft of its set (--craft ID --craft-count N), which of
 * the five topics the CSV needs it holds for each frame; when every frame of
 * every craft is complete (and after a short drain for the last samples
 * nobody waits for) it commits, writes the CSV from the database, the same
 * code as `lcac-recorder --export`, and resigns.  With N > 1 it writes one
 * CSV per craft, the CSV's name with "-craft-ID" before its extension
 * (trajectory.csv -> trajectory-craft-1.csv, ...), after indexing the
 * tables by craft and tick.  Inserts go in one transaction per frame (the
 * commit when the frame is complete for every craft, or when nothing
 * came), so 300 craft keep up.  Its
 * status tick is the last frame T whose row it holds, which is the
 * launcher's progress.  It is no input of anyone: the others' steps never
 * wait for it, so it must be READY before the scenario starts (the
 * volatile topics keep nothing for a late reader).  In lockstep the
 * scenario holds a frame while the recorder's tick is too far behind
 * (scenario.c), as the writers keep only the last 64 samples per craft.
 */
#include "recorder.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <sqlite3.h>

#include "fed_world.h"
#include "fed_ddslog.h"
#include "fed_hold.h"
#include "fed_input.h"
#include "fed_run.h"
#include "fom.h"
#include "fom_checks.h"
#include "rec_export.h"
#include "rec_refused.h"
#include "rec_schema.h"
#include "world.h"

#define REC_TAKE_BATCH 256
#define REC_DRAIN_S 0.5            /* after the last frame: what else is on the way */
#define REC_IDLE_SLEEP_NS 2000000L /* 2 ms between polls when nothing came */
#define REC_COMMIT_S 0.05          /* a transaction per 50 ms of frames at most */
#define REC_STATUS_FRAMES 8        /* the tick published at least every 8 frames */
#define REC_REFUSALS_LOGGED 10     /* per topic, as a federate input logs its first ten */
/* Per topic, the samples held while their writer's status is on its way:
 * the recorder takes all a reader has at once, so a writer's burst before
 * its status (300 craft's static data, frames of a loaded start) is held
 * whole, as the 2 s grace allows (fed_hold.h). */
#define REC_HOLD_SLOTS 4096

typedef struct recorder {
    lcac_fed *fed;
    sqlite3 *db;
    dds_entity_t readers[T_COUNT];
    sqlite3_stmt *insert[T_COUNT];
    sqlite3_stmt *refused_insert; /* the refused table (rec_refused.h) */
    lcac_fed_hold hold[T_COUNT];  /* samples whose writer's status is on its way */
    long long counts[T_COUNT];
    long long refused[T_COUNT];   /* samples refused, per topic */
    long long undecodable[LCAC_FED_DDSLOG_TOPICS]; /* of fed_ddslog.h's, those recorded */
    long long frames;             /* the run's frames: the scenario's, after the last reset */
    long long scenario_frames;    /* the scenario's own */
    int craft_id, ncraft;         /* the set: craft_id .. craft_id + ncraft - 1 */
    unsigned char *have;          /* frames x ncraft x REC_ROW_TOPICS: the craft's sample is held */
    int *held;                    /* frames: how many of have's ncraft x REC_ROW_TOPICS are set */
    long long complete;           /* frames with all five of every craft, counted from 0 */
    int in_txn;
} recorder;

static void recorder_close(recorder *r)
{
    for (int i = 0; i < T_COUNT; i++)
        if (r->insert[i])
            sqlite3_finalize(r->insert[i]);
    if (r->refused_insert)
        sqlite3_finalize(r->refused_insert);
    if (r->db) {
        if (r->in_txn)
            sqlite3_exec(r->db, "COMMIT", NULL, NULL, NULL);
        sqlite3_close(r->db);
    }
    free(r->have);
    free(r->held);
    for (int i = 0; i < T_COUNT; i++)
        lcac_fed_hold_destroy(&r->hold[i]);
    if (r->fed)
        lcac_fed_resign(r->fed);
}

static int recorder_open(recorder *r, const lcac_fed_options *o, const lcac_recorder_files *files,
                         char *err, size_t err_size)
{
    const char *path = files->db_path ? files->db_path : ":memory:";
    if (files->db_path)
        remove(files->db_path); /* a recording is of one run */
    /* NOMUTEX: the connection is this thread's alone, so SQLite need not
     * lock it on each of a row's binds (a column per array element) */
    if (sqlite3_open_v2(path, &r->db, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE |
                        SQLITE_OPEN_NOMUTEX, NULL) != SQLITE_OK) {
        lcac_fed_fail(err, err_size, "cannot create the recording '%s': %s", path,
                 r->db ? sqlite3_errmsg(r->db) : "out of memory");
        return -1;
    }
    /* a 32 MB page cache: 300 craft insert about 190,000 rows a second */
    if (rec_exec_sql(r->db,
                     "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL; PRAGMA cache_size=-32768",
                     err, err_size) != 0)
        return -1;
    for (int i = 0; i < T_COUNT; i++)
        if (rec_table_create(r->db, &rec_topics[i], &r->insert[i], err, err_size) != 0)
            return -1;
    if (rec_refused_create(r->db, &r->refused_insert, err, err_size) != 0)
        return -1;
    for (int i = 0; i < T_COUNT; i++)
        if (lcac_fed_hold_init_slots(&r->hold[i], rec_topics[i].fom->desc,
                                     rec_topics[i].fom->size, REC_HOLD_SLOTS) != 0) {
            lcac_fed_fail(err, err_size, "out of memory");
            return -1;
        }
    r->fed = lcac_fed_join(o, err, err_size);
    if (!r->fed)
        return -1;
    for (int i = 0; i < T_COUNT; i++) {
        dds_entity_t tp = lcac_fed_topic(r->fed, rec_topics[i].fom->desc, rec_topics[i].fom->name);
        const char *profile = rec_topics[i].fom->reader_profile;
        r->readers[i] = tp < 0 ? tp : lcac_fed_reader(r->fed, tp, profile);
        if (r->readers[i] < 0) {
            lcac_fed_fail(err, err_size, "cannot read the topic %s: %s", rec_topics[i].fom->name,
                     dds_strretcode(r->readers[i]));
            return -1;
        }
    }
    return 0;
}

/* The have flags of frame f: ncraft x REC_ROW_TOPICS. */
static size_t have_at(const recorder *r, long long f, int k, size_t slot)
{
    return ((size_t)f * (size_t)r->ncraft + (size_t)k) * REC_ROW_TOPICS + slot;
}

/* Note a sample of one of the CSV's topics for the progress (O(1): a
 * count per frame, so 300 craft cost no scan). */
static void note_frame(recorder *r, int topic, const void *s)
{
    int slot = -1;
    for (size_t i = 0; i < REC_ROW_TOPICS; i++)
        if (rec_row_topics[i] == topic)
            slot = (int)i;
    if (slot < 0)
        return;
    const size_t craft_off = rec_topics[topic].fom->craft_offset;
    const long long k = (long long)rec_get_i32(s, craft_off) - r->craft_id;
    if (k < 0 || k >= r->ncraft)
        return;
    const int64_t tick = rec_get_i64(s, rec_topics[topic].tick_off);
    if (tick < 0 || tick % LCAC_FRAME_TICKS != 0 || tick / LCAC_FRAME_TICKS >= r->frames)
        return;
    const long long f = tick / LCAC_FRAME_TICKS;
    unsigned char *h = &r->have[have_at(r, f, (int)k, (size_t)slot)];
    if (!*h) {
        *h = 1;
        r->held[f]++;
    }
    while (r->complete < r->frames && r->held[r->complete] == r->ncraft * (int)REC_ROW_TOPICS)
        r->complete++;
}

/* A RESET at tick R (fed_run.h) makes the run R / 5 frames longer than
 * the scenario: the recording goes on to R + the scenario's length; a
 * RESTORE at R of the save at S (origin O then) to R + the scenario's
 * length - (S - O). */
static int note_control(recorder *r, const lcac_fom_FederationControl *c, char *err,
                        size_t err_size)
{
    if (c->serial <= 0 || (c->command != lcac_fom_RESET && c->command != lcac_fom_RESTORE) ||
        c->tick < 0 || c->tick % LCAC_FRAME_TICKS != 0 || c->tick / LCAC_FRAME_TICKS > r->frames)
        return 0;
    long long done_ticks = 0; /* of the scenario, at the restore's tick */
    if (c->command == lcac_fom_RESTORE) {
        char name[LCAC_FED_NAME_LEN];
        long long s_tick, s_origin;
        if (lcac_fed_parse_restore(c->argument, name, sizeof name, &s_tick, &s_origin) != 0 ||
            (s_tick - s_origin) % LCAC_FRAME_TICKS != 0)
            return 0;
        done_ticks = s_tick - s_origin;
    }
    const long long frames =
        c->tick / LCAC_FRAME_TICKS + r->scenario_frames - done_ticks / LCAC_FRAME_TICKS;
    if (frames <= r->frames)
        return 0;
    const size_t per_frame = (size_t)r->ncraft * REC_ROW_TOPICS;
    unsigned char *have = realloc(r->have, (size_t)frames * per_frame);
    if (have)
        r->have = have;
    int *held = have ? realloc(r->held, (size_t)frames * sizeof *held) : NULL;
    if (!have || !held) {
        lcac_fed_fail(err, err_size, "out of memory");
        return -1;
    }
    r->held = held;
    memset(have + (size_t)r->frames * per_frame, 0, (size_t)(frames - r->frames) * per_frame);
    memset(held + r->frames, 0, (size_t)(frames - r->frames) * sizeof *held);
    lcac_fed_log(r->fed, "%s at tick %lld: recording %lld frames instead of %lld",
                 lcac_fed_command_name(c->command), (long long)c->tick, frames, r->frames);
    r->frames = frames;
    return 0;
}

/* Whether the recording takes a sample of its topic's owner as data: its
 * type's check (fom_checks.h, the federates' own) and, for a per-craft
 * type, a craft of the set.  1, or 0 with the reason in why. */
static int sample_checked(recorder *r, int topic_index, const void *sample, char *why,
                          size_t why_size)
{
    const rec_topic *t = &rec_topics[topic_index];
    const lcac_fed_validate_fn check = lcac_fed_validator(t->fom->desc);
    if (!check) {
        snprintf(why, why_size, "no check for the type %s", t->fom->desc->m_typename);
        return 0;
    }
    if (check(sample, why, why_size) != 0)
        return 0;
    if (t->fom->craft_offset != REC_NONE) {
        const long long craft = rec_get_i32(sample, t->fom->craft_offset);
        if (craft < r->craft_id || craft >= (long long)r->craft_id + r->ncraft) {
            snprintf(why, why_size, "craft %lld is not recorded (craft %d .. %d)", craft,
                     r->craft_id, r->craft_id + r->ncraft - 1);
            return 0;
        }
    }
    return 1;
}

/* The status's rejected count: the samples refused here (the runtime adds
 * its own refusals and those DDS could not deserialise). */
static void set_refused_counter(recorder *r)
{
    long long total = 0;
    for (int k = 0; k < T_COUNT; k++)
        total += r->refused[k];
    lcac_fed_set_counters(r->fed, 0, 0, total);
}

/* A refused sample: into the refused table only, counted, the first few logged. */
static int refuse_sample(recorder *r, int i, const void *s, const char *why, char *err,
                         size_t err_size)
{
    const rec_topic *t = &rec_topics[i];
    if (r->refused[i]++ < REC_REFUSALS_LOGGED)
        lcac_fed_log_at(r->fed, LCAC_LOG_WARNING, "%s: sample refused: %s", t->fom->name, why);
    set_refused_counter(r);
    const int has_craft = t->fom->craft_offset != REC_NONE;
    const long long tick = (long long)rec_get_i64(s, t->tick_off);
    return rec_refused_insert(r->refused_insert, t->fom->name, &tick, has_craft,
                              has_craft ? rec_get_i32(s, t->fom->craft_offset) : 0, why, err,
                              err_size);
}

static int begin_txn(recorder *r, char *err, size_t err_size)
{
    if (!r->in_txn) {
        if (rec_exec_sql(r->db, "BEGIN", err, err_size) != 0)
            return -1;
        r->in_txn = 1;
    }
    return 0;
}

/* The samples DDS failed to deserialise since the last poll, one row each
 * in the refused table, with their topic only (nothing else is known). */
static int record_undecodable(recorder *r, char *err, size_t err_size)
{
    char topic[64];
    long long n;
    int recorded = 0;
    for (int i = 0; (n = lcac_fed_ddslog_topic(i, topic, sizeof topic)) >= 0; i++)
        for (; r->undecodable[i] < n; r->undecodable[i]++, recorded = 1)
            if (begin_txn(r, err, err_size) != 0 ||
                rec_refused_insert(r->refused_insert, topic, NULL, 0, 0,
                                   "failed to deserialise (dropped by DDS)", err, err_size) != 0)
                return -1;
    if (recorded)
        set_refused_counter(r);
    return 0;
}

/* A sample of topic i from its owner: its row (or its refusal). */
static int record_owned(recorder *r, int i, const void *s, const dds_sample_info_t *info,
                        char *err, size_t err_size)
{
    char why[256];
    if (!sample_checked(r, i, s, why, sizeof why))
        return refuse_sample(r, i, s, why, err, err_size);
    int rc = rec_row_insert(r->insert[i], &rec_topics[i], s, info->source_timestamp, err, err_size);
    r->counts[i]++;
    if (i == T_CONTROL && rc == 0)
        rc = note_control(r, s, err, err_size);
    note_frame(r, i, s);
    return rc;
}

/* One sample taken from topic i's reader: recorded when its writer owns
 * the topic (fed_admit.h), refused when it does not, held when the
 * writer's status has not come yet (a federate just joining writes its
 * static data first; fed_hold.h): the wait never blocks the recorder. */
static int take_sample(recorder *r, int i, void *s, const dds_sample_info_t *info, char *err,
                       size_t err_size)
{
    if (begin_txn(r, err, err_size) != 0)
        return -1;
    dds_guid_t who;
    const char *why = NULL;
    const enum lcac_fed_verdict v = lcac_fed_sample_verdict(
        r->fed, r->readers[i], rec_topics[i].fom->name, info->publication_handle, &who, &why);
    if (v == LCAC_FED_UNKNOWN) {
        if (lcac_fed_hold_put(&r->hold[i], s, info, &who) == 0)
            return 0;
        why = "from a participant not admitted yet, with every hold taken";
    }
    if (v != LCAC_FED_ADMITTED)
        return refuse_sample(r, i, s, why ? why : "not its topic's owner", err, err_size);
    return record_owned(r, i, s, info, err, err_size);
}

typedef struct held_review {
    recorder *r;
    int topic;
    int rc;
    char *err;
    size_t err_size;
} held_review;

/* A held sample decided (fed_hold.h): recorded or refused as take_sample. */
static void decide_held(void *ctx, void *s, const dds_sample_info_t *info,
                        enum lcac_fed_verdict verdict, const char *why)
{
    held_review *h = ctx;
    if (h->rc != 0)
        return;
    h->rc = begin_txn(h->r, h->err, h->err_size);
    if (h->rc == 0 && verdict != LCAC_FED_ADMITTED)
        h->rc = refuse_sample(h->r, h->topic, s, why ? why : "not its topic's owner", h->err,
                              h->err_size);
    else if (h->rc == 0)
        h->rc = record_owned(h->r, h->topic, s, info, h->err, h->err_size);
}

/* Topic i's held samples asked about again; final: those still undecided
 * refused (the run is over, their writer's status never came). */
static int review_held(recorder *r, int i, int final, char *err, size_t err_size)
{
    held_review h = {r, i, 0, err, err_size};
    if (r->hold[i].n > 0)
        lcac_fed_hold_review(&r->hold[i], r->fed, rec_topics[i].fom->name, decide_held, &h);
    if (final && h.rc == 0)
        lcac_fed_hold_flush(&r->hold[i], LCAC_FED_REFUSED,
                            "its writer's status never came before the run ended", decide_held,
                            &h);
    return h.rc;
}

/* Take every reader's samples into the database; samples taken, or -1. */
static int recorder_poll(recorder *r, char *err, size_t err_size)
{
    int taken = 0;
    for (int i = 0; i < T_COUNT; i++) {
        if (review_held(r, i, 0, err, err_size) != 0)
            return -1;
        void *ptrs[REC_TAKE_BATCH] = {NULL};
        dds_sample_info_t infos[REC_TAKE_BATCH];
        dds_return_t n;
        while ((n = dds_take(r->readers[i], ptrs, infos, REC_TAKE_BATCH, REC_TAKE_BATCH)) > 0) {
            int rc = 0;
            for (int k = 0; k < n && rc == 0; k++) {
                if (!infos[k].valid_data)
                    continue;
                rc = take_sample(r, i, ptrs[k], &infos[k], err, err_size);
                taken++;
            }
            dds_return_loan(r->readers[i], ptrs, n);
            if (rc != 0)
                return -1;
        }
        if (n < 0) {
            lcac_fed_fail(err, err_size, "dds_take on %s: %s", rec_topics[i].fom->name,
                          dds_strretcode(n));
            return -1;
        }
    }
    return record_undecodable(r, err, err_size) == 0 ? taken : -1;
}

/* The refusals of the run, per topic, in the log (the status carries the sum). */
static void log_refused(const recorder *r)
{
    char buf[1024] = "";
    size_t n = 0;
    for (int i = 0; i < T_COUNT && n < sizeof buf; i++)
        if (r->refused[i] > 0) {
            const int w = snprintf(buf + n, sizeof buf - n, "%s%s %lld", n ? ", " : "",
                                   rec_topics[i].fom->name, r->refused[i]);
            n += w > 0 ? (size_t)w : 0;
        }
    lcac_fed_log(r->fed, "refused samples: %s", n ? buf : "none");
}

static int recorder_commit(recorder *r, char *err, size_t err_size)
{
    if (!r->in_txn)
        return 0;
    r->in_txn = 0;
    return rec_exec_sql(r->db, "COMMIT", err, err_size);
}

/* The first frame still missing a sample, for the timeout message. */
static void missing_message(const recorder *r, char *buf, size_t size)
{
    const long long f = r->complete;
    if (f >= r->frames) {
        snprintf(buf, size, "nothing");
        return;
    }
    int n = snprintf(buf, size, "tick %lld:", f * LCAC_FRAME_TICKS);
    int c = 0; /* the first craft missing one */
    while (c < r->ncraft - 1) {
        size_t k = 0;
        while (k < REC_ROW_TOPICS && r->have[have_at(r, f, c, k)])
            k++;
        if (k < REC_ROW_TOPICS)
            break;
        c++;
    }
    if (r->ncraft > 1 && n >= 0 && (size_t)n < size)
        n += snprintf(buf + n, size - (size_t)n, " craft %d", r->craft_id + c);
    for (size_t k = 0; k < REC_ROW_TOPICS && n >= 0 && (size_t)n < size; k++)
        if (!r->have[have_at(r, f, c, k)])
            n += snprintf(buf + n, size - (size_t)n, " %s",
                          rec_topics[rec_row_topics[k]].fom->name);
}

static long long scenario_frames(const lcac_fed_options *o, char *err, size_t err_size)
{
    lcac_world w;
    const long long frames = lcac_fed_world_load(&w, o, err, err_size) == 0 ? w.frames : -1;
    lcac_world_destroy(&w);
    return frames;
}

/* The recorder of o's scenario and craft set, its files open, joined and
 * READY; 0, or -1 with a message in err (nothing left to close). */
static int recorder_start(recorder *r, const lcac_fed_options *o,
                          const lcac_recorder_files *files, char *err, size_t err_size)
{
    memset(r, 0, sizeof *r);
    r->frames = r->scenario_frames =
        files->frames > 0 ? files->frames : scenario_frames(o, err, err_size);
    if (r->frames <= 0) {
        if (r->frames == 0)
            lcac_fed_fail(err, err_size, "the scenario '%s' has no frames", o->scenario);
        return -1;
    }
    r->craft_id = o->craft_id;
    r->ncraft = o->craft_count > 0 ? o->craft_count : 1;
    r->have = calloc((size_t)r->frames * (size_t)r->ncraft, REC_ROW_TOPICS);
    r->held = calloc((size_t)r->frames, sizeof *r->held);
    if (!r->have || !r->held) {
        free(r->have);
        free(r->held);
        lcac_fed_fail(err, err_size, "out of memory");
        return -1;
    }
    if (recorder_open(r, o, files, err, err_size) != 0) {
        recorder_close(r);
        return -1;
    }
    lcac_fed_set_state(r->fed, lcac_fom_READY, -1);
    lcac_fed_log(r->fed, "recording %s, %lld frames of %d craft, into %s",
                 files->frames > 0 ? "a replay" : o->scenario, r->frames, r->ncraft,
                 files->db_path ? files->db_path : "memory");
    return 0;
}

/* The run loop's clocks (lcac_fed_monotonic_s) and the progress it has
 * published. */
typedef struct rec_pace {
    double last_sample;  /* when the last sample came */
    double done_at;      /* when every frame was complete; -1 before */
    double committed_at; /* the last commit */
    long long reported;  /* the frames complete in the status */
    long long flushed;   /* the frames complete at the last flushed status */
} rec_pace;

/* The status tick: the last complete frame. */
static void report_progress(recorder *r, rec_pace *p)
{
    if (r->complete <= p->reported)
        return;
    p->reported = r->complete;
    lcac_fed_set_state(r->fed, lcac_fom_RUNNING, (r->complete - 1) * LCAC_FRAME_TICKS);
    /* not only every 20 ms: the lockstep scenario waits for this
     * tick (scenario.c, LCAC_FED_RECORDER_LAG_TICKS) */
    if (r->complete - p->flushed >= REC_STATUS_FRAMES) {
        p->flushed = r->complete;
        lcac_fed_flush_status(r->fed);
    }
}

/* One pass of the run loop: the peers, every reader's samples, the
 * transaction, the progress.  1 to go on, 0 when the run is recorded and
 * drained, -1 with a message in err (refused, a failure, or no sample for
 * timeout_s). */
static int recorder_step(recorder *r, rec_pace *p, double timeout_s, char *err, size_t err_size)
{
    char peer_err[256];
    if (lcac_fed_poll_peers(r->fed, peer_err, sizeof peer_err) != 0) {
        lcac_fed_set_state(r->fed, lcac_fom_REFUSED, -1);
        lcac_fed_fail(err, err_size, "refused: %s", peer_err);
        return -1;
    }
    const int taken = recorder_poll(r, err, err_size);
    if (taken < 0)
        return -1;
    const double now = lcac_fed_monotonic_s();
    if (taken > 0)
        p->last_sample = now;
    /* one transaction per 50 ms, not per frame or per idle poll: a
     * lockstep run at thousands of frames a second would commit about
     * as often, each commit a WAL append; what is held is committed
     * within 50 ms and at the end */
    if (r->in_txn && now - p->committed_at >= REC_COMMIT_S) {
        if (recorder_commit(r, err, err_size) != 0)
            return -1;
        p->committed_at = now;
    }
    report_progress(r, p);
    if (r->complete == r->frames && p->done_at < 0.0)
        p->done_at = now;
    if (p->done_at >= 0.0 && now - p->done_at >= REC_DRAIN_S)
        return 0;
    if (now - p->last_sample > timeout_s) {
        char what[256];
        missing_message(r, what, sizeof what);
        lcac_fed_fail(err, err_size,
                 "timeout: %lld of %lld frames complete after %.0f s without a sample; "
                 "missing %s",
                 r->complete, r->frames, timeout_s, what);
        return -1;
    }
    if (taken == 0) {
        struct timespec ts = {0, REC_IDLE_SLEEP_NS};
        nanosleep(&ts, NULL);
    }
    return 1;
}

/* The end of a run that ended with rc: the last commit, the log's
 * summary, the CSV (when csv_path), the status at the last frame when all
 * went well.  The run's result: rc, or -1 with a message in err when rc
 * was 0 and the run is short or a step of the end failed. */
static int recorder_finish(recorder *r, const char *csv_path, int rc, char *err, size_t err_size)
{
    if (rc == 0 && r->complete < r->frames) {
        char what[256];
        missing_message(r, what, sizeof what);
        lcac_fed_fail(err, err_size, "stopped before the end: missing %s", what);
        rc = -1;
    }
    for (int i = 0; i < T_COUNT; i++) {
        char held_err[256];
        if (review_held(r, i, 1, held_err, sizeof held_err) != 0 && rc == 0) {
            lcac_fed_fail(err, err_size, "%s", held_err);
            rc = -1;
        }
    }
    char commit_err[256];
    if (recorder_commit(r, commit_err, sizeof commit_err) != 0 && rc == 0) {
        lcac_fed_fail(err, err_size, "%s", commit_err);
        rc = -1;
    }
    long long total = 0;
    for (int i = 0; i < T_COUNT; i++)
        total += r->counts[i];
    lcac_fed_log(r->fed, "recorded %lld samples, %lld of %lld frames complete", total,
                 r->complete, r->frames);
    log_refused(r);
    if (csv_path) {
        char csv_err[256];
        if (rec_write_csvs(r->fed, r->db, r->craft_id, r->ncraft, csv_path, csv_err,
                           sizeof csv_err) != 0 &&
            rc == 0) {
            lcac_fed_fail(err, err_size, "%s", csv_err);
            rc = -1;
        }
    }
    if (rc == 0)
        lcac_fed_set_state(r->fed, lcac_fom_RUNNING, (r->frames - 1) * LCAC_FRAME_TICKS);
    return rc;
}

int lcac_recorder_run(const lcac_fed_options *o, const lcac_recorder_files *files, char *err,
                      size_t err_size)
{
    recorder r;
    if (recorder_start(&r, o, files, err, err_size) != 0)
        return -1;
    const double t0 = lcac_fed_monotonic_s();
    rec_pace pace = {.last_sample = t0, .done_at = -1.0, .committed_at = t0};
    int rc = 0;
    while (!lcac_fed_should_stop(r.fed)) {
        const int go = recorder_step(&r, &pace, o->timeout_s, err, err_size);
        if (go <= 0) {
            rc = go;
            break;
        }
    }
    rc = recorder_finish(&r, files->csv_path, rc, err, err_size);
    recorder_close(&r);
    return rc;
}

int lcac_recorder_federate(const lcac_fed_options *o, char *err, size_t err_size)
{
    const lcac_recorder_files files = {"lcac-recording.sqlite", "lcac-recorder.csv", 0};
    return lcac_recorder_run(o, &files, err, err_size);
}
