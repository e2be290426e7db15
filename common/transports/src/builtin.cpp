#include "yard/transport/builtin.hpp"

#include <mutex>

#ifdef YARD_WITH_CYCLONEDDS
#include "yard/transport/cyclonedds_bus.hpp"
#endif
#ifdef YARD_WITH_FASTDDS
#include "yard/transport/fastdds_bus.hpp"
#endif

namespace yard::transport {

void register_builtin_transports() {
  static std::once_flag once;
  std::call_once(once, [] {
#ifdef YARD_WITH_CYCLONEDDS
    register_cyclonedds_transport();
#endif
#ifdef YARD_WITH_FASTDDS
    register_fastdds_transport();
#endif
  });
}

}  // namespace yard::transport
