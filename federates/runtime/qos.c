/*
 * qos.c - the federation's QoS profiles: qos/lcac_qos.xml, in the OMG
 * DDS-XML syntax, read with libxml2 into Cyclone dds_qos_t.
 *
 * How it works.  Loading parses the whole file, checks every element and
 * value in it, and resolves every profile at once into three finished
 * dds_qos_t, one per entity kind (topic_qos, datareader_qos,
 * datawriter_qos); lcac_qos_create then only copies one.  So a mistake
 * anywhere in the file is an error when the federate starts, with the
 * file and line, not when some rarely used profile is first asked for.
 *
 * Resolving a profile: its base (base_name="lib::profile", or a bare name
 * in the same library) is resolved first and copied; then each policy
 * element the profile names is applied over it, in document order.  A
 * policy element sets only the fields it names and keeps the others from
 * what the profile inherited (or the DDS default when nothing was
 * inherited), which is DDS-XML's field-by-field inheritance: a profile
 * that writes <liveliness><lease_duration>..</lease_duration></liveliness>
 * keeps its base's liveliness kind.  An entity element may carry its own
 * base_name, which replaces the profile's base for that entity kind.
 *
 * The tables of qos_policies.c (policies and the entities they apply to,
 * the enumerations) are the one place the XML names map to Cyclone's;
 * qos_xml.c reads the document and its values.  Partition is deliberately not a profile policy: the federate runtime
 * sets it from the exercise name (fed.c), and a <partition> in the file is
 * refused with that explanation.
 */
#include "qos_private.h"

#include <errno.h>
#include <limits.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <libxml/xmlerror.h>

#include "lcac/data_dir.h"
#include "lcac/text_file.h"

const char *const qos_entity_element[N_ENTITIES] = {"topic_qos", "datareader_qos",
                                                       "datawriter_qos"};

/* ---- profiles ------------------------------------------------------------ */

static qos_profile *find_profile(const lcac_qos_library *lib, const char *name)
{
    size_t i;

    if (strncmp(name, "::", 2) == 0)
        name += 2;
    for (i = 0; i < lib->n; i++)
        if (strcmp(lib->profiles[i].name, name) == 0)
            return &lib->profiles[i];
    return NULL;
}

/* Each attribute of node is one of allowed[0..n), else an error. */
static int check_attributes(const load_ctx *c, xmlNodePtr node, const char *const *allowed,
                            size_t n, const char *allowed_text)
{
    xmlAttrPtr a;
    size_t i;

    for (a = node->properties; a; a = a->next) {
        for (i = 0; i < n && strcmp((const char *)a->name, allowed[i]) != 0; i++)
            ;
        if (i == n)
            return qos_fail(c, node, "attribute '%s' of <%s> is not supported (%s)",
                        (const char *)a->name, qos_nm(node), allowed_text);
    }
    return 0;
}

/* An attribute's value, copied into buf ("" when absent). */
static int attribute(const load_ctx *c, xmlNodePtr node, const char *name, char *buf, size_t cap)
{
    xmlChar *v = xmlGetProp(node, (const xmlChar *)name);
    size_t len;

    buf[0] = '\0';
    if (!v)
        return 0;
    len = strlen((const char *)v);
    if (len >= cap) {
        xmlFree(v);
        return qos_fail(c, node, "attribute '%s' of <%s> is too long", name, qos_nm(node));
    }
    memcpy(buf, v, len + 1);
    xmlFree(v);
    return 0;
}

static int resolve(const load_ctx *c, qos_profile *p);

/* The profile a base_name names: "lib::profile", or a profile of the
 * referring profile's own library; resolved first. */
static qos_profile *base_profile(const load_ctx *c, const qos_profile *from, xmlNodePtr at,
                                 const char *base)
{
    char full[520];
    qos_profile *b;

    if (strstr(base, "::"))
        snprintf(full, sizeof full, "%s", base);
    else
        snprintf(full, sizeof full, "%.*s::%s", (int)(strstr(from->name, "::") - from->name),
                 from->name, base);
    b = find_profile(c->lib, full);
    if (!b) {
        qos_fail(c, at, "base_name '%s' of QoS profile '%s': no such profile in this file", base,
             from->name);
        return NULL;
    }
    if (b->state == RESOLVING) {
        qos_fail(c, at, "base_name '%s' of QoS profile '%s' makes a cycle (a profile inheriting from "
                    "itself)",
             base, from->name);
        return NULL;
    }
    return resolve(c, b) < 0 ? NULL : b;
}

