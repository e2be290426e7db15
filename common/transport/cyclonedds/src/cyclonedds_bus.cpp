#include "yard/transport/cyclonedds_bus.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <utility>

#include "convert.hpp"
#include "yard/transport/batching.hpp"
#include "yard/transport/bounds.hpp"
#include "yard/transport/qos.hpp"
#include "yard/transport/topics.hpp"

namespace yard::transport {
namespace {

[[noreturn]] void fail(const std::string& what, dds_return_t rc) {
  throw TransportError("[cyclonedds] " + what + ": " + dds_strretcode(rc));
}

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) fail(what, e);
  return e;
}

/// Explicitly configured domains are shared by every participant of the process on that id
/// and deleted with the last of them.
class Domains {
 public:
  static Domains& instance() {
    static Domains d;
    return d;
  }
  void acquire(int id, const std::string& xml) {
    std::lock_guard lock(mutex_);
    auto& entry = domains_[id];
    if (entry.count++ == 0 && !xml.empty()) {
      entry.handle = dds_create_domain(static_cast<dds_domainid_t>(id), xml.c_str());
      if (entry.handle < 0 && entry.handle != DDS_RETCODE_PRECONDITION_NOT_MET) {
        const dds_return_t rc = entry.handle;
        domains_.erase(id);
        fail("cannot configure domain " + std::to_string(id), rc);
      }
    }
  }
  void release(int id) {
    std::lock_guard lock(mutex_);
    auto it = domains_.find(id);
    if (it == domains_.end()) return;
    if (--it->second.count == 0) {
      if (it->second.handle > 0) dds_delete(it->second.handle);
      domains_.erase(it);
    }
  }

 private:
  struct Entry {
    int count = 0;
    dds_entity_t handle = 0;
  };
  std::mutex mutex_;
  std::map<int, Entry> domains_;
};

dds_qos_t* make_qos(const TopicQos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
  dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  return qos;
}

/// The participant QoS: plain, or with the DDS Security builtin plugins (loaded by their
/// plain names from Cyclone's library folder) and the identity's files.
dds_qos_t* participant_qos(const SecurityFiles& files) {
  dds_qos_t* qos = dds_create_qos();
  if (!files.enabled()) return qos;
  const std::pair<const char*, const char*> plugins[] = {
      {"dds.sec.auth.library.path", "dds_security_auth"},
      {"dds.sec.auth.library.init", "init_authentication"},
      {"dds.sec.auth.library.finalize", "finalize_authentication"},
      {"dds.sec.crypto.library.path", "dds_security_crypto"},
      {"dds.sec.crypto.library.init", "init_crypto"},
      {"dds.sec.crypto.library.finalize", "finalize_crypto"},
      {"dds.sec.access.library.path", "dds_security_ac"},
      {"dds.sec.access.library.init", "init_access_control"},
      {"dds.sec.access.library.finalize", "finalize_access_control"},
  };
  for (const auto& [name, value] : plugins) dds_qset_prop(qos, name, value);
  const std::pair<const char*, const std::string*> documents[] = {
      {"dds.sec.auth.identity_ca", &files.identity_ca}, {"dds.sec.auth.identity_certificate", &files.certificate},
      {"dds.sec.auth.private_key", &files.private_key}, {"dds.sec.access.permissions_ca", &files.permissions_ca},
      {"dds.sec.access.governance", &files.governance}, {"dds.sec.access.permissions", &files.permissions},
  };
  for (const auto& [name, path] : documents) dds_qset_prop(qos, name, ("file:" + *path).c_str());
  return qos;
}

/// One topic with its writer and reader.
struct Endpoint {
  const char* name = "";  ///< the topic name, for errors
  dds_entity_t topic = 0;
  dds_entity_t writer = 0;
  dds_entity_t reader = 0;
  dds_entity_t condition = 0;
  bool only_world_writes = false;  ///< its condition is in the world waitset too
  TopicQos reader_qos;
  // Publication handle -> sending participant; looked up once per matched writer.
  std::map<dds_instance_handle_t, SenderId> senders;
};

