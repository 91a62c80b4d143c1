/*
 * lcac-fastdds-pilot - a pilot federate built with another vendor's DDS
 * (eProsima Fast DDS 2.9, types from Fast DDS-Gen on idl/lcac.idl alone).
 *
 * It takes the place of the scenario federate's pilot (lcac-federation
 * --pilot external) and follows the federation's schedule
 * (federates/README.md): PilotControls(T) for T = 0, 5, 10, ... applies to
 * frame T and is published once CraftState(T-5) has been read; controls(0)
 * goes out at once.  Propulsion(T) waits for controls(T) and motion's
 * state(T) waits for propulsion, so the pilot is never more than one frame
 * ahead and the federation never waits for it for longer than one
 * round trip.  The commanded values are constant, set by the options, so
 * a run can be compared with lcac-sim on a scenario with the same controls.
 *
 * It ends when the motion federate resigns or every CraftState writer
 * has left (the run is over), on a STOP command, after --last-tick, or, failing, after --timeout.
 */
#include <csignal>
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "federation_link.hpp"
#include "fom_hash.hpp"
#include "pilot_options.hpp"

namespace {

using lcac_interop::FederationLink;
using lcac_interop::PilotOptions;

volatile std::sig_atomic_t g_stop = 0; // SIGINT / SIGTERM
void on_signal(int) { g_stop = 1; }

double seconds_since(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

lcac::fom::PilotControls controls_at(const PilotOptions &o, long long T)
{
    lcac::fom::PilotControls c;
    c.craft_id(o.craft_id);
    c.tick(T);
    c.lift_throttle(o.lift_throttle);
    c.prop_pitch({o.prop_pitch[0], o.prop_pitch[1]});
    c.bow_thrust({o.bow_thrust[0], o.bow_thrust[1]});
    c.bow_azimuth_rad({o.bow_azimuth_rad[0], o.bow_azimuth_rad[1]});
    c.rudder_deg(o.rudder_deg);
    return c;
}

lcac::fom::FederateStatus status_of(const PilotOptions &o, lcac::fom::FederateState st, long long tick)
{
    lcac::fom::FederateStatus s;
    s.federate(o.name);
    s.role("pilot");
    s.state(st);
    s.tick(tick);
    s.fom_hash(lcac_interop::fom_hash());
    s.terrain_hash(0);     // a pilot loads no terrain
    s.first_late_tick(-1); // lockstep: never late
    return s;
}

void print_state(FILE *f, const char *prefix, const lcac::fom::CraftState &s)
{
    std::fprintf(f, "%stick=%lld north_ft=%.17g east_ft=%.17g alt_ft=%.17g u_fps=%.17g v_fps=%.17g w_fps=%.17g "
                 "r_rps=%.17g\n", prefix, static_cast<long long>(s.tick()), s.pos_ned_ft()[0], s.pos_ned_ft()[1],
                 -s.pos_ned_ft()[2], s.vel_body_fps()[0], s.vel_body_fps()[1], s.vel_body_fps()[2],
                 s.rate_body_rps()[2]);
}

/* Every CraftState read, one row each (the columns named like trajectory.csv's). */
struct StatesCsv {
    FILE *f = nullptr;
    bool open(const std::string &path)
    {
        if (path.empty())
            return true;
        f = std::fopen(path.c_str(), "w");
        if (f)
            std::fprintf(f, "tick,north_ft,east_ft,alt_ft,u_fps,v_fps,w_fps,p_rps,q_rps,r_rps\n");
        return f != nullptr;
    }
    void row(const lcac::fom::CraftState &s)
    {
        if (!f)
            return;
        const auto &p = s.pos_ned_ft(), &v = s.vel_body_fps(), &w = s.rate_body_rps();
        std::fprintf(f, "%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                     static_cast<long long>(s.tick()), p[0], p[1], -p[2], v[0], v[1], v[2], w[0], w[1], w[2]);
    }
    ~StatesCsv()
    {
        if (f)
            std::fclose(f);
    }
};

struct Run {
    long long controls_written = 0, states_received = 0, other_craft = 0;
    long long newest_tick = -1;
    lcac::fom::CraftState last;
    std::string why_ended;
};

/* The states that came within timeout_s, recorded: how many. */
size_t take_states(const PilotOptions &o, FederationLink &link, StatesCsv &csv, Run &run,
                   double timeout_s, std::chrono::steady_clock::time_point t0)
{
    std::vector<lcac::fom::CraftState> got;
    link.take_states(timeout_s, got);
    for (const auto &s : got) {
        if (s.craft_id() != o.craft_id) {
            run.other_craft++;
            continue;
        }
        run.states_received++;
        if (o.verbose)
            std::fprintf(stderr, "lcac-fastdds-pilot: %.6f s: state(%lld) read\n", seconds_since(t0),
                         static_cast<long long>(s.tick()));
        csv.row(s);
        if (s.tick() > run.newest_tick) { // a tick seen twice (two owners) counts once
            run.newest_tick = s.tick();
            run.last = s;
        }
    }
    return got.size();
}

/* The run is over by its writer's going: the states still on their way.
 * The writer's resignation comes on another topic than its last states,
 * and DDS orders samples within a topic only, so the pilot takes what
 * still comes, until a tenth of a second brings nothing (at most 2 s). */
void drain_states(const PilotOptions &o, FederationLink &link, StatesCsv &csv, Run &run,
                  std::chrono::steady_clock::time_point t0)
{
    for (int k = 0; k < 20 && take_states(o, link, csv, run, 0.1, t0) > 0; k++) {
    }
}

/* The schedule loop; returns the exit status. */
int fly(const PilotOptions &o, FederationLink &link, StatesCsv &csv, Run &run)
{
    const auto t0 = std::chrono::steady_clock::now();
    double last_status_s = 0.0;
    long long next_T = 0; // the next frame to command
    link.write_status(status_of(o, lcac::fom::RUNNING, -1));
    for (;;) {
        // controls(T) once state(T-5) is here (T = 0 at once)
        while ((o.last_tick < 0 || next_T <= o.last_tick) && run.newest_tick >= next_T - 5) {
            if (!link.write_controls(controls_at(o, next_T))) {
                std::fprintf(stderr, "lcac-fastdds-pilot: writing lcac_PilotControls tick %lld failed\n", next_T);
                return 1;
            }
            if (o.verbose)
                std::fprintf(stderr, "lcac-fastdds-pilot: %.6f s: controls(%lld) written\n", seconds_since(t0),
                             next_T);
            run.controls_written++;
            next_T += 5;
        }
        if (o.last_tick >= 0 && next_T > o.last_tick) {
            run.why_ended = "--last-tick reached";
            return 0;
        }
        if (g_stop) {
            run.why_ended = "signal";
            return 0;
        }
        if (link.stop_commanded()) {
            run.why_ended = "STOP command";
            return 0;
        }
        if (link.role_resigned("motion")) {
            run.why_ended = "motion resigned (run over)";
            drain_states(o, link, csv, run, t0);
            return 0;
        }
        int ever = 0;
        if (link.state_writers_matched(&ever) == 0 && ever > 0 && run.states_received > 0) {
            run.why_ended = "the craft state's writer left (run over)";
            drain_states(o, link, csv, run, t0);
            return 0;
        }
        const double t = seconds_since(t0);
        if (t > o.timeout_s) {
            std::fprintf(stderr,
                         "lcac-fastdds-pilot: timed out after %.1f s waiting for lcac_CraftState tick %lld of craft %d "
                         "(domain %d, partition '%s'; %d state writer(s) matched, %d controls reader(s))\n",
                         o.timeout_s, next_T - 5, o.craft_id, o.domain, o.exercise.c_str(),
                         link.state_writers_matched(nullptr), link.controls_readers_matched());
            return 1;
        }
        if (t - last_status_s >= 1.0) { // heartbeat, as the federate runtime does
            link.write_status(status_of(o, lcac::fom::RUNNING, next_T - 5));
            last_status_s = t;
        }
        take_states(o, link, csv, run, 0.05, t0);
    }
}

} // namespace

int main(int argc, char **argv)
{
    PilotOptions o;
    std::string err;
    const int pr = lcac_interop::parse_pilot_options(argc, argv, o, err);
    if (pr == 1)
        return 0;
    if (pr < 0) {
        std::fprintf(stderr, "lcac-fastdds-pilot: %s\n", err.c_str());
        return 2;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);

    StatesCsv csv;
    if (!csv.open(o.states_csv)) {
        std::fprintf(stderr, "lcac-fastdds-pilot: cannot write %s\n", o.states_csv.c_str());
        return 2;
    }
    FederationLink link;
    if (!link.join(o.domain, o.exercise, o.participant_id, o.cyclone_peers, err)) {
        std::fprintf(stderr, "lcac-fastdds-pilot: %s\n", err.c_str());
        return 1;
    }
    std::fprintf(stderr, "lcac-fastdds-pilot: joined domain %d, partition '%s', craft %d, fom_hash 0x%016" PRIx64 "\n",
                 o.domain, o.exercise.c_str(), o.craft_id, lcac_interop::fom_hash());
    Run run;
    const int rc = fly(o, link, csv, run);
    link.write_status(status_of(o, lcac::fom::RESIGNED, run.newest_tick));
    link.flush(1.0);
    std::printf("controls_written %lld\nstates_received %lld\nother_craft %lld\n", run.controls_written,
                run.states_received, run.other_craft);
    if (run.states_received > 0)
        print_state(stdout, "last_state ", run.last);
    if (rc == 0)
        std::fprintf(stderr, "lcac-fastdds-pilot: done (%s)\n", run.why_ended.c_str());
    return rc;
}
