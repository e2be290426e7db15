// A participant written with Fast DDS's own API, outside every backend, sends Tick samples
// whose bytes do not fit the type (a boolean that is neither 0 nor 1), between well-formed
// ones. The backend under test (YARD_TRANSPORT) must drop exactly the malformed samples,
// deliver the others in order, and keep working: a reader that threw on them would end its
// process on the first hostile datagram. Runs inside a private network namespace.
#include <catch2/catch.hpp>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <thread>

#include "conformance.hpp"
#include "convert.hpp"
#include "yardPubSubTypes.h"

namespace {

namespace fastdds_api = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::SerializedPayload_t;

/// Whatever bytes the test puts in, encapsulation header included.
struct RawSample {
  std::vector<std::uint8_t> bytes;
};

/// A writer-only type under the name of yard::Tick that sends RawSample::bytes as they are.
class RawTick final : public fastdds_api::TopicDataType {
 public:
  RawTick() {
    setName("yard::Tick");
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, SerializedPayload_t* payload) override {
    const auto& bytes = static_cast<RawSample*>(data)->bytes;
    if (bytes.size() > payload->max_size) return false;
    std::memcpy(payload->data, bytes.data(), bytes.size());
    payload->length = static_cast<std::uint32_t>(bytes.size());
    payload->encapsulation = CDR_LE;
    return true;
  }
  bool deserialize(SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<RawSample*>(data)->bytes.size()); };
  }
  void* createData() override { return new RawSample(); }
  void deleteData(void* data) override { delete static_cast<RawSample*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

/// The bytes a well-formed writer sends for `tick` (the generated type's own serializer).
std::vector<std::uint8_t> well_formed(const yard::core::TickMessage& tick) {
  ::yard::TickPubSubType type;
  auto sample = yard::transport::fastdds::to_dds(tick);
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  REQUIRE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

/// Where final_tick's byte is: the one byte in which the encodings of false and true differ.
std::size_t final_tick_offset() {
  auto tick = yard::test::sample_tick(1);
  tick.final_tick = false;
  const auto no = well_formed(tick);
  tick.final_tick = true;
  const auto yes = well_formed(tick);
  REQUIRE(no.size() == yes.size());
  std::size_t offset = no.size();
  for (std::size_t i = 0; i < no.size(); ++i) {
    if (no[i] != yes[i]) {
      REQUIRE(offset == no.size());
      offset = i;
    }
  }
  REQUIRE(offset < no.size());
  REQUIRE(no[offset] == 0);
  return offset;
}

}  // namespace

TEST_CASE("malformed samples from a foreign participant are dropped, the rest arrive", "[transport]") {
  const auto backend = yard::test::backend_from_environment();
  auto bus = yard::test::open(backend);

  // The foreign participant: plain Fast DDS, UDP on loopback like the project's profile.
  auto* factory = fastdds_api::DomainParticipantFactory::get_instance();
  if (backend.name != "fastdds") {
    const char* profile = std::getenv("YARD_DDS_PROFILE_fastdds");
    REQUIRE(profile != nullptr);
    REQUIRE(factory->load_XML_profiles_file(profile) == ReturnCode_t::RETCODE_OK);
  }
  fastdds_api::DomainParticipant* participant = factory->create_participant(
      static_cast<fastdds_api::DomainId_t>(backend.domain), factory->get_default_participant_qos());
  REQUIRE(participant != nullptr);
  fastdds_api::TypeSupport type(new RawTick());
  REQUIRE(type.register_type(participant) == ReturnCode_t::RETCODE_OK);
  fastdds_api::Topic* topic = participant->create_topic("Tick", "yard::Tick", fastdds_api::TOPIC_QOS_DEFAULT);
  REQUIRE(topic != nullptr);
  fastdds_api::Publisher* publisher = participant->create_publisher(fastdds_api::PUBLISHER_QOS_DEFAULT);
  REQUIRE(publisher != nullptr);
  fastdds_api::DataWriterQos qos = publisher->get_default_datawriter_qos();
  qos.reliability().kind = fastdds_api::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = fastdds_api::VOLATILE_DURABILITY_QOS;
  qos.history().kind = fastdds_api::KEEP_ALL_HISTORY_QOS;
  qos.data_sharing().off();
  fastdds_api::DataWriter* writer = publisher->create_datawriter(topic, qos);
  REQUIRE(writer != nullptr);

  const auto matched_by = std::chrono::steady_clock::now() + std::chrono::seconds(15);
  fastdds_api::PublicationMatchedStatus status;
  while (writer->get_publication_matched_status(status) == ReturnCode_t::RETCODE_OK && status.current_count < 1 &&
         std::chrono::steady_clock::now() < matched_by) {
    bus->wait(std::chrono::milliseconds(20));
  }
  REQUIRE(status.current_count >= 1);
  // Matched at the writer does not mean matched at the reader yet: wait for a first
  // well-formed sample before sending what is checked. It is written again on every turn of
  // the wait, so more copies of it may still arrive after the first; they are told from the
  // checked ticks by number.
  constexpr yard::core::Tick kWarmUp = 1;
  constexpr yard::core::Tick kFirstChecked = 10;
  RawSample first{well_formed(yard::test::sample_tick(kWarmUp))};
  std::vector<yard::core::TickMessage> got;
  const bool heard = yard::test::receive_until<yard::core::TickMessage>(*bus, got, [&](const auto& ticks) {
    if (!ticks.empty()) return true;
    REQUIRE(writer->write(&first));
    return false;
  });
  REQUIRE(heard);
  got.clear();

  const std::size_t offset = final_tick_offset();
  std::vector<yard::core::Tick> sent;
  for (yard::core::Tick k = kFirstChecked; k < kFirstChecked + 6; ++k) {
    auto tick = yard::test::sample_tick(k);
    tick.final_tick = false;
    RawSample bad{well_formed(tick)};
    bad.bytes[offset] = 2;
    REQUIRE(writer->write(&bad));
    RawSample good{well_formed(tick)};
    REQUIRE(writer->write(&good));
    sent.push_back(k);
  }
  auto checked = [](const yard::core::TickMessage& t) { return t.tick != kWarmUp; };
  const bool all = yard::test::receive_until<yard::core::TickMessage>(*bus, got, [&](const auto& ticks) {
    return static_cast<std::size_t>(std::count_if(ticks.begin(), ticks.end(), checked)) >= sent.size();
  });
  // A little longer, in case a malformed sample would still come through after the others.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  bus->take(got);
  CHECK(all);
  std::vector<yard::core::Tick> numbers;
  for (const auto& t : got) {
    if (!checked(t)) continue;
    numbers.push_back(t.tick);
    CHECK_FALSE(t.final_tick);
  }
  CHECK(numbers == sent);
  // Fast DDS's readers hand each one to the backend's deserializer, which counts it; Cyclone
  // DDS drops them inside its own and tells no one (Bus::undecodable_samples).
  CHECK(bus->undecodable_samples() == (backend.name == "fastdds" ? sent.size() : 0U));

  // And the bus still works both ways afterwards.
  bus->publish(yard::test::sample_tick(99));
  CHECK(participant->delete_contained_entities() == ReturnCode_t::RETCODE_OK);
  CHECK(factory->delete_participant(participant) == ReturnCode_t::RETCODE_OK);
}
