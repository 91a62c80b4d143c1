/*
 * coupled_report.h - bench_fidelity's tables of every real-time scheme
 * against the coupled reference (coupled_report.c).
 */
#ifndef LCAC_COUPLED_REPORT_H
#define LCAC_COUPLED_REPORT_H

/* Runs the scenarios and prints the Markdown tables.  0, or -1 when a
 * run cannot be made (the message on stderr). */
int coupled_report(void);

#endif
