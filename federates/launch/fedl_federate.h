/*
 * fedl_federate.h - lcac-federation's federates: the eight roles, where
 * each one's program is, the command line and environment it is started
 * with, and the FederateStatus heard from it.
 *
 * Every federate gets the run's common options (domain, exercise, mode,
 * scenario, its input timeout, the save folder) and the ones its role
 * alone takes (the recorder's files, overland's solver, a standby's
 * name); the process supervision itself is child.h's.
 */
#ifndef LCAC_FEDL_FEDERATE_H
#define LCAC_FEDL_FEDERATE_H

#include <stddef.h>

#include "child.h"
#include "fed.h"
#include "fom.h"

struct lcac_fedl_options;

/* The eight roles, in the start order (--reverse: the other way), the
 * order of lcac_fed_roles (fed_roles.h), which names them. */
typedef enum lcac_fedl_role {
    LCAC_FEDL_SCENARIO,
    LCAC_FEDL_WEIGHT,
    LCAC_FEDL_VISUAL,
    LCAC_FEDL_MEDIA,
    LCAC_FEDL_PROPULSION,
    LCAC_FEDL_OVERLAND,
    LCAC_FEDL_MOTION,
    LCAC_FEDL_RECORDER,
    LCAC_FEDL_NROLES
} lcac_fedl_role;

/* The role's name ("scenario", ...): its program is lcac-NAME. */
const char *lcac_fedl_role_name(lcac_fedl_role r);

/* The instance name of the role's hot standby ("overland-standby"), or
 * NULL when the role has none: only overland and motion do, the two
 * whose outputs a standby can take over in the middle of a run. */
const char *lcac_fedl_standby_name(lcac_fedl_role r);

/* One federate process of the run (or the lcac-host process of them all). */
typedef struct lcac_fedl_federate {
    const char *role;   /* a role's name, or "host" for lcac-host */
    const char *name;   /* its instance name; NULL: the role's (a standby's differs) */
    int standby;        /* started with --standby --name NAME */
    lcac_child proc;    /* its process */
    int have_status;    /* 1 once a FederateStatus of it was heard */
    lcac_fom_FederateStatus last; /* its last FederateStatus */
} lcac_fedl_federate;

/* The name it goes by in statuses, logs and messages: name, else role. */
const char *lcac_fedl_federate_name(const lcac_fedl_federate *f);

/*
 * The program of role ("host": lcac-host): $LCAC_FEDERATES_DIR/lcac-ROLE
 * when that variable is set, else beside this program, else in
 * ../federates from it.  0 with path filled, or -1 when it is not there.
 */
int lcac_fedl_find_program(const char *role, char *path, size_t size);

/*
 * LCAC_URI_DIR (deploy/security/make-pki.sh's output folder): every
 * process gets its own identity, CYCLONEDDS_URI=file://$LCAC_URI_DIR/ROLE.xml
 * (the launcher's own participant launcher.xml).  The URI of role in
 * uri, 0; -1 when LCAC_URI_DIR is unset; -2 (message printed) when the
 * file is not readable.
 */
int lcac_fedl_role_uri(const char *role, char *uri, size_t size);

/*
 * Start f (role, name and standby set) from program with the run's
 * options o, its stdout and stderr to LOGS_DIR/NAME.log; host_roles
 * non-NULL: program is lcac-host, running those roles as threads.
 * 0, or -1 with a message on stderr.
 */
int lcac_fedl_spawn(const struct lcac_fedl_options *o, lcac_fedl_federate *f, const char *program,
                    const char *logs_dir, const char *host_roles);

/* Take the FederateStatus samples from reader and keep each federate's
 * last in kids[0..n): from the participants fed admitted only (a stale or
 * forged status of the same name is not the federate's). */
void lcac_fedl_read_status(lcac_fed *fed, dds_entity_t reader, lcac_fedl_federate *kids, int n);

#endif
