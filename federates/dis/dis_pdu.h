/*
 * dis_pdu.h - the Entity State PDU of IEEE 1278.1 (DIS), as the gateway
 * federate sends it: one craft's identity, location, velocity, attitude
 * and dead-reckoning parameters in the standard's 144-byte big-endian
 * layout, without variable parameters.
 *
 * Version 7 (IEEE 1278.1-2012) and version 6 (IEEE 1278.1a-1998) share
 * the layout; they differ only in header byte 10, the PDU status record
 * of version 7, which version 6 sends as padding.  The quantities are
 * the standard's: SI units, WGS84 geocentric ("world") coordinates,
 * Euler angles against the geocentric axes (dis_geodesy.h).
 */
#ifndef LCAC_DIS_PDU_H
#define LCAC_DIS_PDU_H

#include <stddef.h>
#include <stdint.h>

#define LCAC_DIS_ESPDU_BYTES 144

/* DIS enumerations (SISO-REF-010) the PDU carries. */
#define LCAC_DIS_PDU_TYPE_ENTITY_STATE 1
#define LCAC_DIS_FAMILY_ENTITY_INFORMATION 1
#define LCAC_DIS_CHARSET_ASCII 1
#define LCAC_DIS_DRM_RVW 4 /* dead reckoning DRM(R,V,W) */
/* PDU status of a version 7 Entity State PDU: TEI 0 (no difference),
 * LVC 0 (no statement), CEI 0 (not coupled), the standard's defaults. */
#define LCAC_DIS_PDU_STATUS_V7_DEFAULT 0x00

typedef struct lcac_dis_entity_type {
    uint8_t kind, domain;
    uint16_t country;
    uint8_t category, subcategory, specific, extra;
} lcac_dis_entity_type;

typedef struct lcac_dis_entity_state {
    uint8_t protocol_version;      /* 7 (IEEE 1278.1-2012) or 6 (1278.1a-1998) */
    uint8_t exercise_id;
    uint32_t timestamp;            /* DIS time stamp (lcac_dis_timestamp) */
    uint16_t site, application, entity;
    uint8_t force_id;
    lcac_dis_entity_type type, alternative_type;
    float velocity_mps[3];         /* linear velocity, world (geocentric) axes, m/s */
    double location_m[3];          /* world coordinates: WGS84 geocentric X, Y, Z, m */
    float orientation_rad[3];      /* psi, theta, phi: the body's Euler angles against the geocentric axes */
    uint32_t appearance;
    uint8_t dr_algorithm;          /* 4: DRM(R,V,W) */
    float dr_accel_mps2[3];        /* dead reckoning linear acceleration, world axes */
    float dr_angular_rps[3];       /* dead reckoning angular velocity, body axes, rad/s */
    char marking[12];              /* up to 11 ASCII characters, NUL-terminated; character set 1 (ASCII) */
    uint32_t capabilities;
} lcac_dis_entity_state;

/* The Entity State PDU of s, big-endian as the standard lays it out, into
 * out; returns LCAC_DIS_ESPDU_BYTES.  No variable parameters.  PDU status
 * byte 0 for version 6, and for version 7 the standard's default
 * (LCAC_DIS_PDU_STATUS_V7_DEFAULT).  The marking is sent up to its first
 * NUL or 11 characters, zero-filled, in character set 1; the dead
 * reckoning's 15 other-parameter bytes are zero. */
size_t lcac_dis_espdu_encode(const lcac_dis_entity_state *s, uint8_t out[LCAC_DIS_ESPDU_BYTES]);

/* The inverse, for tests and tools: 0, or -1 when in is not an Entity
 * State PDU of n bytes (wrong type, family, length).  A PDU with variable
 * parameters (its length 144 + 16 per parameter) is read without them.
 * s->marking is always NUL-terminated. */
int lcac_dis_espdu_decode(const uint8_t *in, size_t n, lcac_dis_entity_state *s);

/* DIS time stamp: seconds past the hour in units of 3600/2^31 s, in bits
 * 31..1; bit 0 = 1 absolute, 0 relative.  Seconds outside [0, 3600) are
 * taken modulo the hour; a non-finite value stamps 0 past the hour.  The
 * count is truncated, so a stamp never runs ahead of its time. */
uint32_t lcac_dis_timestamp(double seconds_past_hour, int absolute);

/* The seconds past the hour a time stamp stands for (the inverse of
 * lcac_dis_timestamp to within one unit, 3600/2^31 s). */
double lcac_dis_timestamp_seconds(uint32_t timestamp);

/* The appearance word: the DIS surface platform appearance record
 * (SISO-REF-010), whose standard bits are all 0 here - uniform paint, no
 * mobility kill, no damage, smoke, wake, lights or flames, not frozen,
 * active - because the model carries none of them (a frozen federation
 * publishes no frames, and the engines' state is not in CraftState).  The
 * record has no bit for a craft on its cushion; bit 30, which it leaves
 * unused, is the project's: 1 on cushion, 0 hull-borne.  A DIS receiver
 * that decodes the standard record ignores it. */
#define LCAC_DIS_APPEARANCE_ON_CUSHION (1u << 30)

/* On cushion: the hull touches nothing (hull_fz_lbf 0, overland's hull
 * contact) and the cushion's pressure lifts the craft (cushion_fz_lbf < 0,
 * body Z down).  Else hull-borne (resting or sliding on the hull) or off
 * the ground: 0. */
int lcac_dis_on_cushion(double hull_fz_lbf, double cushion_fz_lbf);

#endif
