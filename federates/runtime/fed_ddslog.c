/*
 * fed_ddslog.c - Cyclone's log lines to stderr in the federates' format,
 * and the samples it failed to deserialise counted by topic (fed_ddslog.h).
 *
 * Cyclone calls the sink from its receive threads, several at once, so
 * the counts are kept under a mutex of their own and the level shown is
 * an atomic.
 */
#include "fed_ddslog.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <string.h>

#include <dds/dds.h>

#include "lcac/log.h"

#define TOPIC_NAME_LEN 64

typedef struct ddslog_counts {
    pthread_mutex_t lock;
    long long total;
    int ntopics;
    char topic[LCAC_FED_DDSLOG_TOPICS][TOPIC_NAME_LEN];
    long long count[LCAC_FED_DDSLOG_TOPICS];
} ddslog_counts;

/* Cyclone's sink is one per process: so are its counts. */
static ddslog_counts counts = {.lock = PTHREAD_MUTEX_INITIALIZER};
static pthread_once_t installed = PTHREAD_ONCE_INIT;
/* The most verbose --log-level of the process's federates (one sink for
 * them all); -1 until one says, the default level then. */
static atomic_int shown_level = -1;

/* The topic of Cyclone's "deserialization TOPIC/TYPE failed" warning, or
 * NULL when msg is not one; its length in *len.  Cyclone's message is
 * NUL-terminated after its newline. */
static const char *undecodable_topic(const char *msg, size_t *len)
{
    static const char mark[] = ": deserialization ";
    const char *at = strstr(msg, mark);
    if (!at)
        return NULL;
    at += sizeof mark - 1;
    if (!strstr(at, " failed"))
        return NULL;
    *len = strcspn(at, "/ \n");
    return at;
}

static void count_undecodable(const char *topic, size_t len)
{
    pthread_mutex_lock(&counts.lock);
    counts.total++;
    int i = 0;
    while (i < counts.ntopics &&
           (strncmp(counts.topic[i], topic, len) != 0 || counts.topic[i][len] != '\0'))
        i++;
    if (i == counts.ntopics && i < LCAC_FED_DDSLOG_TOPICS) {
        snprintf(counts.topic[i], TOPIC_NAME_LEN, "%.*s", (int)len, topic);
        counts.ntopics++;
    }
    if (i < counts.ntopics)
        counts.count[i]++;
    pthread_mutex_unlock(&counts.lock);
}

/* Our level for a Cyclone priority (DDS_LC_*, ddsrt/log.h): its fatal and
 * error lines are errors, its warnings warnings; its informational lines
 * (and any other category) are chatter for a developer, shown at debug. */
static enum lcac_log_level level_of(uint32_t priority)
{
    if (priority & (DDS_LC_FATAL | DDS_LC_ERROR))
        return LCAC_LOG_ERROR;
    if (priority & DDS_LC_WARNING)
        return LCAC_LOG_WARNING;
    return LCAC_LOG_DEBUG;
}

/* Cyclone's message (its own header, a raw epoch stamp and thread, left
 * out) as one of our lines at the matching level, then the count, which
 * holds whatever is shown. */
static void sink(void *arg, const dds_log_data_t *data)
{
    (void)arg;
    const enum lcac_log_level level = level_of(data->priority);
    int shown = atomic_load(&shown_level);
    if (shown < 0)
        shown = LCAC_LOG_LEVEL_DEFAULT;
    if ((int)level <= shown)
        lcac_log_write(stderr, level, "dds", "cyclonedds", "%.*s", (int)data->size, data->message);
    size_t len = 0;
    const char *topic = undecodable_topic(data->message, &len);
    if (topic)
        count_undecodable(topic, len);
}

static void install(void)
{
    dds_set_log_sink(sink, NULL);
}

void lcac_fed_ddslog_install(void)
{
    pthread_once(&installed, install);
}

void lcac_fed_ddslog_level(int log_level)
{
    int now = atomic_load(&shown_level);
    while (log_level > now && !atomic_compare_exchange_weak(&shown_level, &now, log_level))
        ;
}

long long lcac_fed_ddslog_undecodable(void)
{
    pthread_mutex_lock(&counts.lock);
    const long long n = counts.total;
    pthread_mutex_unlock(&counts.lock);
    return n;
}

long long lcac_fed_ddslog_topic(int i, char *name, size_t size)
{
    long long n = -1;
    pthread_mutex_lock(&counts.lock);
    if (i >= 0 && i < counts.ntopics) {
        snprintf(name, size, "%s", counts.topic[i]);
        n = counts.count[i];
    }
    pthread_mutex_unlock(&counts.lock);
    return n;
}
