/*
 * interop_standin - a Cyclone DDS stand-in for the motion federate, the
 * other end of lcac-fastdds-pilot in the deploy_interop_pair test.
 *
 *     interop_standin DOMAIN EXERCISE FRAMES STATES.csv LIFT PITCH_P PITCH_S
 *                     BOW_P BOW_S AZ_P_DEG AZ_S_DEG
 *
 * It joins like a federate (the project's runtime and qos/lcac_qos.xml,
 * role "motion"), publishes CraftState(0), then for T = 0, 5, ..., 5 (FRAMES-1)
 * waits for PilotControls(T) and publishes CraftState(T+5), the motion
 * federate's schedule.  Every PilotControls it takes is checked twice:
 *  - on the wire (dds_takecdr): encapsulation CDR_LE 00 01 (CDR_BE 00 00)
 *    and 4 + 80 bytes, the XCDR1 layout (XCDR2 would be 76: no padding
 *    after the 32-bit key);
 *  - decoded: craft 1, the tick, and every value exactly the commanded one
 *    (the degrees converted as the pilot does).
 * The states carry values no physics would give (fractions of T, and the
 * controls just received in the velocity and rates), written with %.17g to
 * STATES.csv in the pilot's --states columns, so the test compares the two
 * files byte for byte.  Exit 0 when every frame was right, 1 otherwise.
 */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <dds/dds.h>
/* ddsi_serdata.h pulls in Cyclone's atomics, written with the GNU keyword
 * "asm"; strict C11 only has __asm__ (as tests/federation/test_fom.c). */
#if !defined(asm)
#define asm __asm__
#define STANDIN_DEFINED_ASM 1
#endif
#include <dds/ddsi/ddsi_serdata.h>
#if defined(STANDIN_DEFINED_ASM)
#undef asm
#endif

#include "fed.h"
#include "fed_fom.h"
#include "fom.h"
#include "lcac.h"

#define STANDIN_WAIT_S 60.0            /* per frame, at most */
#define PILOT_CONTROLS_XCDR1_BYTES 80  /* 4 key + 4 pad + 8 tick + 8 doubles */

static const double kPi = 3.14159265358979323846;

typedef struct expected {
    double lift, pitch[2], bow[2], az[2], rudder_deg;
} expected;

static int host_little_endian(void)
{
    const uint16_t one = 1;
    unsigned char b;
    memcpy(&b, &one, 1);
    return b == 1;
}

/* Takes one PilotControls, checks its wire form, decodes it; 1 got one, 0
 * none yet, -1 wire form wrong (message printed). */
static int take_controls(dds_entity_t reader, lcac_fom_PilotControls *c)
{
    struct ddsi_serdata *sd = NULL;
    dds_sample_info_t info;
    const dds_return_t n = dds_takecdr(reader, &sd, 1, &info, DDS_ANY_STATE);
    if (n <= 0)
        return 0;
    if (!info.valid_data) {
        ddsi_serdata_unref(sd);
        return 0;
    }
    unsigned char hdr[4];
    const size_t size = ddsi_serdata_size(sd);
    ddsi_serdata_to_ser(sd, 0, sizeof hdr, hdr);
    const int decoded = ddsi_serdata_to_sample(sd, c, NULL, NULL);
    ddsi_serdata_unref(sd);
    const unsigned char want = host_little_endian() ? 0x01 : 0x00;
    if (hdr[0] != 0x00 || hdr[1] != want || size != 4 + PILOT_CONTROLS_XCDR1_BYTES || !decoded) {
        fprintf(stderr, "interop_standin: PilotControls on the wire: encapsulation %02x %02x, %zu bytes%s "
                "(want 00 %02x, %d: XCDR1)\n", hdr[0], hdr[1], size, decoded ? "" : ", not decodable",
                want, 4 + PILOT_CONTROLS_XCDR1_BYTES);
        return -1;
    }
    return 1;
}

static int controls_right(const lcac_fom_PilotControls *c, long long T, const expected *x)
{
    return c->craft_id == 1 && c->tick == T && c->lift_throttle == x->lift && c->prop_pitch[0] == x->pitch[0] &&
           c->prop_pitch[1] == x->pitch[1] && c->bow_thrust[0] == x->bow[0] && c->bow_thrust[1] == x->bow[1] &&
           c->bow_azimuth_rad[0] == x->az[0] && c->bow_azimuth_rad[1] == x->az[1] &&
           c->rudder_deg == x->rudder_deg;
}

/* State(T): made-up values that exercise every field; the controls of the
 * frame before in the velocity and rates. */
static void state_at(long long T, const lcac_fom_PilotControls *c, lcac_fom_CraftState *s)
{
    memset(s, 0, sizeof *s);
    s->craft_id = 1;
    s->tick = T;
    s->pos_ned_ft[0] = (double)T * 0.1;
    s->pos_ned_ft[1] = -(double)T / 3.0;
    s->pos_ned_ft[2] = -11.25 - (double)T / 7.0;
    s->quat_bn[0] = 1.0;
    s->vel_body_fps[0] = c ? c->prop_pitch[0] + c->lift_throttle : 0.0;
    s->vel_body_fps[1] = c ? c->prop_pitch[1] : 0.0;
    s->vel_body_fps[2] = c ? c->bow_azimuth_rad[0] : 0.0;
    s->rate_body_rps[0] = c ? c->bow_thrust[0] : 0.0;
    s->rate_body_rps[1] = c ? c->bow_thrust[1] : 0.0;
    s->rate_body_rps[2] = c ? c->bow_azimuth_rad[1] : 1e-300;
    s->c_bn[0] = s->c_bn[4] = s->c_bn[8] = 1.0;
}

