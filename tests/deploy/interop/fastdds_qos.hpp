/*
 * fastdds_qos.hpp - the federation's QoS, transcribed for Fast DDS 2.9.
 *
 * qos/lcac_qos.xml is OMG DDS-XML, which Fast DDS 2.9 does not read (its
 * XML profiles have their own schema), so the policies a reader or writer
 * must match are set here in code, one function per profile and entity,
 * policy by policy as the file says.  What must agree with Cyclone's side
 * (request/offered): reliability, durability, deadline, liveliness,
 * ownership (exclusive for CraftState: lcac::forces_owned, readers too) and
 * destination order.  The partition is the exercise's, set on the
 * publisher and subscriber (the profiles never carry it).
 *
 * The participant is kept on loopback and off multicast: a Cyclone DDS
 * restricted to "lo" disables multicast, so neither side would hear the
 * other's default multicast SPDP.  We listen on 127.0.0.1 at the RTPS
 * well-known unicast ports of a fixed participant id, and send our SPDP to
 * the unicast discovery ports of Cyclone's participant indices 0..N-1 on
 * 127.0.0.1 (Cyclone picks indices from 0 when multicast is off); each
 * Cyclone participant that hears us answers to the locators we announce.
 * UDPv4 only: Fast DDS's shared-memory transport and data sharing only
 * work between Fast DDS participants.
 */
#pragma once

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace lcac_interop {

/* RTPS 2.x well-known ports (PB 7400, DG 250, PG 2, d0 0, d1 10, d3 11). */
unsigned rtps_spdp_unicast_port(int domain, int participant_id);
unsigned rtps_user_unicast_port(int domain, int participant_id);

/* A participant on 127.0.0.1 only, unicast discovery to Cyclone's indices
 * 0..cyclone_peers-1, fixed participant id. */
eprosima::fastdds::dds::DomainParticipantQos loopback_participant_qos(int domain, int participant_id,
                                                                      int cyclone_peers);

/* lcac::forces_owned, reader part (CraftState): exclusive ownership. */
eprosima::fastdds::dds::DataReaderQos forces_owned_reader_qos();
/* lcac::state_30hz, writer part (PilotControls). */
eprosima::fastdds::dds::DataWriterQos state_30hz_writer_qos();
/* lcac::status, writer part (FederateStatus). */
eprosima::fastdds::dds::DataWriterQos status_writer_qos();
/* lcac::status, reader part (FederateStatus). */
eprosima::fastdds::dds::DataReaderQos status_reader_qos();
/* lcac::control, reader part (FederationControl). */
eprosima::fastdds::dds::DataReaderQos control_reader_qos();

} // namespace lcac_interop
