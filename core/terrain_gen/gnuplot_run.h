/*
 * gnuplot_run.h - what the terrain maps need of gnuplot: whether it is
 * there, running a script, and quoting a file name for a script.
 */
#ifndef LCAC_GNUPLOT_RUN_H
#define LCAC_GNUPLOT_RUN_H

#include <stddef.h>
#include <stdio.h>

/* 1 when "gnuplot" is an executable in a folder of $PATH, else 0. */
int lcac_gnuplot_on_path(void);

/* Run "gnuplot script" in the current folder and wait for it: 0, or -1
 * with "gnuplot SCRIPT: ..." in err.  Its own messages go to stderr. */
int lcac_gnuplot_run(const char *script, char *err, size_t err_size);

/* s as a gnuplot single-quoted string (a quote inside doubled), to f. */
void lcac_gp_quoted(FILE *f, const char *s);

#endif
