/*
 * cvode_shared.c - the CVODE integrators' teardown and error handler
 * (cvode_shared.h).
 */
#include "cvode_shared.h"

#include <cvode/cvode.h>

void lcac_cvode_release(const lcac_cvode_objects *o)
{
    if (o->cvode && *o->cvode) {
        CVodeFree(o->cvode);
        *o->cvode = NULL;
    }
    if (o->ls && *o->ls) {
        SUNLinSolFree(*o->ls);
        *o->ls = NULL;
    }
    if (o->nls && *o->nls) {
        SUNNonlinSolFree(*o->nls);
        *o->nls = NULL;
    }
    if (o->jac && *o->jac) {
        SUNMatDestroy(*o->jac);
        *o->jac = NULL;
    }
    for (int i = 0; i < 2; i++)
        if (o->vectors[i] && *o->vectors[i]) {
            N_VDestroy(*o->vectors[i]);
            *o->vectors[i] = NULL;
        }
    if (o->ctx && *o->ctx)
        SUNContext_Free(o->ctx);
}

void lcac_cvode_silent_errors(int error_code, const char *module, const char *function,
                              char *msg, void *user_data)
{
    (void)error_code;
    (void)module;
    (void)function;
    (void)msg;
    (void)user_data;
}
