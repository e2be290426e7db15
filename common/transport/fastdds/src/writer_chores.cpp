#include "writer_chores.hpp"

#include <boost/asio/post.hpp>

#include <future>
#include <utility>

namespace yard::transport::fastdds {

namespace dds = eprosima::fastdds::dds;

dds::DataWriter* WriterChores::take_or_ask(dds::Publisher* publisher, dds::Topic* topic, const dds::DataWriterQos& qos,
                                           const std::shared_ptr<CreatedWriter>& slot) {
  std::lock_guard lock(slot->mutex);
  if (slot->writer != nullptr) {
    slot->asked = false;
    return std::exchange(slot->writer, nullptr);
  }
  if (!slot->asked) {
    slot->asked = true;
    boost::asio::post(*pool_, [publisher, topic, qos, slot] {
      dds::DataWriter* writer = publisher->create_datawriter(topic, qos);
      std::lock_guard done(slot->mutex);
      slot->writer = writer;
      slot->asked = writer != nullptr;
    });
  }
  return nullptr;
}

void WriterChores::delete_later(dds::Publisher* publisher, dds::DataWriter* writer) {
  boost::asio::post(*pool_, [publisher, writer] { publisher->delete_datawriter(writer); });
}

bool WriterChores::finish(std::chrono::milliseconds patience) {
  auto done = std::make_shared<std::promise<void>>();
  auto finished = done->get_future();
  boost::asio::post(*pool_, [done] { done->set_value(); });
  return finished.wait_for(patience) == std::future_status::ready;
}

void WriterChores::abandon() {
  static_cast<void>(pool_.release());
  pool_ = std::make_unique<boost::asio::thread_pool>(1);
}

}  // namespace yard::transport::fastdds
