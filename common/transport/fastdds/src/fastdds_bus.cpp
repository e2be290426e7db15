#include "yard/transport/fastdds_bus.hpp"

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "convert.hpp"
#include "drops_malformed.hpp"
#include "endpoint_qos.hpp"
#include "participant_setup.hpp"
#include "teardown.hpp"
#include "yard/transport/batching.hpp"
#include "yard/transport/bounds.hpp"
#include "yard/transport/qos.hpp"
#include "yard/transport/topics.hpp"
#include "yardPubSubTypes.h"

namespace yard::transport {
namespace {

namespace dds = eprosima::fastdds::dds;

/// How long closing a participant waits for its entities' deletion (FastBus::teardown_).
constexpr std::chrono::seconds kTeardownPatience{10};
// Each writer writes one instance (the batches' origin, the participant's name), so keep-last
// drops its oldest sample and a retired vehicle's batches leave its history after depth ticks.
static_assert(kStateQos.depth < kTicksAfterRetiring);

/// One topic with its writer and reader.
template <typename PubSubType>
struct Endpoint {
  const char* name = "";  ///< the topic name, for errors
  dds::Topic* topic = nullptr;
  dds::DataWriter* writer = nullptr;
  dds::DataReader* reader = nullptr;
  dds::DataReaderQos reader_qos;
  bool only_world_writes = false;  ///< its condition is in the world waitset too
};

class FastBus final : public Bus {
 public:
  explicit FastBus(const BusOptions& options)
      : domain_(options.domain_id),
        profile_(options.profile),
        role_(options.role),
        identity_(options.security.identity),
        outbox_(options.role) {
    fastdds_setup::log_to_stderr();
    auto* factory = dds::DomainParticipantFactory::get_instance();
    if (!profile_.empty()) fastdds_setup::load_profile(profile_);
    // Until load_profiles() runs, the default participant QoS is the built-in one whatever
    // XML was loaded: the profile's transports would be ignored, and shared memory would carry
    // every sample.
    if (factory->load_profiles() != ReturnCode_t::RETCODE_OK) throw TransportError("[fastdds] cannot load profiles");
    factory->get_default_participant_qos(participant_qos_);
    fastdds_setup::secure(participant_qos_, options.security);
    if (!identity_.empty()) participant_qos_.wire_protocol().prefix = fastdds_setup::candidate_prefix();
    join();
  }

  ~FastBus() override { close(); }

  /// Only secure discovery leaves participants unmatched (docs/vendor-issues.md). The new
  /// participant has the old one's candidate prefix, hence its GUID: it is the same sender to
  /// everyone, whose claims stand. Deleting the old one announces its end, so that the others
  /// forget it first.
  bool rejoin() override {
    if (identity_.empty()) return false;
    const auto guid = participant_->guid();
    close();
    join();
    if (participant_->guid() != guid) {
      throw TransportError("[fastdds] the participant that joined again has another GUID" + secured_as() +
                           ": the others would take it for an impostor");
    }
    return true;
  }

  bool renew_readers() override {
    readers_.clear();
    world_readers_.clear();
    inbox_.clear();
    reopen_reader(run_config_);
    reopen_reader(tick_);
    reopen_reader(arrival_);
    reopen_reader(completion_);
    reopen_reader(failure_);
    reopen_reader(vehicle_);
    reopen_reader(station_);
    reopen_reader(participant_status_);
    return true;
  }

  bool settle(std::chrono::milliseconds timeout) override {
    flush();
    return fastdds::await_acknowledgements(writers_, timeout);
  }

