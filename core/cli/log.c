/*
 * log.c - the one log line format (lcac/log.h).
 */
#include "lcac/log.h"

#include <string.h>
#include <time.h>

const char *lcac_log_level_name(enum lcac_log_level level)
{
    static const char *const names[] = {"error", "warning", "info", "debug"};
    return level >= LCAC_LOG_ERROR && level <= LCAC_LOG_DEBUG ? names[level] : "info";
}

int lcac_log_level_parse(const char *word, enum lcac_log_level *level)
{
    for (int l = LCAC_LOG_ERROR; l <= LCAC_LOG_DEBUG; l++)
        if (word && strcmp(word, lcac_log_level_name((enum lcac_log_level)l)) == 0) {
            *level = (enum lcac_log_level)l;
            return 0;
        }
    return -1;
}

void lcac_log_time_now(char *buf, size_t size)
{
    struct timespec ts = {0, 0};
    struct tm utc;
    char seconds[32];
    clock_gettime(CLOCK_REALTIME, &ts);
    /* gmtime_r: federates run as threads of one process (lcac-host) */
    if (!gmtime_r(&ts.tv_sec, &utc) ||
        strftime(seconds, sizeof seconds, "%Y-%m-%dT%H:%M:%S", &utc) == 0) {
        snprintf(buf, size, "%lld.%03ld", (long long)ts.tv_sec, ts.tv_nsec / 1000000);
        return;
    }
    snprintf(buf, size, "%s.%03ldZ", seconds, ts.tv_nsec / 1000000);
}

void lcac_log_vwrite(FILE *out, enum lcac_log_level level, const char *role, const char *name,
                     const char *fmt, va_list ap)
{
    char line[LCAC_LOG_LINE_MAX], stamp[LCAC_LOG_STAMP_LEN];
    lcac_log_time_now(stamp, sizeof stamp);
    int n = snprintf(line, sizeof line, "%s %s [%s %s] ", stamp, lcac_log_level_name(level), role,
                     name);
    if (n < 0 || (size_t)n >= sizeof line - 2)
        n = 0;
    vsnprintf(line + n, sizeof line - (size_t)n - 1, fmt, ap);
    size_t len = strlen(line);
    for (size_t i = (size_t)n; i < len; i++)
        if (line[i] == '\n' || line[i] == '\r')
            line[i] = ' ';
    while (len > (size_t)n && line[len - 1] == ' ')
        len--;
    line[len] = '\n';
    line[len + 1] = '\0';
    fputs(line, out); /* one call: threads of one process never interleave within a line */
    fflush(out);
}

void lcac_log_write(FILE *out, enum lcac_log_level level, const char *role, const char *name,
                    const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    lcac_log_vwrite(out, level, role, name, fmt, ap);
    va_end(ap);
}
