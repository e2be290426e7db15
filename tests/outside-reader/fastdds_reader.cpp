// A Fast DDS reader of every yardmesh topic, written against docs/protocol.md and the types
// fastddsgen generates from idl/yard.idl, nothing else. It prints one line per sample it
// decodes (the same format as cyclonedds_reader.c) until it has seen the final Tick and one
// quiet second after it, or until its time is up.
//
//   fastdds-reader DOMAIN SECONDS
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "yardPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

namespace {

void print(const yard::RunConfig& s) {
  std::printf("RunConfig run=%" PRIu64 " yard=%s hash=%" PRIu64 " seed=%" PRIu64 " policy=%u demand=%" PRIu32
              " window=%" PRId32 " capacity=%" PRIu32 " paced=%d\n",
              s.run_id(), s.yard_name().c_str(), s.yard_hash(), s.seed(), unsigned{s.policy()}, s.demand(),
              s.window_ticks(), s.vehicle_capacity(), int{s.paced()});
}

void print(const yard::Tick& s) {
  std::printf("Tick run=%" PRIu64 " n=%" PRId32 " arrivals=%" PRIu32 " completions=%" PRIu32 " failures=%" PRIu32
              " expected=%" PRIu32 " final=%d stale=%zu stale_stations=%zu\n",
              s.run_id(), s.number(), s.arrivals(), s.completions(), s.failures(), s.vehicles_expected(),
              int{s.final_tick()}, s.stale().size(), s.stale_stations().size());
}

void print(const yard::Arrival& s) {
  std::printf("Arrival run=%" PRIu64 " v=%" PRIu32 " t=%" PRId32 " charge=%" PRId32 " trust=%" PRId32 "\n", s.run_id(),
              s.vehicle(), s.tick_number(), s.charge_need(), s.trust_micro());
}

void print(const yard::TaskCompletion& s) {
  std::printf("TaskCompletion run=%" PRIu64 " v=%" PRIu32 " station=%u t=%" PRId32 "\n", s.run_id(), s.vehicle(),
              unsigned{s.station()}, s.tick_number());
}

void print(const yard::InspectionFailure& s) {
  std::printf("InspectionFailure run=%" PRIu64 " v=%" PRIu32 " station=%u t=%" PRId32 "\n", s.run_id(), s.vehicle(),
              unsigned{s.station()}, s.tick_number());
}

void print(const yard::VehicleState& s) {
  std::printf("VehicleState run=%" PRIu64 " v=%" PRIu32 " t=%" PRId32
              " cell=%d,%d status=%u station=%u bay=%d remaining=%u completed=%u charge=%" PRId32
              " assignment=%u path=%zu",
              s.run_id(), s.vehicle(), s.tick_number(), s.position().x(), s.position().y(), unsigned{s.status()},
              unsigned{s.station()}, s.bay(), unsigned{s.remaining()}, unsigned{s.completed()}, s.charge_remaining(),
              unsigned{s.assignment()}, s.path().size());
  for (std::size_t i = 0; i < s.path().size(); ++i)
    std::printf("%s%d,%d", i ? ";" : ":", s.path()[i].x(), s.path()[i].y());
  std::printf(" priority=%" PRId64 " plan=%" PRIu64 "\n", s.priority_micro(), s.plan_hash());
}

void print(const yard::ParticipantStatus& s) {
  std::printf("ParticipantStatus run=%" PRIu64 " name=%s role=%u first=%" PRIu32 " last=%" PRIu32 " t=%" PRId32 "\n",
              s.run_id(), s.name().c_str(), unsigned{s.role()}, s.first_vehicle(), s.last_vehicle(), s.tick_number());
}

// A batch prints as its states, one line each, then its report.
void print(const yard::VehicleStates& batch) {
  for (const auto& s : batch.states()) print(s);
  for (const auto& r : batch.report()) print(r);
}

void print_occupants(const std::vector<yard::Occupant>& occupants) {
  for (std::size_t i = 0; i < occupants.size(); ++i)
    std::printf("%s%" PRIu32 "@%d", i ? ";" : "", occupants[i].vehicle(), occupants[i].bay());
}

void print(const yard::StationStatus& s) {
  std::printf("StationStatus run=%" PRIu64 " s=%u t=%" PRId32 " capacity=%u occupants=", s.run_id(),
              unsigned{s.station()}, s.tick_number(), unsigned{s.capacity()});
  print_occupants(s.occupants());
  std::printf(" admitted=");
  print_occupants(s.admitted());
  std::printf("\n");
}

void print(const yard::StationStatuses& batch) {
  for (const auto& s : batch.statuses()) print(s);
  for (const auto& r : batch.report()) print(r);
}

// One topic: its reader, and a function that takes and prints what it holds.
struct Topic {
  std::string name;
  long count = 0;
  std::function<std::size_t()> take;  // samples printed
};

template <class Type, class PubSubType>
Topic open(fdds::DomainParticipant& participant, fdds::Subscriber& subscriber, const std::string& name,
           bool transient_local, std::function<void(const Type&)> seen = {}) {
  fdds::TypeSupport type(new PubSubType());
  type.register_type(&participant);
  fdds::Topic* topic = participant.create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos qos = fdds::DATAREADER_QOS_DEFAULT;
  qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = transient_local ? fdds::TRANSIENT_LOCAL_DURABILITY_QOS : fdds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  // Fast DDS keeps 10 instances per reader by default and drops every further key; 0 lifts a
  // limit.
  qos.resource_limits().max_instances = 0;
  qos.resource_limits().max_samples_per_instance = 0;
  qos.resource_limits().max_samples = 0;
  fdds::DataReader* reader = topic ? subscriber.create_datareader(topic, qos) : nullptr;
  if (reader == nullptr) {
    std::fprintf(stderr, "fastdds-reader: cannot read %s\n", name.c_str());
    std::exit(1);
  }
  Topic t;
  t.name = name;
  t.take = [reader, seen]() {
    std::size_t printed = 0;
    Type sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      print(sample);
      if (seen) seen(sample);
      ++printed;
    }
    return printed;
  };
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fastdds-reader DOMAIN SECONDS\n");
    return 2;
  }
  const auto domain = static_cast<fdds::DomainId_t>(std::strtoul(argv[1], nullptr, 10));
  const auto deadline = Clock::now() + std::chrono::seconds(std::strtol(argv[2], nullptr, 10));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* participant = factory->create_participant(domain, fdds::PARTICIPANT_QOS_DEFAULT);
  if (participant == nullptr) {
    std::fprintf(stderr, "fastdds-reader: cannot create a participant\n");
    return 1;
  }
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  Clock::time_point quiet_until{};  // set once the final Tick is seen
  std::vector<Topic> topics;
  topics.push_back(open<yard::RunConfig, yard::RunConfigPubSubType>(*participant, *subscriber, "RunConfig", true));
  topics.push_back(
      open<yard::Tick, yard::TickPubSubType>(*participant, *subscriber, "Tick", false, [&](const yard::Tick& tick) {
        if (tick.final_tick()) quiet_until = Clock::now() + std::chrono::seconds(1);
      }));
  topics.push_back(open<yard::Arrival, yard::ArrivalPubSubType>(*participant, *subscriber, "Arrival", false));
  topics.push_back(
      open<yard::TaskCompletion, yard::TaskCompletionPubSubType>(*participant, *subscriber, "TaskCompletion", false));
  topics.push_back(open<yard::InspectionFailure, yard::InspectionFailurePubSubType>(*participant, *subscriber,
                                                                                    "InspectionFailure", false));
  topics.push_back(
      open<yard::VehicleStates, yard::VehicleStatesPubSubType>(*participant, *subscriber, "VehicleStates", true));
  topics.push_back(
      open<yard::StationStatuses, yard::StationStatusesPubSubType>(*participant, *subscriber, "StationStatuses", true));
  topics.push_back(open<yard::ParticipantStatus, yard::ParticipantStatusPubSubType>(*participant, *subscriber,
                                                                                    "ParticipantStatus", true));
  std::fprintf(stderr, "fastdds-reader: reading domain %u\n", unsigned{domain});

  bool finished = false;
  for (;;) {
    const auto now = Clock::now();
    if (now > deadline) {
      std::fprintf(stderr, "fastdds-reader: no final tick before the time was up\n");
      break;
    }
    if (quiet_until != Clock::time_point{} && now > quiet_until) {
      finished = true;
      break;
    }
    std::size_t printed = 0;
    for (auto& topic : topics) {
      const std::size_t n = topic.take();
      topic.count += static_cast<long>(n);
      printed += n;
    }
    if (printed == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  for (const auto& topic : topics) std::fprintf(stderr, "fastdds-reader: %s %ld\n", topic.name.c_str(), topic.count);
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  return finished ? 0 : 1;
}
