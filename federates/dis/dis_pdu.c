/*
 * dis_pdu.c - the Entity State PDU's bytes (dis_pdu.h).
 *
 * IEEE 1278.1 sends every field big-endian ("network byte order"), the
 * floating-point ones as IEEE 754 binary32 and binary64.  The offsets
 * below are the standard's (1278.1-2012, 7.2.2; 1278.1a-1998, 5.3.3.1):
 *
 *     0 header (12): version, exercise, PDU type, family, time stamp (4),
 *       length (2), PDU status (v7) or padding (v6), padding
 *    12 entity id: site, application, entity (uint16 each)
 *    18 force id            19 number of variable parameters
 *    20 entity type (8)     28 alternative entity type (8)
 *    36 linear velocity     float32 x3
 *    48 location            float64 x3
 *    72 orientation         float32 x3 (psi, theta, phi)
 *    84 appearance          uint32
 *    88 dead reckoning: algorithm, 15 other bytes, linear acceleration
 *       (104, float32 x3), angular velocity (116, float32 x3)
 *   128 marking: character set, 11 characters
 *   140 capabilities        uint32       -> 144 bytes
 */
#include "dis_pdu.h"

#include <math.h>
#include <string.h>

_Static_assert(sizeof(float) == 4 && sizeof(double) == 8, "IEEE 754 binary32 and binary64");

enum espdu_offset {
    OFF_VERSION = 0,
    OFF_EXERCISE = 1,
    OFF_PDU_TYPE = 2,
    OFF_FAMILY = 3,
    OFF_TIMESTAMP = 4,
    OFF_LENGTH = 8,
    OFF_STATUS = 10,
    OFF_ENTITY_ID = 12,
    OFF_FORCE = 18,
    OFF_N_VARIABLE = 19,
    OFF_TYPE = 20,
    OFF_ALT_TYPE = 28,
    OFF_VELOCITY = 36,
    OFF_LOCATION = 48,
    OFF_ORIENTATION = 72,
    OFF_APPEARANCE = 84,
    OFF_DR_ALGORITHM = 88,
    OFF_DR_ACCEL = 104,
    OFF_DR_ANGULAR = 116,
    OFF_MARKING = 128,
    OFF_CAPABILITIES = 140
};

#define MARKING_CHARS 11
#define VARIABLE_PARAMETER_BYTES 16
#define TIMESTAMP_UNITS_PER_HOUR 2147483648.0 /* 2^31 */

static void put_u16(uint8_t *p, uint16_t v)
{
    p[0] = (uint8_t)(v >> 8);
    p[1] = (uint8_t)v;
}

static void put_u32(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (24 - 8 * i));
}

static void put_f32s(uint8_t *p, const float v[3])
{
    for (int k = 0; k < 3; k++) {
        uint32_t bits;
        memcpy(&bits, &v[k], sizeof bits);
        put_u32(p + 4 * k, bits);
    }
}

static void put_f64s(uint8_t *p, const double v[3])
{
    for (int k = 0; k < 3; k++) {
        uint64_t bits;
        memcpy(&bits, &v[k], sizeof bits);
        put_u32(p + 8 * k, (uint32_t)(bits >> 32));
        put_u32(p + 8 * k + 4, (uint32_t)bits);
    }
}

static void put_type(uint8_t *p, const lcac_dis_entity_type *t)
{
    p[0] = t->kind;
    p[1] = t->domain;
    put_u16(p + 2, t->country);
    p[4] = t->category;
    p[5] = t->subcategory;
    p[6] = t->specific;
    p[7] = t->extra;
}

static uint16_t get_u16(const uint8_t *p)
{
    return (uint16_t)((unsigned)p[0] << 8 | p[1]);
}

static uint32_t get_u32(const uint8_t *p)
{
    return (uint32_t)p[0] << 24 | (uint32_t)p[1] << 16 | (uint32_t)p[2] << 8 | p[3];
}

static void get_f32s(const uint8_t *p, float v[3])
{
    for (int k = 0; k < 3; k++) {
        const uint32_t bits = get_u32(p + 4 * k);
        memcpy(&v[k], &bits, sizeof bits);
    }
}

static void get_f64s(const uint8_t *p, double v[3])
{
    for (int k = 0; k < 3; k++) {
        const uint64_t bits = (uint64_t)get_u32(p + 8 * k) << 32 | get_u32(p + 8 * k + 4);
        memcpy(&v[k], &bits, sizeof bits);
    }
}

static void get_type(const uint8_t *p, lcac_dis_entity_type *t)
{
    t->kind = p[0];
    t->domain = p[1];
    t->country = get_u16(p + 2);
    t->category = p[4];
    t->subcategory = p[5];
    t->specific = p[6];
    t->extra = p[7];
}

static void put_header(const lcac_dis_entity_state *s, uint8_t *out)
{
    out[OFF_VERSION] = s->protocol_version;
    out[OFF_EXERCISE] = s->exercise_id;
    out[OFF_PDU_TYPE] = LCAC_DIS_PDU_TYPE_ENTITY_STATE;
    out[OFF_FAMILY] = LCAC_DIS_FAMILY_ENTITY_INFORMATION;
    put_u32(out + OFF_TIMESTAMP, s->timestamp);
    put_u16(out + OFF_LENGTH, LCAC_DIS_ESPDU_BYTES);
    /* version 6 has padding where version 7 has the PDU status record */
    out[OFF_STATUS] = s->protocol_version >= 7 ? LCAC_DIS_PDU_STATUS_V7_DEFAULT : 0;
}

