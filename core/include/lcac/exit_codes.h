/*
 * exit_codes.h - the exit statuses every program of the project shares,
 * and the one wording of a usage error (docs/operations.md):
 *
 *   lcac-sim: unknown option '--foo' (see lcac-sim --help)
 *
 * A script or a service manager can then tell a mistake in the command
 * line (fix the call) from a bad file (fix the file) from a run that
 * failed or a federation that did not answer (look at the logs).
 * core/cli/usage.c (library lcac_cli, which every program links).
 */
#ifndef LCAC_EXIT_CODES_H
#define LCAC_EXIT_CODES_H


enum lcac_exit_code {
    LCAC_EXIT_OK = 0,          /* done: the run completed, the request was done */
    LCAC_EXIT_FAILED = 1,      /* the run failed: a runtime error (DDS, a write, a federate) */
    LCAC_EXIT_USAGE = 2,       /* a bad command line: an unknown option, a bad value */
    LCAC_EXIT_INPUT = 3,       /* a file the run reads (craft, types, scenario, terrain,
                                  features, DEM, manifest, QoS) cannot be read or parsed */
    LCAC_EXIT_TIMEOUT = 4,     /* the federation did not answer in time: the run's bound
                                  passed, or no federation acknowledged a request */
    LCAC_EXIT_INTERRUPTED = 5  /* stopped by SIGINT or SIGTERM before the run's end */
};

/* The exit statuses as every --help lists them. */
#define LCAC_EXIT_CODES_HELP                                                                       \
    "Exit status: 0 done; 1 the run failed; 2 usage error (a bad option or value);\n"              \
    "3 a file it reads cannot be read or parsed; 4 the federation did not answer in\n"             \
    "time; 5 interrupted (SIGINT, SIGTERM).  The details: docs/operations.md\n"              \
    "(installed as share/doc/lcac/docs/operations.md).\n"

/* The program's name without its directories (argv[0] may be a path). */
const char *lcac_program_name(const char *argv0);

/* "PROGRAM: message (see PROGRAM --help)" on stderr, one fputs; returns
 * LCAC_EXIT_USAGE, the status to exit with. */
int lcac_usage_error(const char *argv0, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

/* The usage error for what getopt_long refused, with opterr = 0 and an
 * optstring that starts with ':' (after a '+'), so that a missing value is
 * ':' and an unknown option '?': ch is what it returned, typed the
 * argument as the user typed it (argv[optind - 1]), opt getopt's optopt
 * (a short option's letter; for a long option 0 when unknown, else its
 * val).  The option is named as typed, without "=VALUE".  Returns
 * LCAC_EXIT_USAGE. */
int lcac_option_error(const char *argv0, int ch, const char *typed, int opt);

#endif
