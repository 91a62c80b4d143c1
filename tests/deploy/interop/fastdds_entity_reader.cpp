/*
 * lcac-fastdds-entity-reader - a generic DDS reader of the entity view,
 * built with another vendor's DDS (eProsima Fast DDS 2.9, types from Fast
 * DDS-Gen on idl/lcac.idl alone).
 *
 *   lcac-fastdds-entity-reader --domain N --exercise NAME [--craft-count K]
 *       [--min-samples M] [--timeout S] [--participant-id ID]
 *       [--cyclone-peers P] [--out FILE.csv]
 *
 * Its DataReader on lcac_EntityState takes Fast DDS's default DataReader
 * QoS with two changes only, reliability RELIABLE and durability
 * TRANSIENT_LOCAL: what a generic tool asks for.  No ownership, deadline,
 * liveliness, history or data-sharing setting of ours: if the writer's
 * QoS refused such a reader, this program would see REQUESTED_INCOMPATIBLE_QOS.
 * The exercise is the subscriber's partition (a subscriber's QoS, not the
 * reader's); the participant is the loopback one of fastdds_qos.hpp.
 *
 * It prints the matched and incompatible-QoS counts, writes every sample
 * as a CSV row (entity_check.c's columns, the Cyclone reader's too) and
 * ends when each of craft 1..K has M samples, or at the timeout.  Exit 0
 * when it matched, saw no incompatible QoS and got them all; 1 otherwise;
 * 2 for a bad command line.
 */
#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "fastdds_qos.hpp"
#include "lcacPubSubTypes.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;
using eprosima::fastrtps::types::ReturnCode_t;

struct Options {
    int domain = -1;
    std::string exercise;
    int craft_count = 1;
    int min_samples = 30;
    double timeout_s = 30.0;
    int participant_id = 30; // above the federation's Cyclone indices
    int cyclone_peers = 30;
    std::string out = "-";
};

bool parse(int argc, char **argv, Options &o)
{
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i];
        const char *v = argv[i + 1];
        if (k == "--domain") o.domain = std::atoi(v);
        else if (k == "--exercise") o.exercise = v;
        else if (k == "--craft-count") o.craft_count = std::atoi(v);
        else if (k == "--min-samples") o.min_samples = std::atoi(v);
        else if (k == "--timeout") o.timeout_s = std::atof(v);
        else if (k == "--participant-id") o.participant_id = std::atoi(v);
        else if (k == "--cyclone-peers") o.cyclone_peers = std::atoi(v);
        else if (k == "--out") o.out = v;
        else return false;
    }
    return argc % 2 == 1 && o.domain >= 0 && o.domain <= 232 && !o.exercise.empty() &&
           o.craft_count >= 1 && o.min_samples >= 1 && o.timeout_s > 0.0;
}

/* The CSV row of one sample, the columns of tests/federation/entity_check.c. */
void print_row(FILE *f, const lcac::fom::EntityState &e)
{
    std::fprintf(f, "%d,%lld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d,%d,%d,%d,%d,%d,"
                    "%d.%d.%d.%d.%d.%d.%d,%d,%s\n",
                 e.craft_id(), static_cast<long long>(e.tick()), e.time_s(), e.position_ecef_m()[0],
                 e.position_ecef_m()[1], e.position_ecef_m()[2], e.latitude_deg(), e.longitude_deg(),
                 e.height_m(), e.orientation_ned_rad()[0], e.on_cushion() ? 1 : 0, e.appearance(),
                 e.site_id(), e.application_id(), e.entity_number(), e.force_id(), e.entity_kind(),
                 e.entity_domain(), e.entity_country(), e.entity_category(), e.entity_subcategory(),
                 e.entity_specific(), e.entity_extra(), e.dead_reckoning_algorithm(),
                 e.marking().to_string().c_str());
}

