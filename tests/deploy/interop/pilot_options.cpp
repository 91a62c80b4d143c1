/*
 * pilot_options.cpp - parses lcac-fastdds-pilot's command line.
 *
 * Every number is checked in full (no trailing characters, finite, in its
 * range) so a typo is an error naming the option, never a silent zero.
 */
#include "pilot_options.hpp"

#include <getopt.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace lcac_interop {

namespace {

const double kPi = 3.14159265358979323846;

bool parse_double(const char *s, double lo, double hi, double &out)
{
    char *end = nullptr;
    errno = 0;
    const double v = std::strtod(s, &end);
    if (end == s || *end != '\0' || errno != 0 || !std::isfinite(v) || v < lo || v > hi)
        return false;
    out = v;
    return true;
}

bool parse_long(const char *s, long long lo, long long hi, long long &out)
{
    char *end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s, &end, 10);
    if (end == s || *end != '\0' || errno != 0 || v < lo || v > hi)
        return false;
    out = v;
    return true;
}

/* "A,B": two numbers in [lo, hi]. */
bool parse_pair(const char *s, double lo, double hi, double out[2])
{
    const char *comma = std::strchr(s, ',');
    if (!comma)
        return false;
    const std::string a(s, static_cast<size_t>(comma - s));
    return parse_double(a.c_str(), lo, hi, out[0]) && parse_double(comma + 1, lo, hi, out[1]);
}

} // namespace

void print_pilot_usage(const char *prog)
{
    std::printf(
        "usage: %s --domain ID --exercise NAME [options]\n"
        "\n"
        "A pilot built with eProsima Fast DDS from idl/lcac.idl alone: joins the\n"
        "LCAC federation execution (domain ID, partition NAME), reads\n"
        "lcac::fom::CraftState of one craft and writes lcac::fom::PilotControls on\n"
        "the federation's schedule: controls(0) at once, then controls(T) for\n"
        "T = 5, 10, ... as soon as state(T-5) has arrived.  It also publishes a\n"
        "FederateStatus (role 'pilot') with the object model's hash.  It ends when\n"
        "the motion federate resigns or the craft state's writer leaves (the run\n"
        "is over), on a STOP command, after --last-tick, or fails after --timeout.\n"
        "Loopback only.\n"
        "\n"
        "  --domain ID            DDS domain id of the exercise (0..232, required)\n"
        "  --exercise NAME        the exercise: the partition of every entity (required)\n"
        "  --craft ID             craft id to read and command (default 1)\n"
        "  --name NAME            federate instance name (default fastdds-pilot)\n"
        "  --lift-throttle X      fan speed command, fraction of design, 0..1 (default 1)\n"
        "  --prop-pitch P,S       propeller pitch port,starboard, -1..1 (default 0,0)\n"
        "  --bow-thrust P,S       bow thrusters port,starboard, 0..1 (default 0,0)\n"
        "  --bow-azimuth-deg P,S  bow thrust direction, deg, 0 forward, 90 starboard\n"
        "  --rudder-deg X         both rudders, deg, -30..30, + bow to starboard (default 0)\n"
        "  --last-tick T          last frame T to command (default: until the run ends)\n"
        "  --timeout S            fail after S seconds of wall time (default 60)\n"
        "  --participant-id N     our RTPS participant id, fixes our ports (default 20)\n"
        "  --cyclone-peers N      send discovery to Cyclone participant indices\n"
        "                         0..N-1 on 127.0.0.1 (default 20)\n"
        "  --states FILE          write every CraftState received as CSV\n"
        "  --verbose              log every frame\n"
        "  --help                 this text\n"
        "\n"
        "On exit it prints 'controls_written N', 'states_received N' and the last\n"
        "state read as 'last_state tick=T north_ft=... east_ft=... alt_ft=...\n"
        "u_fps=... v_fps=... w_fps=... r_rps=...' (%%.17g, exact).\n"
        "Exit status: 0 done, 1 DDS failure or timeout, 2 bad command line.\n",
        prog);
}

