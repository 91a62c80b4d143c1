/*
 * federation_link.cpp - the Fast DDS entities of lcac-fastdds-pilot
 * (federation_link.hpp).  Every return code is checked; a failure names
 * the entity and topic.
 */
#include "federation_link.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "fastdds_qos.hpp"
#include "lcacPubSubTypes.h"

namespace lcac_interop {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

/* The federation's topic names (federates/runtime/fom.h). */
const char *const kStateTopic = "lcac_CraftState";
const char *const kControlsTopic = "lcac_PilotControls";
const char *const kStatusTopic = "lcac_FederateStatus";
const char *const kControlTopic = "lcac_FederationControl";

Duration_t duration(double s)
{
    const double whole = static_cast<double>(static_cast<int32_t>(s));
    return Duration_t(static_cast<int32_t>(s), static_cast<uint32_t>((s - whole) * 1e9));
}

/* Registers the type under its generated name and creates the topic. */
dds::Topic *make_topic(dds::DomainParticipant *p, dds::TypeSupport type, const char *name, std::string &err)
{
    if (type.register_type(p) != ReturnCode_t::RETCODE_OK) {
        err = "registering type " + type.get_type_name();
        return nullptr;
    }
    dds::Topic *t = p->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (!t)
        err = std::string("creating topic ") + name + " (" + type.get_type_name() + ")";
    return t;
}

} // namespace

bool FederationLink::join(int domain, const std::string &exercise, int participant_id, int cyclone_peers,
                          std::string &err)
{
    auto *factory = dds::DomainParticipantFactory::get_instance();
    participant_ =
        factory->create_participant(domain, loopback_participant_qos(domain, participant_id, cyclone_peers));
    if (!participant_) {
        err = "creating the participant in domain " + std::to_string(domain) + " with participant id " +
              std::to_string(participant_id) + " (its ports in use? try another --participant-id)";
        return false;
    }
    using dds::TypeSupport;
    dds::Topic *state_t = make_topic(participant_, TypeSupport(new lcac::fom::CraftStatePubSubType()),
                                     kStateTopic, err);
    dds::Topic *controls_t = make_topic(participant_, TypeSupport(new lcac::fom::PilotControlsPubSubType()),
                                        kControlsTopic, err);
    dds::Topic *status_t = make_topic(participant_, TypeSupport(new lcac::fom::FederateStatusPubSubType()),
                                      kStatusTopic, err);
    dds::Topic *control_t = make_topic(participant_, TypeSupport(new lcac::fom::FederationControlPubSubType()),
                                       kControlTopic, err);
    if (!state_t || !controls_t || !status_t || !control_t)
        return false;

    // The exercise is the partition: without it we would match nothing.
    dds::PublisherQos pq = dds::PUBLISHER_QOS_DEFAULT;
    pq.partition().push_back(exercise.c_str());
    dds::SubscriberQos sq = dds::SUBSCRIBER_QOS_DEFAULT;
    sq.partition().push_back(exercise.c_str());
    dds::Publisher *pub = participant_->create_publisher(pq);
    dds::Subscriber *sub = participant_->create_subscriber(sq);
    if (!pub || !sub) {
        err = "creating the publisher or subscriber of partition '" + exercise + "'";
        return false;
    }
    state_reader_ = sub->create_datareader(state_t, forces_owned_reader_qos());
    control_reader_ = sub->create_datareader(control_t, control_reader_qos());
    status_reader_ = sub->create_datareader(status_t, status_reader_qos());
    controls_writer_ = pub->create_datawriter(controls_t, state_30hz_writer_qos());
    status_writer_ = pub->create_datawriter(status_t, status_writer_qos());
    if (!state_reader_ || !control_reader_ || !status_reader_ || !controls_writer_ || !status_writer_) {
        err = std::string("creating a reader or writer (") +
              (!state_reader_ ? kStateTopic : !control_reader_ ? kControlTopic
               : !controls_writer_ ? kControlsTopic : kStatusTopic) + ")";
        return false;
    }
    return true;
}

FederationLink::~FederationLink()
{
    if (participant_) {
        participant_->delete_contained_entities();
        dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    }
}

void FederationLink::take_states(double timeout_s, std::vector<lcac::fom::CraftState> &out)
{
    state_reader_->wait_for_unread_message(duration(timeout_s));
    lcac::fom::CraftState s;
    dds::SampleInfo info;
    while (state_reader_->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data)
            out.push_back(s);
}

bool FederationLink::stop_commanded()
{
    lcac::fom::FederationControl c;
    dds::SampleInfo info;
    bool stop = false;
    while (control_reader_->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data && c.command() == lcac::fom::STOP)
            stop = true;
    return stop;
}

bool FederationLink::role_resigned(const std::string &role)
{
    lcac::fom::FederateStatus st;
    dds::SampleInfo info;
    while (status_reader_->take_next_sample(&st, &info) == ReturnCode_t::RETCODE_OK)
        if (info.valid_data && (st.state() == lcac::fom::RESIGNED || st.state() == lcac::fom::REFUSED))
            resigned_roles_.push_back(st.role().to_string());
    for (const auto &r : resigned_roles_)
        if (r == role)
            return true;
    return false;
}

int FederationLink::state_writers_matched(int *ever)
{
    dds::SubscriptionMatchedStatus st;
    state_reader_->get_subscription_matched_status(st);
    if (st.current_count > state_writers_ever_)
        state_writers_ever_ = st.current_count;
    if (st.total_count > state_writers_ever_)
        state_writers_ever_ = st.total_count;
    if (ever)
        *ever = state_writers_ever_;
    return st.current_count;
}

int FederationLink::controls_readers_matched()
{
    dds::PublicationMatchedStatus st;
    controls_writer_->get_publication_matched_status(st);
    return st.current_count;
}

bool FederationLink::write_controls(const lcac::fom::PilotControls &c)
{
    return controls_writer_->write(const_cast<lcac::fom::PilotControls *>(&c));
}

bool FederationLink::write_status(const lcac::fom::FederateStatus &s)
{
    return status_writer_->write(const_cast<lcac::fom::FederateStatus *>(&s));
}

void FederationLink::flush(double timeout_s)
{
    controls_writer_->wait_for_acknowledgments(duration(timeout_s));
    status_writer_->wait_for_acknowledgments(duration(timeout_s));
}

} // namespace lcac_interop
