#pragma once
// Reads a JSON-lines trace and checks it against the rules of docs/design.md, section 6, using only what
// the trace itself says (its header carries the map and stations), as an outside tool would.

#include <istream>
#include <string>
#include <vector>

namespace yard::test {

struct TraceReport {
  std::vector<std::string> violations;  ///< first few, human readable
  std::size_t violation_count = 0;
  std::size_t vehicles = 0;
  std::size_t exited = 0;
  std::size_t peak_in_yard = 0;  ///< most vehicles on the road or in a station at one tick
  std::string result;
  long end_tick = -1;
};

TraceReport check_trace(std::istream& in);

}  // namespace yard::test
