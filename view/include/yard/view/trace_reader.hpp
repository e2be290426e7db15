#pragma once
/// Reads a finished trace (docs/trace-format.md) into a Timeline for replay.

#include <memory>
#include <stdexcept>
#include <string>

#include "yard/view/timeline.hpp"

namespace yard::view {

/// A trace that cannot be replayed: the message names the file, and the line when one is at
/// fault ("run.jsonl:812: not JSON (...)").
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Reads the whole trace at `path`: its header's yard (validated as a yard file is), every
/// vehicle line and the end line. Throws TraceError for a missing or unreadable file, a line
/// that is not JSON or not of the format, a yard that does not validate, and a trace without
/// its end line (cut short, or a run still being written: yardsim writes FILE.partial until
/// the run ends).
std::unique_ptr<Timeline> read_trace(const std::string& path);

}  // namespace yard::view
