#pragma once
// Shared by the Fast DDS backend and the fuzz-wire target, so that the fuzzer decodes
// received bytes exactly as the backend's readers do.

#include <atomic>
#include <cstdint>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace yard::transport::fastdds {

/// The generated type, except that malformed bytes are a dropped sample, not an exception.
/// fastddsgen's deserializers throw out of DataReader::take when a received sample does not
/// fit the type (a boolean other than 0 or 1, say: fuzz-wire found it), which would end the
/// process on the first hostile datagram. Returning false makes Fast DDS drop the sample from
/// the reader's history, as Cyclone DDS drops CDR it cannot normalize.
template <typename PubSubType>
class DropsMalformed final : public PubSubType {
 public:
  /// `dropped`, when given, counts the samples dropped; it must outlive the participant that
  /// registers this type.
  explicit DropsMalformed(std::atomic<std::uint64_t>* dropped = nullptr) : dropped_(dropped) {}

  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      if (dropped_ != nullptr) dropped_->fetch_add(1, std::memory_order_relaxed);
      return false;
    }
  }

 private:
  std::atomic<std::uint64_t>* dropped_;
};

}  // namespace yard::transport::fastdds
