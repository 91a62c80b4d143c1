/*
 * deploy_manifest.h - the federation manifest (deploy/manifests/NAME.yaml):
 * which federates run on which host, and the options they all share.
 *
 *     exercise: beach-two-hosts     # the DDS partition (lcac-ROLE --exercise)
 *     domain: 40                    # the DDS domain id, 0..232
 *     mode: lockstep                # or realtime (default lockstep)
 *     scenario: beach               # built-in name or file (default beach)
 *     craft: 1                      # optional, --craft
 *     timeout: 30                   # optional, the federates' --timeout, s
 *     qos: /opt/lcac/lcac_qos.xml   # optional, --qos
 *     peers: [10.0.0.1, 10.0.0.2]   # optional: unicast discovery peers
 *     hosts:
 *       - name: sim-a
 *         cyclonedds_uri: ../cyclonedds/multihost-multicast.xml
 *         environment: [LCAC_IFACE=eth0]
 *         federates: [scenario, weight, visual, media]
 *       - name: sim-b
 *         federates:
 *           - propulsion
 *           - overland
 *           - motion
 *           - role: recorder
 *             args: [--db, out/recording.sqlite, --csv, out/trajectory.csv]
 *
 * A federate is its role (one of the eight) or a mapping {role, name,
 * args}; its instance name defaults to the role and must be unique in the
 * manifest, and every one of the eight roles must be on some host (the
 * federates wait for each other at "all joined", so a missing one would
 * only show as a hang).  cyclonedds_uri is Cyclone's own comma-separated
 * list of configuration sources; an item that is neither inline XML
 * (starting with '<') nor a URI ("file://...") is a file name, taken
 * relative to the manifest's folder.  peers, when given, is appended to
 * every host's configuration as a <Discovery><Peers> fragment (Cyclone
 * adds peers from several sources together), for networks without
 * multicast.  Errors read "FILE:LINE: key 'hosts[1].federates[2].role':
 * ..." (the wording of core/config's readers).
 */
#ifndef LCAC_DEPLOY_MANIFEST_H
#define LCAC_DEPLOY_MANIFEST_H

#include <stddef.h>

#define LCAC_DEPLOY_NAME_LEN 48     /* as the federates' instance names (fed.h) */
#define LCAC_DEPLOY_TEXT_LEN 512    /* a path, an argument, an environment entry */
#define LCAC_DEPLOY_URI_LEN 4096    /* a host's CYCLONEDDS_URI, peers included */
#define LCAC_DEPLOY_MAX_HOSTS 16
#define LCAC_DEPLOY_MAX_FEDERATES 32 /* in the whole manifest */
#define LCAC_DEPLOY_MAX_ARGS 16      /* a federate's own extra arguments */
#define LCAC_DEPLOY_MAX_ENV 16       /* a host's environment entries */
#define LCAC_DEPLOY_MAX_PEERS 16

typedef struct lcac_deploy_federate {
    char role[LCAC_DEPLOY_NAME_LEN];
    char name[LCAC_DEPLOY_NAME_LEN];
    int nargs;
    char args[LCAC_DEPLOY_MAX_ARGS][LCAC_DEPLOY_TEXT_LEN];
} lcac_deploy_federate;

typedef struct lcac_deploy_host {
    char name[LCAC_DEPLOY_NAME_LEN];
    char cyclonedds_uri[LCAC_DEPLOY_URI_LEN]; /* resolved; "" = keep the environment's */
    int nenv;
    char env[LCAC_DEPLOY_MAX_ENV][LCAC_DEPLOY_TEXT_LEN]; /* NAME=value */
    int first, count; /* its federates: manifest.federates[first .. first+count) */
} lcac_deploy_host;

typedef struct lcac_deploy_manifest {
    char exercise[LCAC_DEPLOY_NAME_LEN];
    int domain;
    char mode[16];
    char scenario[LCAC_DEPLOY_TEXT_LEN];
    int craft;        /* -1: not given */
    double timeout_s; /* 0: not given */
    char qos[LCAC_DEPLOY_TEXT_LEN]; /* "" not given */
    int npeers;
    char peers[LCAC_DEPLOY_MAX_PEERS][LCAC_DEPLOY_NAME_LEN * 2];
    int nhosts;
    lcac_deploy_host hosts[LCAC_DEPLOY_MAX_HOSTS];
    int nfederates;
    lcac_deploy_federate federates[LCAC_DEPLOY_MAX_FEDERATES];
} lcac_deploy_manifest;

/*
 * Read and check the manifest file path into *m (caller-owned; large, so
 * allocate it).  Returns 0, or -1 with "FILE:LINE: ..." in err.
 */
int lcac_deploy_manifest_load(const char *path, lcac_deploy_manifest *m, char *err,
                              size_t err_size);

/* The host called name, or NULL. */
const lcac_deploy_host *lcac_deploy_manifest_host(const lcac_deploy_manifest *m, const char *name);

/*
 * The CYCLONEDDS_URI for host h: its own (or inherited, the environment's
 * value, may be NULL) with the manifest's peers appended as an XML
 * fragment.  Writes "" when there is neither.  0, or -1 when it does not
 * fit in size.
 */
int lcac_deploy_host_uri(const lcac_deploy_manifest *m, const lcac_deploy_host *h,
                         const char *inherited, char *out, size_t size);

/*
 * The argument vector of federate f, program excluded: the common options
 * from the manifest, then --name, then its own args.  Pointers into m and
 * into scratch (room for the numbers); returns the count, argv[count] = NULL.
 */
#define LCAC_DEPLOY_MAX_ARGV (20 + LCAC_DEPLOY_MAX_ARGS)
typedef struct lcac_deploy_argv_scratch {
    char domain[16], craft[16], timeout[32];
} lcac_deploy_argv_scratch;
int lcac_deploy_federate_argv(const lcac_deploy_manifest *m, const lcac_deploy_federate *f,
                              lcac_deploy_argv_scratch *scratch,
                              const char *argv[LCAC_DEPLOY_MAX_ARGV + 1]);

#endif