class CycloneBus final : public Bus {
 public:
  explicit CycloneBus(const BusOptions& options)
      : domain_(options.domain_id),
        profile_(options.profile),
        role_(options.role),
        identity_(options.security.identity),
        outbox_(options.role) {
    std::string xml;
    if (!options.profile.empty()) {
      std::ifstream in(options.profile);
      if (!in) throw TransportError("[cyclonedds] cannot read profile " + options.profile);
      std::ostringstream text;
      text << in.rdbuf();
      xml = text.str();
    }
    Domains::instance().acquire(domain_, xml);
    try {
      dds_qos_t* qos = participant_qos(options.security);
      participant_ = dds_create_participant(static_cast<dds_domainid_t>(domain_), qos, nullptr);
      dds_delete_qos(qos);
      check(participant_, "cannot create a participant on domain " + std::to_string(domain_) + secured_as());
      waitset_ = check(dds_create_waitset(participant_), "cannot create a waitset");
      world_waitset_ = check(dds_create_waitset(participant_), "cannot create a waitset");
      dds_guid_t guid{};
      if (const dds_return_t rc = dds_get_guid(participant_, &guid); rc < 0)
        fail("cannot read the participant's GUID", rc);
      origin_ = sender_from_guid_prefix(guid.v);
      open(run_config_, &yard_RunConfig_desc, kTopic<core::RunConfig>);
      open(tick_, &yard_Tick_desc, kTopic<core::TickMessage>);
      open(arrival_, &yard_Arrival_desc, kTopic<core::Arrival>);
      open(completion_, &yard_TaskCompletion_desc, kTopic<core::TaskCompletion>);
      open(failure_, &yard_InspectionFailure_desc, kTopic<core::InspectionFailure>);
      open(vehicle_, &yard_VehicleStates_desc, kTopic<core::VehicleState>);
      open(station_, &yard_StationStatuses_desc, kTopic<core::StationStatus>);
      open(participant_status_, &yard_ParticipantStatus_desc, kTopic<core::ParticipantStatus>);
    } catch (...) {
      if (participant_ > 0) dds_delete(participant_);
      Domains::instance().release(domain_);
      throw;
    }
  }

  ~CycloneBus() override {
    flush_writes();
    dds_delete(participant_);  // deletes every topic, reader, writer and both waitsets with it
    Domains::instance().release(domain_);
  }

  void publish(const core::RunConfig& s) override {
    check_bounds(s);
    const auto c = cyclonedds::to_c(s);
    write(run_config_, &c);
  }
  void publish(const core::TickMessage& s) override {
    check_bounds(s);
    const auto c = cyclonedds::to_c(s, stale_, stale_stations_);
    write(tick_, &c);
  }
  void publish(const core::Arrival& s) override {
    const auto c = cyclonedds::to_c(s);
    write(arrival_, &c);
  }
  void publish(const core::TaskCompletion& s) override {
    const auto c = cyclonedds::to_c(s);
    write(completion_, &c);
  }
  void publish(const core::InspectionFailure& s) override {
    const auto c = cyclonedds::to_c(s);
    write(failure_, &c);
  }
  void publish(const core::VehicleState& s) override {
    check_bounds(s);
    if (vehicle_.writer == 0) refuse(vehicle_);
    if (outbox_.hold(s)) flush_states();
  }
  void publish(const core::StationStatus& s) override {
    check_bounds(s);
    if (station_.writer == 0) refuse(station_);
    if (outbox_.hold(s)) flush_stations();
  }