  void publish(const core::RunConfig& s) override {
    check_bounds(s);
    write(run_config_, fastdds::to_dds(s));
  }
  void publish(const core::TickMessage& s) override {
    check_bounds(s);
    write(tick_, fastdds::to_dds(s));
  }
  void publish(const core::Arrival& s) override { write(arrival_, fastdds::to_dds(s)); }
  void publish(const core::TaskCompletion& s) override { write(completion_, fastdds::to_dds(s)); }
  void publish(const core::InspectionFailure& s) override { write(failure_, fastdds::to_dds(s)); }
  void publish(const core::VehicleState& s) override {
    check_bounds(s);
    if (vehicle_.writer == nullptr) refuse(vehicle_);
    if (outbox_.hold(s)) flush_batch(vehicle_, outbox_.take_vehicle_batch());
  }
  void publish(const core::StationStatus& s) override {
    check_bounds(s);
    if (station_.writer == nullptr) refuse(station_);
    if (outbox_.hold(s)) flush_batch(station_, outbox_.take_station_batch());
  }
  /// The states published since the last flush leave as one batch sample a topic (or as
  /// many as kMaxBatchStates or kMaxBatchStations need): one datagram per reader, not one per
  /// vehicle or station and reader.
  void flush() override {
    flush_batch(vehicle_, outbox_.take_vehicle_batch());
    flush_batch(station_, outbox_.take_station_batch());
  }

  void receive(std::vector<Received<core::RunConfig>>& out) override { take_all<::yard::RunConfig>(run_config_, out); }
  void receive(std::vector<Received<core::TickMessage>>& out) override { take_all<::yard::Tick>(tick_, out); }
  void receive(std::vector<Received<core::Arrival>>& out) override { take_all<::yard::Arrival>(arrival_, out); }
  void receive(std::vector<Received<core::TaskCompletion>>& out) override {
    take_all<::yard::TaskCompletion>(completion_, out);
  }
  void receive(std::vector<Received<core::InspectionFailure>>& out) override {
    take_all<::yard::InspectionFailure>(failure_, out);
  }
  void receive(std::vector<Received<core::VehicleState>>& out) override {
    take_batches<::yard::VehicleStates>(vehicle_);
    inbox_.hand_over(out);
  }
  void receive(std::vector<Received<core::StationStatus>>& out) override {
    take_batches<::yard::StationStatuses>(station_);
    inbox_.hand_over(out);
  }
  /// The joins on the topic, then the reports of every batch taken so far (BatchInbox).
  void receive(std::vector<Received<core::ParticipantStatus>>& out) override {
    take_all<::yard::ParticipantStatus>(participant_status_, out);
    take_batches<::yard::VehicleStates>(vehicle_);
    take_batches<::yard::StationStatuses>(station_);
    inbox_.hand_over(out);
  }
  /// A decided tick's status ends the tick: it leaves at once, inside the batch of the
  /// states held back (Outbox). A join goes on its own topic.
  void publish(const core::ParticipantStatus& s) override {
    check_bounds(s);
    if (outbox_.hold(s)) {
      flush();
      return;
    }
    write(participant_status_, fastdds::to_dds(s));
  }
  void retire_vehicle(core::VehicleId /*vehicle*/) override {
    // Nothing to do: the vehicle is in none of this participant's batches from now on, and
    // the batches that hold it leave the writer's history as newer ones come. No instance is
    // ever unregistered: Fast DDS 2.9 cannot be trusted with it (docs/vendor-issues.md,
    // "Acknowledged unregistrations corrupt a writer's history").
  }

  bool wait(std::chrono::milliseconds timeout) override {
    flush();  // a participant sends what it holds back before it waits for anyone's answer
    if (!inbox_.empty()) return true;
    return wait_on(waitset_, readers_, timeout);
  }

  bool wait_for_world(std::chrono::milliseconds timeout) override {
    flush();
    return wait_on(world_waitset_, world_readers_, timeout);
  }