/* Resolve a profile: its base copied, its own elements applied over it. */
static int resolve(const load_ctx *c, qos_profile *p)
{
    static const char *const profile_attrs[] = {"name", "base_name"};
    static const char *const entity_attrs[] = {"base_name"};
    char base[256];
    xmlNodePtr seen[N_ENTITIES] = {0};
    xmlNodePtr ent = NULL;
    qos_profile *b = NULL;
    int bad = 0, k;

    if (p->state == RESOLVED)
        return 0;
    p->state = RESOLVING;
    if (check_attributes(c, p->node, profile_attrs, 2, "name, base_name") < 0 ||
        attribute(c, p->node, "base_name", base, sizeof base) < 0)
        return -1;
    if (base[0] && !(b = base_profile(c, p, p->node, base)))
        return -1;
    for (k = 0; k < N_ENTITIES; k++) {
        if (!(p->qos[k] = dds_create_qos()))
            return qos_fail(c, p->node, "out of memory");
        if (b)
            dds_copy_qos(p->qos[k], b->qos[k]);
    }
    while ((ent = qos_next_element(c, p->node, ent, &bad)) != NULL) {
        qos_profile *eb = NULL;
        for (k = 0; k < N_ENTITIES && strcmp(qos_nm(ent), qos_entity_element[k]) != 0; k++)
            ;
        if (k == N_ENTITIES) {
            if (strcmp(qos_nm(ent), "qos_snippets") == 0)
                return qos_fail(c, ent, "<qos_snippets> is not supported by this loader");
            if (strstr(qos_nm(ent), "_qos"))
                return qos_fail(c, ent,
                            "<%s> is not supported: profiles here hold topic_qos, datareader_qos "
                            "and datawriter_qos (the runtime creates participants, publishers "
                            "and subscribers itself)",
                            qos_nm(ent));
            return qos_fail(c, ent, "unknown element <%s> in <qos_profile>", qos_nm(ent));
        }
        if (seen[k])
            return qos_fail(c, ent, "<%s> given twice in QoS profile '%s' (first at line %ld)",
                        qos_nm(ent), p->name, xmlGetLineNo(seen[k]));
        seen[k] = ent;
        if (check_attributes(c, ent, entity_attrs, 1, "base_name") < 0 ||
            attribute(c, ent, "base_name", base, sizeof base) < 0)
            return -1;
        if (base[0]) {
            if (!(eb = base_profile(c, p, ent, base)))
                return -1;
            dds_reset_qos(p->qos[k]);
            dds_copy_qos(p->qos[k], eb->qos[k]);
        }
        if (qos_apply_entity(c, ent, (enum lcac_qos_entity)k, p->qos[k]) < 0)
            return -1;
    }
    if (bad)
        return -1;
    p->state = RESOLVED;
    return 0;
}

/* Record a <qos_profile> of library libname (checked: named, unique). */
static int add_profile(const load_ctx *c, const char *libname, xmlNodePtr node)
{
    lcac_qos_library *lib = c->lib;
    char name[256], full[520]; /* library and profile names are each < 256 */
    qos_profile *dup, *p;

    if (attribute(c, node, "name", name, sizeof name) < 0)
        return -1;
    if (!name[0])
        return qos_fail(c, node, "<qos_profile> without a name attribute in qos_library '%s'", libname);
    if (strstr(name, "::"))
        return qos_fail(c, node, "QoS profile name '%s' must not contain '::'", name);
    snprintf(full, sizeof full, "%s::%s", libname, name);
    if ((dup = find_profile(lib, full)) != NULL)
        return qos_fail(c, node, "duplicate QoS profile '%s' (first defined at line %ld)", full,
                    dup->line);
    if (lib->n == lib->cap) {
        size_t cap = lib->cap ? 2 * lib->cap : 16;
        qos_profile *np = realloc(lib->profiles, cap * sizeof *np);
        if (!np)
            return qos_fail(c, node, "out of memory");
        lib->profiles = np;
        lib->cap = cap;
    }
    p = &lib->profiles[lib->n];
    memset(p, 0, sizeof *p);
    if (!(p->name = strdup(full)))
        return qos_fail(c, node, "out of memory");
    p->line = xmlGetLineNo(node);
    p->node = node;
    lib->n++;
    return 0;
}