  void receive(std::vector<Received<core::RunConfig>>& out) override { take_all<yard_RunConfig>(run_config_, out); }
  void receive(std::vector<Received<core::TickMessage>>& out) override { take_all<yard_Tick>(tick_, out); }
  void receive(std::vector<Received<core::Arrival>>& out) override { take_all<yard_Arrival>(arrival_, out); }
  void receive(std::vector<Received<core::TaskCompletion>>& out) override {
    take_all<yard_TaskCompletion>(completion_, out);
  }
  void receive(std::vector<Received<core::InspectionFailure>>& out) override {
    take_all<yard_InspectionFailure>(failure_, out);
  }
  void receive(std::vector<Received<core::VehicleState>>& out) override {
    take_batches<yard_VehicleStates>(vehicle_);
    inbox_.hand_over(out);
  }
  void receive(std::vector<Received<core::StationStatus>>& out) override {
    take_batches<yard_StationStatuses>(station_);
    inbox_.hand_over(out);
  }
  /// The joins on the topic, then the reports of every batch taken so far (BatchInbox).
  void receive(std::vector<Received<core::ParticipantStatus>>& out) override {
    take_all<yard_ParticipantStatus>(participant_status_, out);
    take_batches<yard_VehicleStates>(vehicle_);
    take_batches<yard_StationStatuses>(station_);
    inbox_.hand_over(out);
  }
  /// A decided tick's status ends the tick: it leaves at once, inside the batch of the
  /// states held back (Outbox). A join goes on its own topic.
  void publish(const core::ParticipantStatus& s) override {
    check_bounds(s);
    if (outbox_.hold(s)) {
      flush_writes();
      return;
    }
    const auto c = cyclonedds::to_c(s);
    write(participant_status_, &c);
  }
  void retire_vehicle(core::VehicleId /*vehicle*/) override {
    // Nothing to do: the vehicle is in none of this participant's batches from now on, and a
    // late joiner is handed only the newest kLateJoinerBatches of them.
  }

  void flush() override { flush_writes(); }

  bool renew_readers() override {
    for (Endpoint* e : endpoints()) {
      (void)dds_waitset_detach(waitset_, e->condition);
      if (e->only_world_writes) (void)dds_waitset_detach(world_waitset_, e->condition);
      dds_delete(e->reader);  // and its read condition
      e->senders.clear();
      open_reader(*e);
    }
    inbox_.clear();
    return true;
  }

  bool settle(std::chrono::milliseconds timeout) override {
    flush_writes();
    const dds_time_t deadline = dds_time() + DDS_MSECS(timeout.count());
    bool all = true;
    for (const Endpoint* e : endpoints()) {
      if (e->writer <= 0) continue;
      all = dds_wait_for_acks(e->writer, std::max<dds_duration_t>(0, deadline - dds_time())) == DDS_RETCODE_OK && all;
    }
    return all;
  }

  bool wait(std::chrono::milliseconds timeout) override {
    // A participant sends what it holds back before it waits for anyone's answer.
    flush_writes();
    if (!inbox_.empty()) return true;
    return wait_on(waitset_, timeout);
  }

  bool wait_for_world(std::chrono::milliseconds timeout) override {
    flush_writes();
    return wait_on(world_waitset_, timeout);
  }

  [[nodiscard]] std::string transport() const override { return "cyclonedds"; }
  [[nodiscard]] std::size_t matched_readers() const override {
    return least_over_topics([](const Endpoint& e) -> std::int64_t {
      if (e.writer == 0) return INT64_MAX;  // a topic this role does not write
      dds_publication_matched_status_t status{};
      return dds_get_publication_matched_status(e.writer, &status) < 0 ? -1 : status.current_count;
    });
  }
  [[nodiscard]] std::size_t matched_writers() const override {
    return least_over_topics([](const Endpoint& e) -> std::int64_t {
      dds_subscription_matched_status_t status{};
      return dds_get_subscription_matched_status(e.reader, &status) < 0 ? -1 : status.current_count;
    });
  }
  [[nodiscard]] std::string describe() const override {
    return "cyclonedds domain " + std::to_string(domain_) + ", profile " +
           (profile_.empty() ? std::string("(CYCLONEDDS_URI or defaults)") : profile_) + "; state topics " +
           transport::describe(kStateQos) + "; RunConfig " + transport::describe(kConfigQos) + "; events " +
           transport::describe(kEventQos) + "; role " + std::string(role_name(role_)) + secured_as();
  }

