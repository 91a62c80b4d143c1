/*
 * qos_xml.c - the QoS file as a DDS-XML document: libxml2's parse, the
 * walk over elements, and the values (enumerations, integers, booleans,
 * durations), each error "FILE:LINE: message" (qos_private.h).
 *
 * libxml2 prints nothing: the parser runs with its error output off and a
 * structured error handler that keeps the first error, which becomes this
 * module's "FILE:LINE: malformed XML: ..." message.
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

/* ---- messages ------------------------------------------------------------ */

void qos_put_err(char *err, size_t err_size, const char *fmt, ...)
{
    va_list ap;

    if (!err || err_size == 0)
        return;
    va_start(ap, fmt);
    vsnprintf(err, err_size, fmt, ap);
    va_end(ap);
}

/* "FILE:LINE: message" for the element at, into the context's buffer; -1. */
int qos_fail(const load_ctx *c, const xmlNode *at, const char *fmt, ...)
{
    char msg[512];
    va_list ap;
    long line = at ? xmlGetLineNo(at) : 0;

    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    qos_put_err(c->err, c->err_size, "%s:%ld: %s", c->file, line > 0 ? line : 0, msg);
    return -1;
}

const char *qos_nm(const xmlNode *n)
{
    return (const char *)n->name;
}

/* No namespace (RTI's files) or DDS-XML's. */
int qos_ddsxml_ns(const xmlNode *n)
{
    const char *href = n->ns && n->ns->href ? (const char *)n->ns->href : NULL;

    return !href || strcmp(href, DDSXML_NS) == 0 || strcmp(href, DDSXML_NS_HTTPS) == 0;
}

/* ---- libxml2 ------------------------------------------------------------- */

/* libxml2 2.9 wants xmlInitParser called once before threads parse at the
 * same time; the once-flag is the one piece of static state here. */
static pthread_once_t xml_once = PTHREAD_ONCE_INIT;

static void xml_init(void)
{
    xmlInitParser();
}

typedef struct xml_first_error {
    int set;
    int line;
    char message[256];
} xml_first_error;

/* The parser's structured error handler: keeps the first error (warnings
 * are ignored), prints nothing. */
static void on_xml_error(void *data, xmlErrorPtr e)
{
    xmlParserCtxtPtr pc = data;
    xml_first_error *fe = pc ? pc->_private : NULL;
    size_t len;

    if (!fe || !e || fe->set || e->level < XML_ERR_ERROR)
        return;
    fe->set = 1;
    fe->line = e->line;
    snprintf(fe->message, sizeof fe->message, "%s", e->message ? e->message : "error");
    len = strlen(fe->message);
    while (len > 0 && (fe->message[len - 1] == '\n' || fe->message[len - 1] == ' '))
        fe->message[--len] = '\0';
}

xmlDocPtr qos_parse_xml(const load_ctx *c, const char *text, size_t len)
{
    xml_first_error fe = {0};
    xmlParserCtxtPtr pc;
    xmlDocPtr doc;

    if (len > (size_t)INT_MAX) {
        qos_put_err(c->err, c->err_size, "%s: file too large", c->file);
        return NULL;
    }
    pthread_once(&xml_once, xml_init);
    pc = xmlNewParserCtxt();
    if (!pc) {
        qos_put_err(c->err, c->err_size, "%s: out of memory", c->file);
        return NULL;
    }
    pc->_private = &fe;
    pc->sax->serror = on_xml_error;
    doc = xmlCtxtReadMemory(pc, text, (int)len, c->file, NULL,
                            XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING |
                                XML_PARSE_BIG_LINES);
    if (!fe.set && !doc) {
        xmlErrorPtr e = xmlCtxtGetLastError(pc);
        on_xml_error(pc, e);
        if (!fe.set) {
            fe.set = 1;
            fe.line = 1;
            snprintf(fe.message, sizeof fe.message, "the XML parser failed");
        }
    }
    xmlFreeParserCtxt(pc);
    if (fe.set) {
        xmlFreeDoc(doc);
        qos_put_err(c->err, c->err_size, "%s:%d: malformed XML: %s", c->file, fe.line > 0 ? fe.line : 1,
                fe.message);
        return NULL;
    }
    return doc;
}

/* ---- walking elements ---------------------------------------------------- */

static int qos_is_blank(const xmlChar *s)
{
    for (; s && *s; s++)
        if (*s != ' ' && *s != '\t' && *s != '\n' && *s != '\r')
            return 0;
    return 1;
}

/*
 * The next element child of node after prev (NULL: the first), skipping
 * comments and blank text; NULL at the end.  Sets *bad (and the message)
 * on text that is not blank or on an element outside DDS-XML's namespace.
 */
