/*
 * pilot_options.hpp - the command line of lcac-fastdds-pilot.
 *
 * The options say where the federation execution is (domain id and the
 * exercise's partition), which craft to fly, what to command, and how to
 * reach the Cyclone DDS participants on loopback (see fastdds_qos.hpp).
 */
#pragma once

#include <string>

namespace lcac_interop {

struct PilotOptions {
    int domain = -1;                   // DDS domain id of the exercise (required)
    std::string exercise;              // partition = exercise name (required)
    int craft_id = 1;                  // the federation's default craft
    std::string name = "fastdds-pilot"; // FederateStatus key, unique in the exercise
    double lift_throttle = 1.0;        // fraction of design fan speed, 0..1
    double prop_pitch[2] = {0.0, 0.0}; // port, starboard, -1..1
    double bow_thrust[2] = {0.0, 0.0}; // port, starboard, 0..1
    double bow_azimuth_rad[2] = {0.0, 0.0}; // body XY, 0 forward (given in degrees)
    double rudder_deg = 0.0;           // both rudders, -30..30, + trailing edges to starboard
    long long last_tick = -1;          // last frame T to command; -1: until the federation leaves
    double timeout_s = 60.0;           // wall-clock bound on the whole run
    int participant_id = 20;           // our RTPS participant id (fixes our ports)
    int cyclone_peers = 20;            // Cyclone participant indices 0..N-1 sent discovery
    std::string states_csv;            // every CraftState received, as CSV ("" none)
    bool verbose = false;
};

/* Parses argv into o.  Returns 0 to run, 1 when --help was printed (exit 0),
 * -1 on a bad command line with the message in err (exit 2). */
int parse_pilot_options(int argc, char **argv, PilotOptions &o, std::string &err);

void print_pilot_usage(const char *prog);

} // namespace lcac_interop