static int read_library(const load_ctx *c, xmlNodePtr libnode)
{
    static const char *const lib_attrs[] = {"name"};
    char libname[256];
    xmlNodePtr n = NULL;
    int bad = 0;

    if (check_attributes(c, libnode, lib_attrs, 1, "name") < 0 ||
        attribute(c, libnode, "name", libname, sizeof libname) < 0)
        return -1;
    if (!libname[0])
        return qos_fail(c, libnode, "<qos_library> without a name attribute");
    if (strstr(libname, "::"))
        return qos_fail(c, libnode, "qos_library name '%s' must not contain '::'", libname);
    while ((n = qos_next_element(c, libnode, n, &bad)) != NULL) {
        if (strcmp(qos_nm(n), "qos_profile") != 0)
            return qos_fail(c, n, "<%s> in <qos_library> is not supported (only <qos_profile>)",
                        qos_nm(n));
        if (add_profile(c, libname, n) < 0)
            return -1;
    }
    return bad;
}

/* The document's libraries: root <dds> holding <qos_library> elements (the
 * other DDS-XML building blocks skipped), or a root <qos_library>. */
static int read_document(const load_ctx *c, xmlDocPtr doc)
{
    static const char *const other_blocks[] = {"types", "domain_library",
                                               "domain_participant_library",
                                               "application_library", "node_library",
                                               "deployment_library"};
    xmlNodePtr root = xmlDocGetRootElement(doc), n = NULL;
    int bad = 0;
    size_t i;

    if (!root)
        return qos_fail(c, NULL, "no root element");
    if (!qos_ddsxml_ns(root))
        return qos_fail(c, root, "root element <%s> is in namespace '%s', not DDS-XML's (%s)",
                    qos_nm(root), (const char *)root->ns->href, DDSXML_NS);
    if (strcmp(qos_nm(root), "qos_library") == 0)
        return read_library(c, root);
    if (strcmp(qos_nm(root), "dds") != 0)
        return qos_fail(c, root, "root element is <%s>, not <dds> (or <qos_library>)", qos_nm(root));
    while ((n = qos_next_element(c, root, n, &bad)) != NULL) {
        if (strcmp(qos_nm(n), "qos_library") == 0) {
            if (read_library(c, n) < 0)
                return -1;
            continue;
        }
        for (i = 0; i < N_OF(other_blocks) && strcmp(qos_nm(n), other_blocks[i]) != 0; i++)
            ;
        if (i == N_OF(other_blocks))
            return qos_fail(c, n, "unknown element <%s> in <dds>", qos_nm(n));
    }
    return bad;
}

/* ---- public -------------------------------------------------------------- */

/*
 * Parse len bytes of DDS-XML text; name is what messages call the file.
 * On success *out is a library the caller frees with lcac_qos_library_free
 * and 0 is returned; otherwise *out is NULL, err holds "NAME:LINE: message"
 * (malformed XML with libxml2's message; an unknown element, naming it and
 * where it was; a bad enumeration value, number or duration; an unknown
 * base profile or a cycle; a duplicate profile) and -1 is returned.
 * Nothing is printed.
 */
int lcac_qos_library_parse(const char *name, const char *text, size_t len, lcac_qos_library **out,
                           char *err, size_t err_size)
{
    load_ctx c;
    lcac_qos_library *lib;
    xmlDocPtr doc;
    size_t i;
    int rc = 0;

    if (out)
        *out = NULL;
    if (!name)
        name = "(QoS text)";
    if (!text || !out) {
        qos_put_err(err, err_size, "%s: no text to parse", name);
        return -1;
    }
    if (!(lib = calloc(1, sizeof *lib)) || !(lib->file = strdup(name))) {
        free(lib);
        qos_put_err(err, err_size, "%s: out of memory", name);
        return -1;
    }
    c.file = name;
    c.err = err;
    c.err_size = err_size;
    c.lib = lib;
    if (!(doc = qos_parse_xml(&c, text, len))) {
        lcac_qos_library_free(lib);
        return -1;
    }
    rc = read_document(&c, doc);
    for (i = 0; rc == 0 && i < lib->n; i++)
        rc = resolve(&c, &lib->profiles[i]);
    for (i = 0; i < lib->n; i++)
        lib->profiles[i].node = NULL;
    xmlFreeDoc(doc);
    if (rc < 0) {
        lcac_qos_library_free(lib);
        return -1;
    }
    *out = lib;
    return 0;
}

