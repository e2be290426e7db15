// libFuzzer target: yard file loading. Whatever the bytes, the loader either builds a yard
// that passes its own validation or throws ConfigError; it never crashes, hangs or throws
// anything else (an escaping exception aborts the fuzzer and counts as a finding).
#include <cstddef>
#include <cstdint>
#include <string>

#include "yard/config/yard_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto yard = yard::config::load_yard_text(text, "fuzz.yaml");
    // A yard that loaded is a yard every agent may plan on.
    if (yard.stations().empty() || !yard.drivable(yard.entrance()) || !yard.drivable(yard.exit())) __builtin_trap();
  } catch (const yard::config::ConfigError&) {
  }
  return 0;
}
