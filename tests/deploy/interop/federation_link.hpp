/*
 * federation_link.hpp - one Fast DDS participant joined to the LCAC
 * federation execution: the topics a pilot reads and writes.
 *
 * Types are registered under the names Fast DDS-Gen gives them from
 * idl/lcac.idl ("lcac::fom::CraftState", the IDL's scoped names, which is
 * also what Cyclone registers), topics under the federation's names
 * (federates/runtime/fom.h: "lcac_CraftState", ...), and the publisher and
 * subscriber are in the exercise's partition.
 *
 *   reads   lcac_CraftState     (lcac::forces_owned reader: exclusive)
 *           lcac_FederationControl (lcac::control: for STOP)
 *           lcac_FederateStatus (lcac::status: who has resigned)
 *   writes  lcac_PilotControls  (lcac::state_30hz)
 *           lcac_FederateStatus (lcac::status: role "pilot", the FOM hash)
 */
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

#include "lcac.h"

namespace lcac_interop {

class FederationLink {
public:
    FederationLink() = default;
    ~FederationLink();
    FederationLink(const FederationLink &) = delete;
    FederationLink &operator=(const FederationLink &) = delete;

    /* Creates everything; false with the failing step in err. */
    bool join(int domain, const std::string &exercise, int participant_id, int cyclone_peers,
              std::string &err);

    /* Waits up to timeout_s for a CraftState, then takes every one held. */
    void take_states(double timeout_s, std::vector<lcac::fom::CraftState> &out);
    /* True once a STOP command has been read. */
    bool stop_commanded();
    /* True once a federate of this role has published RESIGNED or REFUSED:
     * for "motion", the run is over.  (Reading the status is quicker than
     * waiting for the state writer to be unmatched: Fast DDS may only see
     * that when the Cyclone participant's lease expires.) */
    bool role_resigned(const std::string &role);
    /* CraftState writers matched now, and the most ever matched. */
    int state_writers_matched(int *ever);
    /* PilotControls readers matched now. */
    int controls_readers_matched();

    bool write_controls(const lcac::fom::PilotControls &c);
    bool write_status(const lcac::fom::FederateStatus &s);
    /* Waits up to timeout_s for the readers to acknowledge what was written. */
    void flush(double timeout_s);

private:
    eprosima::fastdds::dds::DomainParticipant *participant_ = nullptr;
    eprosima::fastdds::dds::DataReader *state_reader_ = nullptr;
    eprosima::fastdds::dds::DataReader *control_reader_ = nullptr;
    eprosima::fastdds::dds::DataReader *status_reader_ = nullptr;
    std::vector<std::string> resigned_roles_;
    eprosima::fastdds::dds::DataWriter *controls_writer_ = nullptr;
    eprosima::fastdds::dds::DataWriter *status_writer_ = nullptr;
    int state_writers_ever_ = 0;
};

} // namespace lcac_interop