  [[nodiscard]] std::string transport() const override { return "fastdds"; }
  [[nodiscard]] std::size_t matched_readers() const override {
    return least_over(writers_, [](dds::DataWriter* w) -> std::int64_t {
      dds::PublicationMatchedStatus status;
      return w->get_publication_matched_status(status) != ReturnCode_t::RETCODE_OK ? -1 : status.current_count;
    });
  }
  [[nodiscard]] std::size_t matched_writers() const override {
    return least_over(readers_, [](dds::DataReader* r) -> std::int64_t {
      dds::SubscriptionMatchedStatus status;
      return r->get_subscription_matched_status(status) != ReturnCode_t::RETCODE_OK ? -1 : status.current_count;
    });
  }
  [[nodiscard]] std::uint64_t undecodable_samples() const override {
    return undecodable_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::string describe() const override {
    return "fastdds domain " + std::to_string(domain_) + ", profile " +
           (profile_.empty() ? std::string("(defaults)") : profile_) + "; state topics " +
           transport::describe(kStateQos) + "; RunConfig " + transport::describe(kConfigQos) + "; events " +
           transport::describe(kEventQos) + "; max instances " + std::to_string(kMaxInstances) + ", heartbeat " +
           std::to_string(heartbeat_milliseconds_) + " ms; role " + std::string(role_name(role_)) + secured_as();
  }

 private:
  /// True at once if one of `readers` holds an unread sample, else once `waitset` (their
  /// conditions) triggers within `timeout`.
  static bool wait_on(dds::WaitSet& waitset, const std::vector<dds::DataReader*>& readers,
                      std::chrono::milliseconds timeout) {
    for (dds::DataReader* r : readers) {
      if (r->get_unread_count() > 0) return true;
    }
    dds::ConditionSeq active;
    const auto seconds = static_cast<std::int32_t>(timeout.count() / 1000);
    const auto nanos = static_cast<std::uint32_t>((timeout.count() % 1000) * 1'000'000);
    return waitset.wait(active, eprosima::fastrtps::Duration_t(seconds, nanos)) == ReturnCode_t::RETCODE_OK;
  }

  /// The least of `count(entity)` over `entities`; 0 when there are none or a query fails (-1).
  template <typename Entity, typename Count>
  [[nodiscard]] static std::size_t least_over(const std::vector<Entity*>& entities, Count count) {
    if (entities.empty()) return 0;
    std::size_t least = SIZE_MAX;
    for (Entity* entity : entities) {
      const std::int64_t n = count(entity);
      if (n < 0) return 0;
      least = std::min(least, static_cast<std::size_t>(n));
    }
    return least;
  }

  /// Creates the participant and every endpoint of its role.
  void join() {
    auto* factory = dds::DomainParticipantFactory::get_instance();
    participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain_), participant_qos_);
    if (participant_ == nullptr) {
      throw TransportError("[fastdds] cannot create a participant on domain " + std::to_string(domain_) + secured_as());
    }
    origin_ = sender_from_guid_prefix(participant_->guid().guidPrefix.value);
    try {
      publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
      subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
      if (publisher_ == nullptr || subscriber_ == nullptr) throw TransportError("[fastdds] cannot create publisher");
      open(run_config_, kTopic<core::RunConfig>);
      open(tick_, kTopic<core::TickMessage>);
      open(arrival_, kTopic<core::Arrival>);
      open(completion_, kTopic<core::TaskCompletion>);
      open(failure_, kTopic<core::InspectionFailure>);
      open(vehicle_, kTopic<core::VehicleState>);
      open(station_, kTopic<core::StationStatus>);
      open(participant_status_, kTopic<core::ParticipantStatus>);
    } catch (...) {
      close();
      throw;
    }
  }

  template <typename PubSubType>
  void open(Endpoint<PubSubType>& e, const TopicSpec& spec) {
    const char* name = spec.topic();
    e.name = spec.name;
    dds::TypeSupport type(new fastdds::DropsMalformed<PubSubType>(&undecodable_));
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw TransportError(std::string("[fastdds] cannot register the type of ") + name);
    }
    e.topic = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
    if (e.topic == nullptr) throw TransportError(std::string("[fastdds] cannot create topic ") + name);
    const dds::DataWriterQos writer_qos = fastdds::writer_qos(*publisher_, spec);
    heartbeat_milliseconds_ = fastdds::heartbeat_milliseconds(writer_qos);
    if (spec.written_by(role_)) {
      e.writer = publisher_->create_datawriter(e.topic, writer_qos);
      if (e.writer == nullptr) {
        throw TransportError(std::string("[fastdds] cannot create the writer of ") + name + secured_as());
      }
      writers_.push_back(e.writer);
    }
    e.reader_qos = fastdds::reader_qos(*subscriber_, spec, role_);
    e.only_world_writes = spec.only_world_writes();
    topics_.push_back(e.topic);
    open_reader(e);
  }

