#include "participant_setup.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>

#include <algorithm>
#include <memory>
#include <mutex>
#include <random>
#include <utility>
#include <vector>

#include "yard/transport/registry.hpp"

namespace yard::transport::fastdds_setup {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

void log_to_stderr() {
  static std::once_flag once;
  std::call_once(once, [] {
    auto consumer = std::make_unique<dds::StdoutErrConsumer>();
    consumer->stderr_threshold(dds::Log::Kind::Info);
    dds::Log::ClearConsumers();
    dds::Log::RegisterConsumer(std::move(consumer));
  });
}

void load_profile(const std::string& path) {
  static std::mutex mutex;
  static std::vector<std::string> loaded;
  std::lock_guard lock(mutex);
  if (std::find(loaded.begin(), loaded.end(), path) != loaded.end()) return;
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw TransportError("[fastdds] cannot load XML profiles from " + path);
  }
  loaded.push_back(path);
}

void secure(dds::DomainParticipantQos& qos, const SecurityFiles& files) {
  if (!files.enabled()) return;
  auto& properties = qos.properties().properties();
  const std::pair<const char*, std::string> settings[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", "file://" + files.identity_ca},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", "file://" + files.certificate},
      {"dds.sec.auth.builtin.PKI-DH.private_key", "file://" + files.private_key},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", "file://" + files.permissions_ca},
      {"dds.sec.access.builtin.Access-Permissions.governance", "file://" + files.governance},
      {"dds.sec.access.builtin.Access-Permissions.permissions", "file://" + files.permissions},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : settings) properties.emplace_back(name, value);
}

eprosima::fastrtps::rtps::GuidPrefix_t candidate_prefix() {
  eprosima::fastrtps::rtps::GuidPrefix_t prefix;
  std::random_device random;
  prefix.value[0] = 0x01;
  prefix.value[1] = 0x0f;
  for (std::size_t i = 2; i < eprosima::fastrtps::rtps::GuidPrefix_t::size; ++i) {
    prefix.value[i] = static_cast<eprosima::fastrtps::rtps::octet>(random() & 0xffU);
  }
  return prefix;
}

}  // namespace yard::transport::fastdds_setup