xmlNodePtr qos_next_element(const load_ctx *c, xmlNodePtr node, xmlNodePtr prev, int *bad)
{
    xmlNodePtr n = prev ? prev->next : node->children;

    for (; n; n = n->next) {
        if (n->type == XML_ELEMENT_NODE) {
            if (!qos_ddsxml_ns(n)) {
                *bad = qos_fail(c, n, "element <%s> is in namespace '%s', not DDS-XML's (%s)", qos_nm(n),
                            (const char *)n->ns->href, DDSXML_NS);
                return NULL;
            }
            return n;
        }
        if ((n->type == XML_TEXT_NODE || n->type == XML_CDATA_SECTION_NODE) &&
            !qos_is_blank(n->content)) {
            *bad = qos_fail(c, n, "unexpected text in <%s>", qos_nm(node));
            return NULL;
        }
    }
    return NULL;
}

/*
 * The element children of a policy, each matched to one of names[0..n)
 * into out[] (NULL when absent).  An unknown or repeated element is an
 * error naming it and the policy.
 */
int qos_policy_fields(const load_ctx *c, xmlNodePtr policy, const char *const *names,
                         size_t n, xmlNodePtr *out)
{
    xmlNodePtr f = NULL;
    int bad = 0;
    size_t i;

    for (i = 0; i < n; i++)
        out[i] = NULL;
    while ((f = qos_next_element(c, policy, f, &bad)) != NULL) {
        for (i = 0; i < n && strcmp(qos_nm(f), names[i]) != 0; i++)
            ;
        if (i == n)
            return qos_fail(c, f, "unknown element <%s> in <%s>", qos_nm(f), qos_nm(policy));
        if (out[i])
            return qos_fail(c, f, "<%s> given twice in <%s> (first at line %ld)", qos_nm(f), qos_nm(policy),
                        xmlGetLineNo(out[i]));
        out[i] = f;
    }
    return bad;
}

/* The text of a value element, blanks around it removed, into buf. */
int qos_value_text(const load_ctx *c, xmlNodePtr v, char *buf, size_t cap)
{
    size_t used = 0, start = 0;
    xmlNodePtr n;

    for (n = v->children; n; n = n->next) {
        size_t len;
        if (n->type == XML_COMMENT_NODE)
            continue;
        if (n->type != XML_TEXT_NODE && n->type != XML_CDATA_SECTION_NODE)
            return qos_fail(c, n, "<%s> in <%s> must hold a value, not <%s>", qos_nm(v), qos_nm(v->parent),
                        qos_nm(n));
        len = strlen((const char *)n->content);
        if (used + len >= cap)
            return qos_fail(c, v, "<%s> in <%s>: value too long", qos_nm(v), qos_nm(v->parent));
        memcpy(buf + used, n->content, len);
        used += len;
    }
    buf[used] = '\0';
    while (used > 0 && strchr(" \t\r\n", buf[used - 1]))
        buf[--used] = '\0';
    while (buf[start] && strchr(" \t\r\n", buf[start]))
        start++;
    memmove(buf, buf + start, used - start + 1);
    if (buf[0] == '\0')
        return qos_fail(c, v, "<%s> in <%s> is empty", qos_nm(v), qos_nm(v->parent));
    return 0;
}

/* ---- values -------------------------------------------------------------- */

/* An enumeration value as the DCPS IDL spells it (RTI's "DDS_" prefix
 * accepted too); an unknown one is an error listing the valid ones. */
int qos_read_enum(const load_ctx *c, xmlNodePtr v, const enum_value *tab, size_t n, int *out)
{
    char buf[VALUE_CAP], choices[512];
    const char *s = buf;
    size_t i, used = 0;

    if (qos_value_text(c, v, buf, sizeof buf) < 0)
        return -1;
    if (strncmp(s, "DDS_", 4) == 0)
        s += 4;
    for (i = 0; i < n; i++)
        if (strcmp(s, tab[i].name) == 0) {
            *out = tab[i].value;
            return 0;
        }
    choices[0] = '\0';
    for (i = 0; i < n; i++)
        used += (size_t)snprintf(choices + used, sizeof choices - used, "%s%s", i ? ", " : "",
                                 tab[i].name);
    return qos_fail(c, v, "<%s> in <%s>: '%s' is not one of %s", qos_nm(v), qos_nm(v->parent), buf, choices);
}

/* A whole number in [min, INT32_MAX], decimal or 0x hex; LENGTH_UNLIMITED
 * is -1 where unlimited_ok. */
