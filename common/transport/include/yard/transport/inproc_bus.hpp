#pragma once
/// In-memory backend: every participant joined to one InprocNetwork receives every sample
/// published by any of them (its own included, as DDS delivers to local readers).
/// Thread-safe: participants may publish and take from different threads.

#include <cstdint>
#include <memory>
#include <optional>

#include "yard/transport/bus.hpp"
#include "yard/transport/topics.hpp"

namespace yard::transport {

struct InprocOptions {
  /// When set, each take() hands over its batch in a shuffled order drawn from this seed,
  /// to prove that arrival order never changes an outcome.
  std::optional<std::uint64_t> shuffle_seed;
};

class InprocNetwork : public std::enable_shared_from_this<InprocNetwork> {
 public:
  static std::shared_ptr<InprocNetwork> create(InprocOptions options = {});
  /// A new participant of `role`; publishing a topic the role does not write (topics.hpp)
  /// throws TransportError, as on DDS. The network lives as long as any participant does.
  std::unique_ptr<Bus> join(Role role = Role::any);

  struct State;
  explicit InprocNetwork(InprocOptions options);
  ~InprocNetwork();
  InprocNetwork(const InprocNetwork&) = delete;
  InprocNetwork& operator=(const InprocNetwork&) = delete;

 private:
  std::unique_ptr<State> state_;
};

}  // namespace yard::transport