 private:
  [[nodiscard]] std::array<Endpoint*, 8> endpoints() {
    return {&run_config_, &tick_, &arrival_, &completion_, &failure_, &vehicle_, &station_, &participant_status_};
  }
  [[nodiscard]] std::array<const Endpoint*, 8> endpoints() const {
    return {&run_config_, &tick_, &arrival_, &completion_, &failure_, &vehicle_, &station_, &participant_status_};
  }

  static void attach(dds_entity_t waitset, dds_entity_t condition) {
    const dds_return_t rc = dds_waitset_attach(waitset, condition, 0);
    if (rc < 0) fail("cannot attach a read condition", rc);
  }

  /// True once a condition of `waitset` triggers within `timeout`.
  static bool wait_on(dds_entity_t waitset, std::chrono::milliseconds timeout) {
    const dds_return_t n = dds_waitset_wait(waitset, nullptr, 0, DDS_MSECS(timeout.count()));
    if (n < 0) fail("waitset", n);
    return n > 0;
  }

  /// The least over topics of `count(endpoint)`, skipping topics it counts as INT64_MAX; 0
  /// when a query fails (-1) or every topic is skipped.
  template <typename Count>
  [[nodiscard]] std::size_t least_over_topics(Count count) const {
    std::size_t least = SIZE_MAX;
    for (const Endpoint* e : endpoints()) {
      const std::int64_t n = count(*e);
      if (n < 0) return 0;
      if (n != INT64_MAX) least = std::min(least, static_cast<std::size_t>(n));
    }
    return least == SIZE_MAX ? 0 : least;
  }

  void open(Endpoint& e, const dds_topic_descriptor_t* descriptor, const TopicSpec& spec) {
    const char* name = spec.topic();
    e.name = spec.name;
    dds_qos_t* qos = make_qos(spec.qos);
    if (spec.batch != nullptr) {
      dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, kLateJoinerBatches, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    }
    e.topic = dds_create_topic(participant_, descriptor, name, qos, nullptr);
    if (e.topic >= 0 && spec.written_by(role_)) e.writer = dds_create_writer(participant_, e.topic, qos, nullptr);
    e.reader_qos = spec.reader_qos(role_);
    e.only_world_writes = spec.only_world_writes();
    dds_delete_qos(qos);
    check(e.topic, std::string("cannot create topic ") + name + secured_as());
    check(e.writer, std::string("cannot create the writer of ") + name + secured_as());
    open_reader(e);
  }

  void open_reader(Endpoint& e) {
    dds_qos_t* qos = make_qos(e.reader_qos);
    e.reader = dds_create_reader(participant_, e.topic, qos, nullptr);
    dds_delete_qos(qos);
    check(e.reader, std::string("cannot create the reader of ") + e.name + secured_as());
    e.condition = check(dds_create_readcondition(e.reader, DDS_ANY_STATE), "cannot create a read condition");
    attach(waitset_, e.condition);
    if (e.only_world_writes) attach(world_waitset_, e.condition);
  }

  /// The states published since the last flush leave as one batch sample a topic (or as many
  /// as kMaxBatchStates or kMaxBatchStations need). Under Internal/WriteBatch a write waits in
  /// its writer until flushed, so every write is flushed at once: a single Tick is never held back.
  void flush_writes() {
    flush_states();
    flush_stations();
  }
  void flush_states() {
    const auto batch = outbox_.take_vehicle_batch();
    if (!batch) return;
    const auto c = cyclonedds::to_c(origin_, *batch, batch_cells_, batch_states_, batch_report_);
    write(vehicle_, &c);
  }
  void flush_stations() {
    const auto batch = outbox_.take_station_batch();
    if (!batch) return;
    const auto c = cyclonedds::to_c(origin_, *batch, batch_occupants_, batch_admitted_, batch_stations_, batch_report_);
    write(station_, &c);
  }