int parse_pilot_options(int argc, char **argv, PilotOptions &o, std::string &err)
{
    enum { O_DOMAIN = 256, O_EXERCISE, O_CRAFT, O_NAME, O_LIFT, O_PITCH, O_BOW, O_AZ,
           O_RUDDER, O_LAST, O_TIMEOUT, O_PID, O_PEERS, O_STATES, O_VERBOSE, O_HELP };
    static const struct option longopts[] = {
        {"domain", required_argument, nullptr, O_DOMAIN},
        {"exercise", required_argument, nullptr, O_EXERCISE},
        {"craft", required_argument, nullptr, O_CRAFT},
        {"name", required_argument, nullptr, O_NAME},
        {"lift-throttle", required_argument, nullptr, O_LIFT},
        {"prop-pitch", required_argument, nullptr, O_PITCH},
        {"bow-thrust", required_argument, nullptr, O_BOW},
        {"bow-azimuth-deg", required_argument, nullptr, O_AZ},
        {"rudder-deg", required_argument, nullptr, O_RUDDER},
        {"last-tick", required_argument, nullptr, O_LAST},
        {"timeout", required_argument, nullptr, O_TIMEOUT},
        {"participant-id", required_argument, nullptr, O_PID},
        {"cyclone-peers", required_argument, nullptr, O_PEERS},
        {"states", required_argument, nullptr, O_STATES},
        {"verbose", no_argument, nullptr, O_VERBOSE},
        {"help", no_argument, nullptr, O_HELP},
        {nullptr, 0, nullptr, 0}};
    opterr = 0;
    optind = 1;
    int c;
    while ((c = getopt_long(argc, argv, "", longopts, nullptr)) != -1) {
        const char *a = optarg;
        long long n = 0;
        bool ok = true;
        switch (c) {
        case O_DOMAIN: ok = parse_long(a, 0, 232, n); o.domain = static_cast<int>(n); break;
        case O_EXERCISE: o.exercise = a; ok = !o.exercise.empty() && o.exercise.size() <= 48; break;
        case O_CRAFT: ok = parse_long(a, 0, 2147483647LL, n); o.craft_id = static_cast<int>(n); break;
        case O_NAME: o.name = a; ok = !o.name.empty() && o.name.size() <= 48; break;
        case O_LIFT: ok = parse_double(a, 0.0, 1.0, o.lift_throttle); break;
        case O_PITCH: ok = parse_pair(a, -1.0, 1.0, o.prop_pitch); break;
        case O_BOW: ok = parse_pair(a, 0.0, 1.0, o.bow_thrust); break;
        case O_AZ: {
            double deg[2];
            ok = parse_pair(a, -360.0, 360.0, deg);
            o.bow_azimuth_rad[0] = deg[0] * kPi / 180.0;
            o.bow_azimuth_rad[1] = deg[1] * kPi / 180.0;
            break;
        }
        case O_RUDDER: ok = parse_double(a, -30.0, 30.0, o.rudder_deg); break;
        case O_LAST: ok = parse_long(a, 0, 1LL << 40, o.last_tick); break;
        case O_TIMEOUT: ok = parse_double(a, 0.1, 86400.0, o.timeout_s); break;
        case O_PID: ok = parse_long(a, 0, 119, n); o.participant_id = static_cast<int>(n); break;
        case O_PEERS: ok = parse_long(a, 1, 120, n); o.cyclone_peers = static_cast<int>(n); break;
        case O_STATES: o.states_csv = a; ok = !o.states_csv.empty(); break;
        case O_VERBOSE: o.verbose = true; break;
        case O_HELP: print_pilot_usage(argv[0]); return 1;
        default:
            err = std::string("unknown option or missing value: ") + argv[optind - 1] + " (--help lists them)";
            return -1;
        }
        if (!ok) {
            err = std::string("bad value for --") + longopts[c - O_DOMAIN].name + ": '" + a + "'";
            if (c == O_EXERCISE || c == O_NAME)
                err += " (1 to 48 characters)";
            return -1;
        }
    }
    if (optind < argc) {
        err = std::string("unexpected argument: ") + argv[optind];
        return -1;
    }
    if (o.domain < 0 || o.exercise.empty()) {
        err = "--domain and --exercise are required (--help)";
        return -1;
    }
    return 0;
}

} // namespace lcac_interop