int qos_read_int(const load_ctx *c, xmlNodePtr v, int32_t min, bool unlimited_ok, int32_t *out)
{
    char buf[VALUE_CAP], *end;
    long long x;
    int base = 10;
    const char *s = buf;

    if (qos_value_text(c, v, buf, sizeof buf) < 0)
        return -1;
    if (unlimited_ok && strcmp(buf, "LENGTH_UNLIMITED") == 0) {
        *out = -1;
        return 0;
    }
    if (s[0] == '0' && (s[1] == 'x' || s[1] == 'X')) {
        base = 16;
        s += 2;
    }
    errno = 0;
    x = strtoll(s, &end, base);
    if (end == s || *end != '\0' || (s[0] == '+' || s[0] == ' ' || s[0] == '\t'))
        return qos_fail(c, v, "<%s> in <%s>: '%s' is not a whole number%s", qos_nm(v), qos_nm(v->parent), buf,
                    unlimited_ok ? " or LENGTH_UNLIMITED" : "");
    if (errno == ERANGE || x < min || x > INT32_MAX)
        return qos_fail(c, v, "<%s> in <%s>: %s is out of range (%ld to %ld%s)", qos_nm(v), qos_nm(v->parent),
                    buf, (long)min, (long)INT32_MAX, unlimited_ok ? ", or LENGTH_UNLIMITED" : "");
    *out = (int32_t)x;
    return 0;
}

int qos_read_bool(const load_ctx *c, xmlNodePtr v, bool *out)
{
    char buf[VALUE_CAP];

    if (qos_value_text(c, v, buf, sizeof buf) < 0)
        return -1;
    if (strcmp(buf, "true") == 0 || strcmp(buf, "1") == 0)
        *out = true;
    else if (strcmp(buf, "false") == 0 || strcmp(buf, "0") == 0)
        *out = false;
    else
        return qos_fail(c, v, "<%s> in <%s>: '%s' is not true, false, 1 or 0", qos_nm(v), qos_nm(v->parent),
                    buf);
    return 0;
}

/*
 * One part of a duration: <sec> (infinite_name DURATION_INFINITE_SEC) or
 * <nanosec> (DURATION_INFINITE_NSEC, below 10^9).  *infinite set for
 * DURATION_INFINITY, the infinite constant or its value 0x7fffffff.
 */
static int qos_read_duration_part(const load_ctx *c, xmlNodePtr v, const char *infinite_name,
                              const char *zero_name, long long max, long long *out, bool *infinite)
{
    char buf[VALUE_CAP], *end;
    long long x;
    const char *where = qos_nm(v->parent);

    if (qos_value_text(c, v, buf, sizeof buf) < 0)
        return -1;
    if (strcmp(buf, "DURATION_INFINITY") == 0 || strcmp(buf, infinite_name) == 0) {
        *infinite = true;
        return 0;
    }
    if (strcmp(buf, zero_name) == 0) {
        *out = 0;
        return 0;
    }
    if (buf[0] == '-' && buf[1] >= '0' && buf[1] <= '9')
        return qos_fail(c, v, "<%s> in <%s>: '%s' is a negative duration", qos_nm(v), where, buf);
    errno = 0;
    x = strtoll(buf, &end, 10);
    if (buf[0] < '0' || buf[0] > '9' || *end != '\0')
        return qos_fail(c, v,
                    "<%s> in <%s>: '%s' is not a duration (a whole number, DURATION_INFINITY or %s)",
                    qos_nm(v), where, buf, infinite_name);
    if (x == INT32_MAX) {
        *infinite = true;
        return 0;
    }
    if (errno == ERANGE || x > max)
        return qos_fail(c, v, "<%s> in <%s>: %s is out of range (0 to %lld)", qos_nm(v), where, buf, max);
    *out = x;
    return 0;
}

/* A duration element (<period>, <lease_duration> ...): <sec> and/or
 * <nanosec>, either one infinite making it DDS_INFINITY. */
int qos_read_duration(const load_ctx *c, xmlNodePtr v, dds_duration_t *out)
{
    static const char *const names[] = {"sec", "nanosec"};
    xmlNodePtr f[2];
    long long sec = 0, nsec = 0;
    bool infinite = false;

    if (qos_policy_fields(c, v, names, 2, f) < 0)
        return -1;
    if (!f[0] && !f[1])
        return qos_fail(c, v, "<%s> in <%s> needs <sec> and/or <nanosec>", qos_nm(v), qos_nm(v->parent));
    if (f[0] && qos_read_duration_part(c, f[0], "DURATION_INFINITE_SEC", "DURATION_ZERO_SEC",
                                   INT32_MAX - 1, &sec, &infinite) < 0)
        return -1;
    if (f[1] && qos_read_duration_part(c, f[1], "DURATION_INFINITE_NSEC", "DURATION_ZERO_NSEC",
                                   999999999, &nsec, &infinite) < 0)
        return -1;
    *out = infinite ? DDS_INFINITY : (dds_duration_t)(sec * 1000000000LL + nsec);
    return 0;
}

