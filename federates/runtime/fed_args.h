/*
 * fed_args.h - a program's own options taken out of argv before the
 * federate runtime's common options are parsed (lcac_fed_parse_args
 * refuses options it does not know).
 */
#ifndef LCAC_FED_ARGS_H
#define LCAC_FED_ARGS_H

/* Take "--opt VALUE" or "--opt=VALUE" out of argv (argv stays NULL
 * terminated): 1 found (*value set), 0 not there, -1 given without a value. */
int lcac_fed_take_option(int *argc, char **argv, const char *opt, const char **value);

/* Take the flag "--opt" out of argv: 1 found, 0 not there. */
int lcac_fed_take_flag(int *argc, char **argv, const char *opt);

#endif
