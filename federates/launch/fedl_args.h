/*
 * fedl_args.h - lcac-federation's command line: its options, their
 * checks, and its --help.
 *
 * Every option is checked here, with the message naming the option,
 * before anything starts; lcac-federation passes the checked text of
 * the federates' own options (--rt-priority, --spin-us, ...) on as it is.
 */
#ifndef LCAC_FEDL_ARGS_H
#define LCAC_FEDL_ARGS_H

#include <stdio.h>

#include "fed.h"
#include "fedl_federate.h"

typedef struct lcac_fedl_options {
    const char *scenario, *out;
    const char *mode;
    int domain;
    char exercise[LCAC_FED_NAME_LEN];
    int reverse;
    double timeout_s;   /* the run's bound, frozen time not counted */
    int timeout_given;  /* --timeout given: the bound as given, in real time too */
    double stagger_s;   /* pause between two starts */
    int threads;        /* all federates as threads of one lcac-host process */
    int external_pilot; /* --pilot external: the scenario federate publishes no PilotControls */
    const char *solver; /* --solver: the overland federate's pressure solution; NULL default */
    int standby[LCAC_FEDL_NROLES]; /* --standby overland,motion: a hot standby beside the primary */
    const char *rt_priority; /* --rt-priority N: passed on (not to the recorder); NULL none */
    const char *spin_us;     /* --spin-us US: passed on likewise; NULL none */
    int craft_count;         /* --craft-count: craft 1..N, each federate runs them all */
    int pin;                 /* --pin: the critical path on a CPU of its own (cpu_plan.h) */
    char pin_path[LCAC_FED_CPUS_LEN], pin_rest[LCAC_FED_CPUS_LEN]; /* its --cpus lists */
    const char *cpu_latency_us; /* --cpu-latency-us US: passed on to every federate; NULL none */
    double input_timeout_s;     /* --input-timeout S, each federate's --timeout; 0: the default */
    const char *dis;            /* --dis HOST:PORT: the DIS gateway's destination; NULL: none */
    int dis_every_frame;        /* --dis-every-frame: its PDUs every frame */
    int entity_view;            /* --entity-view: the entity view (lcac-entity) too */
    const char *duration;       /* --duration S: passed on to every federate; NULL the scenario's */
    const char *snapshot_every; /* --snapshot-every S: passed to the scenario federate; NULL its default */
    double duration_s;          /* its value; 0 none */
    const char *log_level;      /* --log-level LEVEL: passed on to every federate; NULL the default */
    int log_level_value;        /* an lcac_log_level: this program's own lines */
} lcac_fedl_options;

/* One of lcac-federation's own lines (lcac/log.h), "[launcher
 * lcac-federation]", at o's --log-level. */
void lcac_fedl_log(const lcac_fedl_options *o, enum lcac_log_level level, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* The --help text, to f. */
void lcac_fedl_usage(FILE *f);

/*
 * argv into *o, the defaults where an option is not given (the domain
 * 120 + pid % 111 and the exercise lcac-PID, so that concurrent runs do
 * not meet).  0; 1 for --help; 2 for --version; -1 with a message on
 * stderr (lcac_usage_error's) for a bad option or a combination the run
 * cannot honour.
 */
int lcac_fedl_parse_args(int argc, char **argv, lcac_fedl_options *o);

/* 1 when o asks for a hot standby of any role. */
int lcac_fedl_any_standby(const lcac_fedl_options *o);

#endif
