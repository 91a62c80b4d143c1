/*
 * usage.c - the one wording of a usage error (lcac/exit_codes.h).
 */
#include "lcac/exit_codes.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* The program's name without its directories (argv[0] may be a path). */
const char *lcac_program_name(const char *argv0)
{
    if (!argv0 || !argv0[0])
        return "lcac";
    const char *slash = strrchr(argv0, '/');
    return slash && slash[1] ? slash + 1 : argv0;
}

int lcac_usage_error(const char *argv0, const char *fmt, ...)
{
    const char *prog = lcac_program_name(argv0);
    char msg[512], line[700];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    snprintf(line, sizeof line, "%s: %s (see %s --help)\n", prog, msg, prog);
    fputs(line, stderr);
    return LCAC_EXIT_USAGE;
}

/* The usage error for what getopt_long refused, with opterr = 0 and an
 * optstring that starts with ':' (after a '+'), so that a missing value is
 * ':' and an unknown option '?': ch is what it returned, typed the
 * argument as the user typed it (argv[optind - 1]), opt getopt's optopt
 * (a short option's letter; for a long option 0 when unknown, else its
 * val).  The option is named as typed, without "=VALUE". */
int lcac_option_error(const char *argv0, int ch, const char *typed, int opt)
{
    const int is_long = typed && typed[0] == '-' && typed[1] == '-';
    char name[128];
    if (is_long)
        snprintf(name, sizeof name, "%.*s", (int)strcspn(typed, "="), typed);
    else if (opt > 0 && opt < 256)
        snprintf(name, sizeof name, "-%c", (char)opt);
    else
        snprintf(name, sizeof name, "%s", typed ? typed : "");
    if (ch == ':')
        return lcac_usage_error(argv0, "option '%s' needs a value", name);
    if (is_long && opt > 0)
        return lcac_usage_error(argv0, "option '%s' takes no value", name);
    return lcac_usage_error(argv0, "unknown option '%s'", name);
}
