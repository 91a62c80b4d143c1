/*
 * log.h - the one log line format of every long-running program (the
 * federates, the launchers, Cyclone's own messages in them):
 *
 *   2026-12-22T14:03:07.123Z warning [overland overland] message
 *
 * the UTC time to the millisecond (ISO 8601), the level, the writer as
 * [ROLE NAME], the message; one line per message (newlines in a message
 * become spaces) written with one stdio call, so that federates running as
 * threads of one process never interleave within a line.  The time is on
 * every line whatever the output: a log file or journald keeps it, and a
 * terminal shows it the same.  docs/operations.md describes it.
 *
 * core/cli/log.c (library lcac_cli, which every program links).
 */
#ifndef LCAC_LOG_H
#define LCAC_LOG_H

#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>

/* In order of importance: a program logs the lines at its level and above
 * (--log-level LEVEL shows LEVEL and the ones before it). */
enum lcac_log_level {
    LCAC_LOG_ERROR = 0,   /* the program, or a part of the run, fails */
    LCAC_LOG_WARNING = 1, /* the run goes on, but something is wrong (a refused sample, a lost peer) */
    LCAC_LOG_INFO = 2,    /* the run's course: joined, started, resigned (the default) */
    LCAC_LOG_DEBUG = 3    /* detail for a developer, Cyclone's own informational lines */
};

#define LCAC_LOG_LEVEL_DEFAULT LCAC_LOG_INFO
#define LCAC_LOG_LEVELS "error|warning|info|debug"
/* The longest line written; a longer message is cut. */
#define LCAC_LOG_LINE_MAX 1024
#define LCAC_LOG_STAMP_LEN 96

/* "error", "warning", "info" or "debug"; "info" for a value out of range. */
const char *lcac_log_level_name(enum lcac_log_level level);

/* "error", "warning", "info" or "debug" into *level: 0, or -1 for another word. */
int lcac_log_level_parse(const char *word, enum lcac_log_level *level);

/* Now, UTC, as "YYYY-MM-DDTHH:MM:SS.mmmZ" into buf (LCAC_LOG_STAMP_LEN bytes). */
void lcac_log_time_now(char *buf, size_t size);

/* One line "TIME LEVEL [ROLE NAME] message" to out, written with one
 * fputs; newlines and carriage returns in the message become spaces, so a
 * message is always one line. */
void lcac_log_vwrite(FILE *out, enum lcac_log_level level, const char *role, const char *name,
                     const char *fmt, va_list ap);
void lcac_log_write(FILE *out, enum lcac_log_level level, const char *role, const char *name,
                    const char *fmt, ...) __attribute__((format(printf, 5, 6)));

#endif