  [[noreturn]] void refuse(const Endpoint& e) const {
    throw TransportError("[cyclonedds] a " + std::string(role_name(role_)) + " participant does not publish " + e.name);
  }

  void write(Endpoint& e, const void* sample) {
    if (e.writer == 0) refuse(e);
    const dds_return_t rc = dds_write(e.writer, sample);
    if (rc < 0) fail(std::string("cannot write ") + e.name, rc);
    dds_write_flush(e.writer);
  }

  // The participant GUID of a matched writer; 0 if Cyclone no longer knows it.
  static SenderId sender_of(Endpoint& e, dds_instance_handle_t publication) {
    auto it = e.senders.find(publication);
    if (it != e.senders.end()) return it->second;
    SenderId sender = 0;
    if (dds_builtintopic_endpoint_t* writer = dds_get_matched_publication_data(e.reader, publication)) {
      sender = sender_from_guid_prefix(writer->participant_key.v);
      dds_builtintopic_free_endpoint(writer);
    }
    if (sender != 0) e.senders.emplace(publication, sender);
    return sender;
  }

  /// Hands every sample waiting at `e` with its sender to `use(const C&, SenderId)`.
  /// Whoever reads has published what it meant to before: held-back states leave first.
  template <typename C, typename Use>
  void take_samples(Endpoint& e, Use use) {
    flush_writes();
    constexpr std::size_t kLoan = 64;
    void* samples[kLoan];
    dds_sample_info_t infos[kLoan];
    while (true) {
      for (auto& s : samples) s = nullptr;
      const dds_return_t n = dds_take(e.reader, samples, infos, kLoan, kLoan);
      if (n < 0) fail("take", n);
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) use(*static_cast<const C*>(samples[i]), sender_of(e, infos[i].publication_handle));
      }
      if (n > 0) dds_return_loan(e.reader, samples, n);
      if (static_cast<std::size_t>(n) < kLoan) break;
    }
  }

  template <typename C, typename Domain>
  void take_all(Endpoint& e, std::vector<Received<Domain>>& out) {
    take_samples<C>(e, [&out](const C& sample, SenderId sender) {
      out.push_back({cyclonedds::from_c(sample), sender});
    });
  }

  /// Every batch received at `e`, with its sender, into inbox_.
  template <typename CBatch>
  void take_batches(Endpoint& e) {
    take_samples<CBatch>(
        e, [this](const CBatch& batch, SenderId sender) { inbox_.add(cyclonedds::from_c(batch), sender); });
  }

  /// ", secured as NAME" when the participant has a DDS Security identity.
  [[nodiscard]] std::string secured_as() const { return identity_.empty() ? "" : ", secured as " + identity_; }

  int domain_;
  std::string profile_;
  Role role_;
  std::string identity_;
  dds_entity_t participant_ = 0;
  dds_entity_t waitset_ = 0;        ///< every reader's condition
  dds_entity_t world_waitset_ = 0;  ///< the conditions of the topics only the world writes
  Endpoint run_config_, tick_, arrival_, completion_, failure_, vehicle_, station_, participant_status_;
  SenderId origin_ = 0;  ///< this participant's key on the batch topics
  Outbox outbox_;        ///< published, not yet flushed (flush_writes)
  BatchInbox inbox_;     ///< taken from batches, not yet received
  // The scratch space of the batches sent.
  std::vector<std::vector<yard_Cell>> batch_cells_;
  std::vector<yard_VehicleState> batch_states_;
  std::vector<std::vector<yard_Occupant>> batch_occupants_, batch_admitted_;
  std::vector<yard_StationStatus> batch_stations_;
  std::vector<yard_ParticipantStatus> batch_report_;
  std::vector<std::uint32_t> stale_, stale_stations_;
};

}  // namespace

std::unique_ptr<Bus> make_cyclonedds_bus(const BusOptions& options) {
  return std::make_unique<CycloneBus>(options);
}

}  // namespace yard::transport
