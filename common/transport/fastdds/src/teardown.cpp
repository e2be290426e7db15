#include "teardown.hpp"

#include <stdlib.h>  // on_exit: glibc's, for the exit status

#include <boost/asio/post.hpp>

#include <algorithm>
#include <cstdio>
#include <future>
#include <mutex>
#include <utility>

namespace yard::transport::fastdds {

namespace dds = eprosima::fastdds::dds;

void TeardownThread::post(std::function<void()> job) {
  boost::asio::post(*pool_, std::move(job));
}

bool TeardownThread::finish(std::chrono::milliseconds patience) {
  auto done = std::make_shared<std::promise<void>>();
  auto finished = done->get_future();
  boost::asio::post(*pool_, [done] { done->set_value(); });
  return finished.wait_for(patience) == std::future_status::ready;
}

void TeardownThread::abandon() {
  skip_vendor_teardown_at_exit();
  static_cast<void>(pool_.release());
  pool_ = std::make_unique<boost::asio::thread_pool>(1);
}

bool await_acknowledgements(const std::vector<dds::DataWriter*>& writers, std::chrono::nanoseconds patience) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  bool all = true;
  for (dds::DataWriter* w : writers) {
    const auto left = std::max(std::chrono::nanoseconds(0), deadline - std::chrono::steady_clock::now());
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(left);
    const eprosima::fastrtps::Duration_t wait(static_cast<std::int32_t>(seconds.count()),
                                              static_cast<std::uint32_t>((left - seconds).count()));
    all = w->wait_for_acknowledgments(wait) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK && all;
  }
  return all;
}

void skip_vendor_teardown_at_exit() {
  static std::once_flag once;
  // Exit handlers run in the reverse order of their registration, and Fast DDS registered its
  // factory's destructor when the first participant was made, before any deletion could stick.
  std::call_once(once, [] {
    on_exit(
        [](int status, void* /*unused*/) {
          std::fflush(nullptr);
          std::_Exit(status);
        },
        nullptr);
  });
}

}  // namespace yard::transport::fastdds
