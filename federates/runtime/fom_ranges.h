/*
 * fom_ranges.h - the range of every field of every type of the object
 * model (idl/lcac.idl), written once as C data, and the one check that
 * walks it.
 *
 * Each entry names a field of a type (by its descriptor), where it is in
 * the C sample (offsetof), how many elements it has and what they are, and
 * the closed interval [min, max] every element must lie in.  The bounds are
 * physical: generous enough for any real LCAC run, narrow enough that a
 * number no run can produce (1e308 ft^3/s of fan flow, a tick of 4.6e18) is
 * refused before it reaches a model.  A tick also carries its schedule: a
 * 30 Hz topic's tick is a multiple of 5, the visual's a multiple of 3.
 *
 * Finer rules that tie fields together (a quaternion's norm, a point
 * measured no later than its sample, features_total >= the sequence's
 * length) stay in the federates' lcac_fed_validate_fn, which call
 * lcac_fom_check first.  idl/README.md lists the table ("Field ranges"),
 * and tests/federation/test_fom_ranges.c checks that it lists every entry.
 */
#ifndef LCAC_FOM_RANGES_H
#define LCAC_FOM_RANGES_H

#include <stddef.h>

#include <dds/dds.h>

#include "lcac.h"

/* The largest tick any sample may carry: 1e12 ticks of 1/150 s is over
 * 200 years, far beyond any run, yet far below where a double or a
 * long long loses a tick. */
#define LCAC_FOM_MAX_TICK 1e12

enum lcac_fom_kind {
    LCAC_FOM_F64,      /* double: finite and within [min, max] */
    LCAC_FOM_I32,      /* long or enum (32 bits) within [min, max] */
    LCAC_FOM_I64,      /* long long within [min, max] */
    LCAC_FOM_TICK,     /* long long within [min, max], a multiple of step when >= 0 */
    LCAC_FOM_U64,      /* unsigned long long: any value (a hash) */
    LCAC_FOM_BOOL,     /* boolean: the octet is 0 or 1 */
    LCAC_FOM_STRING,   /* string<count - 1>: a NUL within its count bytes */
    LCAC_FOM_STRUCT,   /* a nested struct of type sub, checked by its own entries */
    LCAC_FOM_SEQUENCE  /* sequence<sub, max>: length <= max, each element checked */
};

typedef struct lcac_fom_range {
    const dds_topic_descriptor_t *type; /* the struct the field belongs to */
    const char *field;                  /* its IDL name */
    size_t offset;                      /* offsetof in the C sample */
    size_t count;                       /* array elements (1: a scalar; string: bytes) */
    enum lcac_fom_kind kind;
    double min, max;
    long long step;                     /* LCAC_FOM_TICK: the schedule (1: any tick) */
    const char *unit;                   /* for idl/README.md's table */
    const dds_topic_descriptor_t *sub;  /* LCAC_FOM_STRUCT, LCAC_FOM_SEQUENCE: the element */
    size_t sub_size;                    /* LCAC_FOM_SEQUENCE: sizeof an element */
} lcac_fom_range;

/* The table: every field of every type of lcac.idl, in declaration order,
 * type after type; *n gets the number of entries. */
const lcac_fom_range *lcac_fom_ranges(size_t *n);

/*
 * Check every field of sample (of the type desc describes) against the
 * table, arrays element by element, nested structs and sequences through
 * their own entries.  0 when every field is in range; -1 with the first
 * failure in why, "tick T: FIELD[i] = VALUE outside [MIN, MAX]" (the
 * "tick T: " when the type has a tick), or "... is not a multiple of STEP",
 * "... not terminated within N characters"; -1 too for a type the table
 * does not know.
 */
int lcac_fom_check(const dds_topic_descriptor_t *desc, const void *sample, char *why,
                   size_t why_size);

/* The entry's range as idl/README.md's table shows it, e.g. "0 .. 1e+06",
 * "-1 .. 1e+12, a multiple of 5", "NUL within 49 bytes". */
void lcac_fom_range_text(const lcac_fom_range *r, char *buf, size_t size);

/* The IDL's short name of a type (CraftState for lcac::fom::CraftState). */
const char *lcac_fom_type_name(const dds_topic_descriptor_t *desc);

#endif
