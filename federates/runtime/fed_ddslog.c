/*
 * fed_ddslog.c - Cyclone's log lines to stderr, and the samples it failed
 * to deserialise counted by topic (fed_ddslog.h).
 *
 * Cyclone calls the sink from its receive threads, several at once, so
 * the counts are kept under a mutex of their own.
 */
#include "fed_ddslog.h"

#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include <dds/dds.h>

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

/* Cyclone's default sink's output (header, message, newline), then the count. */
static void sink(void *arg, const dds_log_data_t *data)
{
    (void)arg;
    fwrite(data->message - data->hdrsize, 1, data->hdrsize + data->size + 1, stderr);
    fflush(stderr);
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