static void csv_row(FILE *f, const lcac_fom_CraftState *s)
{
    fprintf(f, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n", (long long)s->tick,
            s->pos_ned_ft[0], s->pos_ned_ft[1], -s->pos_ned_ft[2], s->vel_body_fps[0], s->vel_body_fps[1],
            s->vel_body_fps[2], s->rate_body_rps[0], s->rate_body_rps[1], s->rate_body_rps[2]);
}

static int parse_args(int argc, char **argv, int *frames, expected *x)
{
    if (argc != 13)
        return -1;
    char *end;
    *frames = (int)strtol(argv[3], &end, 10);
    if (*end || *frames < 1 || *frames > 100000)
        return -1;
    double v[8];
    for (int i = 0; i < 8; i++) {
        v[i] = strtod(argv[5 + i], &end);
        if (*end)
            return -1;
    }
    x->lift = v[0];
    x->pitch[0] = v[1], x->pitch[1] = v[2];
    x->bow[0] = v[3], x->bow[1] = v[4];
    x->az[0] = v[5] * kPi / 180.0, x->az[1] = v[6] * kPi / 180.0;
    x->rudder_deg = v[7];
    return 0;
}

int main(int argc, char **argv)
{
    int frames = 0;
    expected x;
    if (parse_args(argc, argv, &frames, &x) != 0) {
        fprintf(stderr, "usage: interop_standin DOMAIN EXERCISE FRAMES STATES.csv LIFT PITCH_P PITCH_S "
                        "BOW_P BOW_S AZ_P_DEG AZ_S_DEG RUDDER_DEG\n");
        return 2;
    }
    char *fargv[] = {argv[0], "--domain", argv[1], "--exercise", argv[2], "--name", "motion-standin",
                     "--qos", LCAC_QOS_FILE_PATH, "--quiet", NULL};
    lcac_fed_options o;
    if (lcac_fed_parse_args(10, fargv, "motion", "", &o) != 0)
        return 2;
    FILE *csv = fopen(argv[4], "w");
    if (!csv) {
        fprintf(stderr, "interop_standin: cannot write %s\n", argv[4]);
        return 2;
    }
    fprintf(csv, "tick,north_ft,east_ft,alt_ft,u_fps,v_fps,w_fps,p_rps,q_rps,r_rps\n");
    char err[512];
    lcac_fed *f = lcac_fed_join(&o, err, sizeof err);
    if (!f) {
        fprintf(stderr, "interop_standin: %s\n", err);
        fclose(csv);
        return 1;
    }
    const dds_entity_t sw = lcac_fed_open_writer(f, &lcac_fom_CraftState_desc, LCAC_TOPIC_CRAFT_STATE,
                                                 "lcac::forces_owned_primary", err, sizeof err);
    const dds_entity_t ct = lcac_fed_topic(f, &lcac_fom_PilotControls_desc, LCAC_TOPIC_PILOT_CONTROLS);
    const dds_entity_t cr = ct < 0 ? ct : lcac_fed_reader(f, ct, "lcac::state_30hz");
    int bad = 0, good = 0;
    if (sw < 0 || cr < 0) {
        fprintf(stderr, "interop_standin: %s\n", sw < 0 ? err : "PilotControls reader");
        bad = 1;
    }
    lcac_fed_set_state(f, lcac_fom_RUNNING, 0);
    lcac_fom_CraftState s;
    state_at(0, NULL, &s);
    if (!bad && dds_write(sw, &s) == DDS_RETCODE_OK)
        csv_row(csv, &s);
    for (long long k = 0; !bad && k < frames; k++) {
        const long long T = 5 * k;
        lcac_fom_PilotControls c;
        int got = 0;
        const dds_time_t until = dds_time() + DDS_SECS(STANDIN_WAIT_S);
        while ((got = take_controls(cr, &c)) == 0 && dds_time() < until) {
            lcac_fed_poll_peers(f, err, sizeof err);
            dds_sleepfor(DDS_MSECS(1));
        }
        if (got <= 0) {
            fprintf(stderr, "interop_standin: %s PilotControls tick %lld\n", got < 0 ? "bad" : "no", T);
            bad = 1;
            break;
        }
        if (!controls_right(&c, T, &x)) {
            fprintf(stderr, "interop_standin: PilotControls tick %lld (craft %" PRId32 ", tick %lld) lift %.17g "
                    "pitch %.17g %.17g bow %.17g %.17g az %.17g %.17g rudder %.17g: not as commanded\n", T,
                    c.craft_id, (long long)c.tick, c.lift_throttle, c.prop_pitch[0], c.prop_pitch[1],
                    c.bow_thrust[0], c.bow_thrust[1], c.bow_azimuth_rad[0], c.bow_azimuth_rad[1], c.rudder_deg);
            bad = 1;
            break;
        }
        good++;
        state_at(T + 5, &c, &s);
        if (dds_write(sw, &s) != DDS_RETCODE_OK) {
            fprintf(stderr, "interop_standin: writing CraftState tick %lld failed\n", T + 5);
            bad = 1;
            break;
        }
        csv_row(csv, &s);
        lcac_fed_set_state(f, lcac_fom_RUNNING, T);
    }
    fclose(csv);
    printf("controls_checked %d of %d (XCDR1 on the wire, values as commanded)\n", good, frames);
    lcac_fed_resign(f); /* RESIGNED: the pilot ends */
    return bad ? 1 : 0;
}
