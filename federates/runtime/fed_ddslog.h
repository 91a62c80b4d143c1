/*
 * fed_ddslog.h - Cyclone DDS's log, read by the process: every line is
 * written to stderr in the federates' format (lcac/log.h) as
 * "TIME LEVEL [dds cyclonedds] message", Cyclone's errors and warnings at
 * their level, its informational lines at debug; and the samples Cyclone
 * refused to deserialise are counted by topic, whatever is shown.
 *
 * A sample whose enum is out of range, whose string is over its bound or
 * unterminated, or whose bytes are short never reaches a reader: Cyclone's
 * receive path drops it and logs a warning ("deserialization TOPIC/TYPE
 * failed"), and it offers no status, listener or statistic that counts
 * them.  The warning is the only trace, so the log sink counts it.
 *
 * Cyclone's log sink belongs to the process (dds_set_log_sink), and the
 * participants of one process on one domain share its receive path, so a
 * sample is deserialised, and counted, once per process: every federate
 * the process hosts reports the same counts.
 */
#ifndef LCAC_FED_DDSLOG_H
#define LCAC_FED_DDSLOG_H

#include <stddef.h>

/* The distinct topics whose samples failed to deserialise that are
 * counted by name; samples of further topics count in the total only. */
#define LCAC_FED_DDSLOG_TOPICS 16

/* Installs the sink (once per process; further calls do nothing). */
void lcac_fed_ddslog_install(void);

/* Show Cyclone's lines at log_level (an lcac_log_level) and above: the
 * process's most verbose federate's level wins (until one is given, the
 * default level, info: errors and warnings). */
void lcac_fed_ddslog_level(int log_level);

/* Samples of every topic that failed to deserialise, since the install. */
long long lcac_fed_ddslog_undecodable(void);

/* The i-th topic (in the order first seen) whose samples failed to
 * deserialise: its name into name and its count returned; -1 when there
 * is no i-th. */
long long lcac_fed_ddslog_topic(int i, char *name, size_t size);

#endif