size_t lcac_dis_espdu_encode(const lcac_dis_entity_state *s, uint8_t out[LCAC_DIS_ESPDU_BYTES])
{
    memset(out, 0, LCAC_DIS_ESPDU_BYTES);
    put_header(s, out);
    put_u16(out + OFF_ENTITY_ID, s->site);
    put_u16(out + OFF_ENTITY_ID + 2, s->application);
    put_u16(out + OFF_ENTITY_ID + 4, s->entity);
    out[OFF_FORCE] = s->force_id;
    out[OFF_N_VARIABLE] = 0;
    put_type(out + OFF_TYPE, &s->type);
    put_type(out + OFF_ALT_TYPE, &s->alternative_type);
    put_f32s(out + OFF_VELOCITY, s->velocity_mps);
    put_f64s(out + OFF_LOCATION, s->location_m);
    put_f32s(out + OFF_ORIENTATION, s->orientation_rad);
    put_u32(out + OFF_APPEARANCE, s->appearance);
    out[OFF_DR_ALGORITHM] = s->dr_algorithm;
    put_f32s(out + OFF_DR_ACCEL, s->dr_accel_mps2);
    put_f32s(out + OFF_DR_ANGULAR, s->dr_angular_rps);
    out[OFF_MARKING] = LCAC_DIS_CHARSET_ASCII;
    /* characters after the first NUL stay zero */
    for (int i = 0; i < MARKING_CHARS && s->marking[i] != '\0'; i++)
        out[OFF_MARKING + 1 + i] = (uint8_t)s->marking[i];
    put_u32(out + OFF_CAPABILITIES, s->capabilities);
    return LCAC_DIS_ESPDU_BYTES;
}

/* Whether in is an Entity State PDU whose length field says n bytes. */
static int espdu_framed(const uint8_t *in, size_t n)
{
    if (in == NULL || n < LCAC_DIS_ESPDU_BYTES)
        return 0;
    const size_t variable_bytes = (size_t)in[OFF_N_VARIABLE] * VARIABLE_PARAMETER_BYTES;
    return in[OFF_PDU_TYPE] == LCAC_DIS_PDU_TYPE_ENTITY_STATE &&
           in[OFF_FAMILY] == LCAC_DIS_FAMILY_ENTITY_INFORMATION && get_u16(in + OFF_LENGTH) == n &&
           n == LCAC_DIS_ESPDU_BYTES + variable_bytes;
}

int lcac_dis_espdu_decode(const uint8_t *in, size_t n, lcac_dis_entity_state *s)
{
    if (!espdu_framed(in, n))
        return -1;
    memset(s, 0, sizeof *s);
    s->protocol_version = in[OFF_VERSION];
    s->exercise_id = in[OFF_EXERCISE];
    s->timestamp = get_u32(in + OFF_TIMESTAMP);
    s->site = get_u16(in + OFF_ENTITY_ID);
    s->application = get_u16(in + OFF_ENTITY_ID + 2);
    s->entity = get_u16(in + OFF_ENTITY_ID + 4);
    s->force_id = in[OFF_FORCE];
    get_type(in + OFF_TYPE, &s->type);
    get_type(in + OFF_ALT_TYPE, &s->alternative_type);
    get_f32s(in + OFF_VELOCITY, s->velocity_mps);
    get_f64s(in + OFF_LOCATION, s->location_m);
    get_f32s(in + OFF_ORIENTATION, s->orientation_rad);
    s->appearance = get_u32(in + OFF_APPEARANCE);
    s->dr_algorithm = in[OFF_DR_ALGORITHM];
    get_f32s(in + OFF_DR_ACCEL, s->dr_accel_mps2);
    get_f32s(in + OFF_DR_ANGULAR, s->dr_angular_rps);
    memcpy(s->marking, in + OFF_MARKING + 1, MARKING_CHARS);
    s->marking[MARKING_CHARS] = '\0';
    s->capabilities = get_u32(in + OFF_CAPABILITIES);
    return 0;
}

uint32_t lcac_dis_timestamp(double seconds_past_hour, int absolute)
{
    double s = isfinite(seconds_past_hour) ? fmod(seconds_past_hour, 3600.0) : 0.0;
    if (s < 0.0)
        s += 3600.0;
    double units = floor(s / 3600.0 * TIMESTAMP_UNITS_PER_HOUR);
    /* s just below 3600 can round up to a whole hour: that is 0 past the next */
    if (units >= TIMESTAMP_UNITS_PER_HOUR || units < 0.0)
        units = 0.0;
    return (uint32_t)units << 1 | (absolute ? 1u : 0u);
}

double lcac_dis_timestamp_seconds(uint32_t timestamp)
{
    return (double)(timestamp >> 1) * (3600.0 / TIMESTAMP_UNITS_PER_HOUR);
}

int lcac_dis_on_cushion(double hull_fz_lbf, double cushion_fz_lbf)
{
    return hull_fz_lbf == 0.0 && cushion_fz_lbf < 0.0;
}