/*
 * Read and parse the profile file at path (see lcac_qos_library_parse; a
 * file that cannot be read gives lcac_text_file_read's "PATH: cannot open:
 * reason").
 */
int lcac_qos_library_load(const char *path, lcac_qos_library **out, char *err, size_t err_size)
{
    if (out)
        *out = NULL;
    if (!path || !path[0]) {
        qos_put_err(err, err_size, "no QoS profile file given");
        return -1;
    }
    size_t len = 0;
    char *text = lcac_text_file_read(path, MAX_FILE_BYTES, &len, err, err_size);
    if (!text)
        return -1;
    const int rc = lcac_qos_library_parse(path, text, len, out, err, err_size);
    free(text);
    return rc;
}

/* Free a library from lcac_qos_library_load/_parse (NULL is fine). */
void lcac_qos_library_free(lcac_qos_library *lib)
{
    size_t i;
    int k;

    if (!lib)
        return;
    for (i = 0; i < lib->n; i++) {
        for (k = 0; k < N_ENTITIES; k++)
            if (lib->profiles[i].qos[k])
                dds_delete_qos(lib->profiles[i].qos[k]);
        free(lib->profiles[i].name);
    }
    free(lib->profiles);
    free(lib->file);
    free(lib);
}

/*
 * A new dds_qos_t (the caller's, for dds_delete_qos) holding exactly the
 * policies the file gives profile ("library::profile") for the entity
 * kind, inheritance applied.  Policies the profile leaves out are left
 * out, so Cyclone's defaults (and, for readers and writers, the topic's
 * QoS) fill them at entity creation; the partition is the runtime's.
 * NULL with "no QoS profile 'x' in FILE (profiles: a, b, c)" in err when
 * there is no such profile, or a message on a bad argument.
 */
dds_qos_t *lcac_qos_create(const lcac_qos_library *lib, const char *profile,
                           enum lcac_qos_entity entity, char *err, size_t err_size)
{
    const qos_profile *p;
    dds_qos_t *q;
    size_t i, used;

    if (!lib || !profile) {
        qos_put_err(err, err_size, "no QoS library or profile name given");
        return NULL;
    }
    if ((int)entity < 0 || (int)entity >= N_ENTITIES) {
        qos_put_err(err, err_size, "QoS profile '%s': entity kind %d is not topic, reader or writer",
                profile, (int)entity);
        return NULL;
    }
    if (!(p = find_profile(lib, profile))) {
        used = (size_t)snprintf(err, err ? err_size : 0, "no QoS profile '%s' in %s (profiles: ",
                                profile, lib->file);
        for (i = 0; err && i < lib->n && used < err_size; i++)
            used += (size_t)snprintf(err + used, err_size - used, "%s%s", i ? ", " : "",
                                     lib->profiles[i].name);
        if (err && used < err_size)
            snprintf(err + used, err_size - used, "%s)", lib->n ? "" : "none");
        return NULL;
    }
    if (!(q = dds_create_qos())) {
        qos_put_err(err, err_size, "QoS profile '%s': out of memory", profile);
        return NULL;
    }
    dds_copy_qos(q, p->qos[entity]);
    return q;
}

/* The installed profile file, DATA_DIR/qos/lcac_qos.xml, found once per
 * process (lcac-host's federates start as threads, so once is guarded). */
static char installed_qos_path[PATH_MAX];
static pthread_once_t installed_qos_once = PTHREAD_ONCE_INIT;

static void find_installed_qos(void)
{
    if (lcac_data_path("qos/lcac_qos.xml", installed_qos_path, sizeof installed_qos_path) != 0 &&
        !installed_qos_path[0])
        snprintf(installed_qos_path, sizeof installed_qos_path, "share/lcac/qos/lcac_qos.xml");
}

/* The profile file to load: $LCAC_QOS_FILE when set and not empty, else
 * the data folder's (lcac/data_dir.h); when there is none, the path where
 * it was looked for, so that loading names it. */
const char *lcac_qos_default_path(void)
{
    const char *env = getenv("LCAC_QOS_FILE");

    if (env && env[0])
        return env;
    pthread_once(&installed_qos_once, find_installed_qos);
    return installed_qos_path;
}
