/*
 * fastdds_qos.cpp - qos/lcac_qos.xml's profiles in Fast DDS 2.9 code, and
 * the loopback participant (fastdds_qos.hpp says why).
 */
#include "fastdds_qos.hpp"

#include <memory>

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

namespace lcac_interop {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

const Duration_t k100ms(0, 100000000u);

Locator_t loopback(unsigned port)
{
    Locator_t l; // LOCATOR_KIND_UDPv4 by default
    IPLocator::setIPv4(l, 127, 0, 0, 1);
    l.port = port;
    return l;
}

/* The part every one of our profiles shares: reliable, max blocking time,
 * transient local, automatic liveliness.  Fast DDS refuses a writer whose
 * lease is not longer than its liveliness announcement period (default
 * 3 s), so that is set to a third of the lease, as Cyclone's automatic
 * liveliness asserts well within the lease too. */
template <typename Q> void reliable(Q &q, const Duration_t &max_blocking, const Duration_t &lease)
{
    q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    q.reliability().max_blocking_time = max_blocking;
    q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    q.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
    q.liveliness().lease_duration = lease;
    const double third = (lease.seconds + lease.nanosec * 1e-9) / 3.0;
    q.liveliness().announcement_period =
        Duration_t(static_cast<int32_t>(third), static_cast<uint32_t>((third - static_cast<int32_t>(third)) * 1e9));
}

/* durability_service of the profiles: keep-last DEPTH (or keep-all). */
void durability_service(dds::DataWriterQos &q, dds::HistoryQosPolicyKind kind, int depth)
{
    q.durability_service().service_cleanup_delay = Duration_t(0, 0);
    q.durability_service().history_kind = kind;
    q.durability_service().history_depth = depth;
}

/* XCDR1 pinned (idl/README.md, "Data representation XCDR1"): Fast DDS's
 * default is the same, but naming it keeps a changed default from
 * silently moving the bytes. */
void xcdr1(dds::DataWriterQos &q)
{
    q.representation().m_value.clear();
    q.representation().m_value.push_back(dds::XCDR_DATA_REPRESENTATION);
}

} // namespace

unsigned rtps_spdp_unicast_port(int domain, int participant_id)
{
    return 7400u + 250u * static_cast<unsigned>(domain) + 10u + 2u * static_cast<unsigned>(participant_id);
}

unsigned rtps_user_unicast_port(int domain, int participant_id)
{
    return 7400u + 250u * static_cast<unsigned>(domain) + 11u + 2u * static_cast<unsigned>(participant_id);
}

dds::DomainParticipantQos loopback_participant_qos(int domain, int participant_id, int cyclone_peers)
{
    dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
    q.name("lcac-fastdds-pilot");
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.push_back("127.0.0.1");
    q.transport().use_builtin_transports = false; // no shared memory: Cyclone cannot use it
    q.transport().user_transports.push_back(udp);

    auto &wp = q.wire_protocol();
    wp.participant_id = participant_id;
    // A metatraffic unicast list of our own means no multicast locators.
    wp.builtin.metatrafficUnicastLocatorList.push_back(loopback(rtps_spdp_unicast_port(domain, participant_id)));
    wp.default_unicast_locator_list.push_back(loopback(rtps_user_unicast_port(domain, participant_id)));
    for (int i = 0; i < cyclone_peers; i++)
        if (i != participant_id)
            wp.builtin.initialPeersList.push_back(loopback(rtps_spdp_unicast_port(domain, i)));
    // Announce often: a federation started after us is found within 0.2 s,
    // not at the default 3 s period.
    wp.builtin.discovery_config.leaseDuration_announcementperiod = Duration_t(0, 200000000u);
    wp.builtin.discovery_config.leaseDuration = Duration_t(10, 0);
    return q;
}

dds::DataReaderQos forces_owned_reader_qos()
{
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    reliable(q, k100ms, Duration_t(1, 0));
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 64;
    q.deadline().period = k100ms;
    q.destination_order().kind = dds::BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS;
    q.ownership().kind = dds::EXCLUSIVE_OWNERSHIP_QOS;
    q.data_sharing().off();
    return q;
}

dds::DataWriterQos state_30hz_writer_qos()
{
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    reliable(q, k100ms, Duration_t(1, 0));
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 64;
    durability_service(q, dds::KEEP_LAST_HISTORY_QOS, 64);
    q.deadline().period = k100ms;
    q.destination_order().kind = dds::BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS;
    q.ownership().kind = dds::SHARED_OWNERSHIP_QOS;
    q.data_sharing().off();
    xcdr1(q);
    return q;
}

dds::DataWriterQos status_writer_qos()
{
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    reliable(q, k100ms, Duration_t(0, 500000000u));
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 1;
    durability_service(q, dds::KEEP_LAST_HISTORY_QOS, 1);
    q.data_sharing().off();
    xcdr1(q);
    return q;
}

dds::DataReaderQos status_reader_qos()
{
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    reliable(q, k100ms, Duration_t(0, 500000000u));
    q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    q.history().depth = 1;
    q.data_sharing().off();
    return q;
}

dds::DataReaderQos control_reader_qos()
{
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    reliable(q, Duration_t(1, 0), Duration_t(1, 0));
    q.history().kind = dds::KEEP_ALL_HISTORY_QOS;
    q.destination_order().kind = dds::BY_RECEPTION_TIMESTAMP_DESTINATIONORDER_QOS;
    q.data_sharing().off();
    return q;
}

} // namespace lcac_interop