  template <typename PubSubType>
  void open_reader(Endpoint<PubSubType>& e) {
    e.reader = subscriber_->create_datareader(e.topic, e.reader_qos);
    if (e.reader == nullptr) {
      throw TransportError(std::string("[fastdds] cannot create the reader of ") + e.name + secured_as());
    }
    e.reader->get_statuscondition().set_enabled_statuses(dds::StatusMask::data_available());
    waitset_.attach_condition(e.reader->get_statuscondition());
    readers_.push_back(e.reader);
    if (e.only_world_writes) {
      world_waitset_.attach_condition(e.reader->get_statuscondition());
      world_readers_.push_back(e.reader);
    }
  }

  template <typename PubSubType>
  void reopen_reader(Endpoint<PubSubType>& e) {
    waitset_.detach_condition(e.reader->get_statuscondition());
    if (e.only_world_writes) world_waitset_.detach_condition(e.reader->get_statuscondition());
    subscriber_->delete_datareader(e.reader);
    open_reader(e);
  }

  template <typename PubSubType>
  [[noreturn]] void refuse(const Endpoint<PubSubType>& e) const {
    throw TransportError("[fastdds] a " + std::string(role_name(role_)) + " participant does not publish " + e.name);
  }

  template <typename Sample, typename PubSubType>
  void write(Endpoint<PubSubType>& e, Sample sample) {
    if (e.writer == nullptr) refuse(e);
    if (!e.writer->write(&sample)) throw TransportError(std::string("[fastdds] cannot write ") + e.name);
  }

  /// Hands every sample waiting at `e` with its sender to `use(const Sample&, SenderId)`.
  /// Whoever reads has published what it meant to before: held-back states leave first.
  template <typename Sample, typename PubSubType, typename Use>
  void take_samples(Endpoint<PubSubType>& e, Use use) {
    flush();
    Sample sample;
    dds::SampleInfo info;
    while (e.reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      // The publication handle is the writer's GUID; its first 12 bytes, the participant's.
      if (info.valid_data) use(sample, sender_from_guid_prefix(info.publication_handle.value));
    }
  }

  /// Every batch received at `e`, with its sender, into inbox_.
  template <typename DdsBatch, typename PubSubType>
  void take_batches(Endpoint<PubSubType>& e) {
    take_samples<DdsBatch>(
        e, [this](const DdsBatch& batch, SenderId sender) { inbox_.add(fastdds::from_dds(batch), sender); });
  }

  template <typename PubSubType, typename Item>
  void flush_batch(Endpoint<PubSubType>& e, const std::optional<Batch<Item>>& batch) {
    if (!batch) return;
    write(e, fastdds::to_dds(origin_, *batch));
  }

  template <typename Sample, typename PubSubType, typename Domain>
  void take_all(Endpoint<PubSubType>& e, std::vector<Received<Domain>>& out) {
    take_samples<Sample>(e, [&out](const Sample& sample, SenderId sender) {
      out.push_back({fastdds::from_dds(sample), sender});
    });
  }

  void close() {
    if (participant_ == nullptr) return;
    try {
      flush();
    } catch (const TransportError& e) {
      std::fprintf(stderr, "%s\n", e.what());  // closing goes on: the states are lost either way
    }
    for (dds::DataReader* r : readers_) waitset_.detach_condition(r->get_statuscondition());
    for (dds::DataReader* r : world_readers_) world_waitset_.detach_condition(r->get_statuscondition());
    teardown_.post([doomed = DoomedEntities{participant_, publisher_, subscriber_, readers_, writers_, topics_}] {
      doomed.remove();
    });
    if (!teardown_.finish(kTeardownPatience)) {
      std::fprintf(stderr,
                   "[fastdds] deleting the participant's entities did not end within %lld s; the participant "
                   "is left to the end of the process\n",
                   static_cast<long long>(kTeardownPatience.count()));
      teardown_.abandon();
    }
    participant_ = nullptr;
    publisher_ = nullptr;
    subscriber_ = nullptr;
    readers_.clear();
    world_readers_.clear();
    writers_.clear();
    topics_.clear();
    auto forget = [](auto& e) { e = std::remove_reference_t<decltype(e)>{}; };
    forget(run_config_);
    forget(tick_);
    forget(arrival_);
    forget(completion_);
    forget(failure_);
    forget(vehicle_);
    forget(station_);
    forget(participant_status_);
    inbox_.clear();
  }

