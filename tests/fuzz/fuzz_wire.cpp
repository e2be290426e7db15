// libFuzzer target: the bytes of a received sample, as each DDS vendor decodes them and the
// backend converts them. The first byte picks the topic, the rest is its XCDR1 body. Neither
// vendor's path may crash, leak or read out of bounds; when both accept the bytes they must
// agree on every field (a mixed-vendor run depends on it); and what Cyclone DDS accepted,
// written back by a Cyclone DDS writer, must decode to the same message in both vendors.
#include <cstdio>
#include <cstdlib>

#include "wire.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace yard::fuzz;
  if (size == 0) return 0;
  const std::size_t topic = data[0] % kTopicCount;
  const std::span<const std::uint8_t> body(data + 1, size - 1);
  const auto cyclone = decode_with_cyclonedds(topic, body);
  const auto fast = decode_with_fastdds(topic, body);
  if (cyclone && fast && !(*cyclone == *fast)) {
    std::fprintf(stderr, "topic %zu: Cyclone DDS and Fast DDS decoded the same bytes differently\n", topic);
    std::abort();
  }
  if (cyclone) {
    const auto written = encode_with_cyclonedds(*cyclone);
    const auto again = decode_with_cyclonedds(topic, written);
    const auto across = decode_with_fastdds(topic, written);
    if (!again || !(*again == *cyclone) || !across || !(*across == *cyclone)) {
      std::fprintf(stderr, "topic %zu: a message written by Cyclone DDS did not read back the same (%s)\n", topic,
                   !again    ? "Cyclone rejected it"
                   : !across ? "Fast DDS rejected it"
                             : "fields differ");
      std::abort();
    }
  }
  return 0;
}