struct Tally {
    std::map<int, int> samples;         // per craft
    std::map<int, long long> first_tick; // the first sample's: the one kept for a late reader
    bool all(const Options &o) const
    {
        for (int c = 1; c <= o.craft_count; c++) {
            auto it = samples.find(c);
            if (it == samples.end() || it->second < o.min_samples)
                return false;
        }
        return true;
    }
};

/* Take what the reader holds into the CSV and the tally. */
void take_all(dds::DataReader *reader, FILE *out, Tally &t)
{
    lcac::fom::EntityState e;
    dds::SampleInfo info;
    while (reader->take_next_sample(&e, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data)
            continue;
        print_row(out, e);
        if (t.samples[e.craft_id()]++ == 0)
            t.first_tick[e.craft_id()] = e.tick();
    }
}

/* The reader with the default QoS but reliability and durability. */
dds::DataReader *generic_reader(dds::Subscriber *sub, dds::Topic *topic)
{
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
    q.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    return sub->create_datareader(topic, q);
}

/* Read until the tally is complete or the timeout; the verdict. */
int read_view(dds::DataReader *reader, const Options &o, FILE *out)
{
    Tally t;
    const auto t0 = std::chrono::steady_clock::now();
    int matched_ever = 0;
    dds::RequestedIncompatibleQosStatus incompatible;
    while (!t.all(o) &&
           std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < o.timeout_s) {
        reader->wait_for_unread_message(Duration_t(0, 100000000u));
        take_all(reader, out, t);
        dds::SubscriptionMatchedStatus m;
        reader->get_subscription_matched_status(m);
        matched_ever = m.total_count > matched_ever ? m.total_count : matched_ever;
    }
    reader->get_requested_incompatible_qos_status(incompatible);
    std::printf("matched %d writer(s); requested incompatible QoS %d (last policy id %u)\n",
                matched_ever, incompatible.total_count, static_cast<unsigned>(incompatible.last_policy_id));
    for (const auto &c : t.samples)
        std::printf("craft %d: %d samples, the first at tick %lld\n", c.first, c.second,
                    t.first_tick[c.first]);
    return matched_ever > 0 && incompatible.total_count == 0 && t.all(o) ? 0 : 1;
}

int run(int argc, char **argv)
{
    Options o;
    if (!parse(argc, argv, o)) {
        std::fprintf(stderr, "usage: %s --domain N --exercise NAME [--craft-count K] [--min-samples M] "
                             "[--timeout S] [--participant-id ID] [--cyclone-peers P] [--out FILE]\n", argv[0]);
        return 2;
    }
    FILE *out = o.out == "-" ? stdout : std::fopen(o.out.c_str(), "w");
    if (!out) {
        std::perror(o.out.c_str());
        return 2;
    }
    auto *factory = dds::DomainParticipantFactory::get_instance();
    dds::DomainParticipant *p = factory->create_participant(
        o.domain, lcac_interop::loopback_participant_qos(o.domain, o.participant_id, o.cyclone_peers));
    dds::TypeSupport type(new lcac::fom::EntityStatePubSubType());
    dds::Topic *topic = nullptr;
    dds::Subscriber *sub = nullptr;
    if (p && type.register_type(p) == ReturnCode_t::RETCODE_OK) {
        topic = p->create_topic("lcac_EntityState", type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
        dds::SubscriberQos sq = dds::SUBSCRIBER_QOS_DEFAULT;
        sq.partition().push_back(o.exercise.c_str()); // the exercise is the partition
        sub = topic ? p->create_subscriber(sq) : nullptr;
    }
    dds::DataReader *reader = sub ? generic_reader(sub, topic) : nullptr;
    const int rc = reader ? read_view(reader, o, out) : 1;
    if (!reader)
        std::fprintf(stderr, "%s: could not create the participant, topic or reader\n", argv[0]);
    if (out != stdout)
        std::fclose(out);
    if (p) {
        p->delete_contained_entities();
        factory->delete_participant(p);
    }
    return rc;
}

} // namespace

int main(int argc, char **argv)
{
    return run(argc, argv);
}
