/*
 * cvode_shared.h - what the CVODE integrators (motion.c,
 * pressure_reference.c, coupled.c) share.  Private to core/src.
 */
#ifndef LCAC_CVODE_SHARED_H
#define LCAC_CVODE_SHARED_H

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sundials/sundials_matrix.h>
#include <sundials/sundials_nonlinearsolver.h>

typedef struct lcac_cvode_objects {
    void **cvode;
    SUNLinearSolver *ls;
    SUNNonlinearSolver *nls;
    SUNMatrix *jac;
    N_Vector *vectors[2];
    SUNContext *ctx;
} lcac_cvode_objects;

/* Every SUNDIALS object an integrator may hold, freed in the order
 * SUNDIALS needs (the integrator before its solvers, the solvers before
 * their vectors, the context last); each pointer optional, set to NULL. */
void lcac_cvode_release(const lcac_cvode_objects *o);

/* CVODE's error handler for them all: silent.  Each integrator reports a
 * failure through its own return code, which the caller turns into a
 * message of its own; CVODE's default printing to stderr would only
 * litter a federate's log. */
void lcac_cvode_silent_errors(int error_code, const char *module, const char *function,
                              char *msg, void *user_data);

#endif