  /// What closing a participant deletes, held by value so that a deletion left running on an
  /// abandoned teardown thread never reads the bus.
  struct DoomedEntities {
    dds::DomainParticipant* participant = nullptr;
    dds::Publisher* publisher = nullptr;
    dds::Subscriber* subscriber = nullptr;
    std::vector<dds::DataReader*> readers;
    std::vector<dds::DataWriter*> writers;
    std::vector<dds::Topic*> topics;

    // Readers and writers go before their topics, topics before the participant.
    void remove() const {
      for (dds::DataReader* r : readers) subscriber->delete_datareader(r);
      static_cast<void>(fastdds::await_acknowledgements(writers, fastdds::kAcknowledgementPatience));
      for (dds::DataWriter* w : writers) publisher->delete_datawriter(w);
      if (subscriber != nullptr) participant->delete_subscriber(subscriber);
      if (publisher != nullptr) participant->delete_publisher(publisher);
      for (dds::Topic* t : topics) participant->delete_topic(t);
      dds::DomainParticipantFactory::get_instance()->delete_participant(participant);
    }
  };

  /// ", secured as NAME" when the participant has a DDS Security identity.
  [[nodiscard]] std::string secured_as() const { return identity_.empty() ? "" : ", secured as " + identity_; }

  int domain_;
  std::string profile_;
  Role role_;
  std::string identity_;
  // Counted by the registered types' deserializers (DropsMalformed), on whichever thread takes.
  std::atomic<std::uint64_t> undecodable_{0};
  dds::DomainParticipantQos participant_qos_;  ///< the profile's, with the identity's plugins
  dds::DomainParticipant* participant_ = nullptr;
  dds::Publisher* publisher_ = nullptr;
  dds::Subscriber* subscriber_ = nullptr;
  dds::WaitSet waitset_;        ///< every reader's condition
  dds::WaitSet world_waitset_;  ///< the conditions of the topics only the world writes
  std::vector<dds::DataReader*> readers_;
  std::vector<dds::DataReader*> world_readers_;  ///< readers of the topics only the world writes
  std::vector<dds::DataWriter*> writers_;
  std::vector<dds::Topic*> topics_;
  Endpoint<::yard::RunConfigPubSubType> run_config_;
  Endpoint<::yard::TickPubSubType> tick_;
  Endpoint<::yard::ArrivalPubSubType> arrival_;
  Endpoint<::yard::TaskCompletionPubSubType> completion_;
  Endpoint<::yard::InspectionFailurePubSubType> failure_;
  Endpoint<::yard::VehicleStatesPubSubType> vehicle_;
  Endpoint<::yard::StationStatusesPubSubType> station_;
  Endpoint<::yard::ParticipantStatusPubSubType> participant_status_;
  fastdds::TeardownThread teardown_;  ///< deletes the entities of a closing participant (close)
  SenderId origin_ = 0;               ///< this participant's key on the batch topics
  Outbox outbox_;                     ///< published, not yet flushed
  BatchInbox inbox_;                  ///< taken from batches, not yet received
  /// The writers' heartbeat period, as set (the profile's or kHeartbeatMilliseconds).
  std::int64_t heartbeat_milliseconds_ = kHeartbeatMilliseconds;
};

}  // namespace

std::unique_ptr<Bus> make_fastdds_bus(const BusOptions& options) {
  return std::make_unique<FastBus>(options);
}

}  // namespace yard::transport
