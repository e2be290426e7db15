// The PKI of deploy/security/make-pki.sh against the code that reads it: the files of an
// identity and their refusals, and permissions that grant exactly the topic table's writers.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "yard/transport/inproc_bus.hpp"
#include "yard/transport/registry.hpp"
#include "yard/transport/security.hpp"
#include "yard/transport/topics.hpp"

namespace {

namespace fs = std::filesystem;
using yard::transport::Role;

/// A fresh folder under the system's temporary one, removed with the object.
struct ScratchFolder {
  fs::path path;
  ScratchFolder() {
    std::string pattern = (fs::temp_directory_path() / "yard-pki-XXXXXX").string();
    path = mkdtemp(pattern.data());
  }
  ~ScratchFolder() { fs::remove_all(path); }
};

void make_pki(const std::string& arguments) {
  const std::string command =
      std::string(YARD_SOURCE_DIR) + "/deploy/security/make-pki.sh " + arguments + " >/dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
}

std::string error_of(const std::string& dir, const std::string& identity) {
  try {
    (void)yard::transport::security_files(dir, identity);
  } catch (const yard::transport::TransportError& e) {
    return e.what();
  }
  return "";
}

/// The <topic> names inside the <publish> element of a permissions document.
std::set<std::string> published_topics(const fs::path& permissions) {
  std::ifstream in(permissions);
  std::stringstream text;
  text << in.rdbuf();
  const std::string xml = text.str();
  std::set<std::string> topics;
  const auto start = xml.find("<publish>");
  if (start == std::string::npos) return topics;
  const std::string block = xml.substr(start, xml.find("</publish>") - start);
  const std::regex topic("<topic>([A-Za-z]+)</topic>");
  for (auto it = std::sregex_iterator(block.begin(), block.end(), topic); it != std::sregex_iterator(); ++it) {
    topics.insert((*it)[1]);
  }
  return topics;
}

template <typename T>
void add_if_written(std::set<std::string>& topics, Role role) {
  if (yard::transport::kTopic<T>.written_by(role)) topics.insert(yard::transport::kTopic<T>.topic());
}

std::set<std::string> table_writes(Role role) {
  namespace core = yard::core;
  std::set<std::string> topics;
  add_if_written<core::RunConfig>(topics, role);
  add_if_written<core::TickMessage>(topics, role);
  add_if_written<core::Arrival>(topics, role);
  add_if_written<core::TaskCompletion>(topics, role);
  add_if_written<core::InspectionFailure>(topics, role);
  add_if_written<core::VehicleState>(topics, role);
  add_if_written<core::StationStatus>(topics, role);
  add_if_written<core::ParticipantStatus>(topics, role);
  return topics;
}

}  // namespace

TEST_CASE("a yard's PKI gives each identity its files, and refuses bad ones by name", "[security]") {
  ScratchFolder scratch;
  const std::string pki = (scratch.path / "pki").string();
  const std::string other = (scratch.path / "other").string();
  make_pki(pki + " --hosts 2");
  make_pki(other + " --hosts 1");
  make_pki(pki + " --add stale --role vehicles --expired");
  fs::copy(fs::path(other) / "host-0", fs::path(pki) / "foreign");

  const auto files = yard::transport::security_files(pki, "host-1");
  CHECK(files.enabled());
  CHECK(files.identity == "host-1");
  for (const auto* path : {&files.identity_ca, &files.permissions_ca, &files.governance, &files.certificate,
                           &files.private_key, &files.permissions}) {
    CHECK(fs::path(*path).is_absolute());
    CHECK(fs::is_regular_file(*path));
  }
  CHECK(files.certificate == (fs::path(pki) / "host-1" / "identity.pem").string());

  CHECK_THAT(error_of(pki, "host-7"), Catch::Contains("has no identity [host-7]") && Catch::Contains("--add host-7"));
  CHECK_THAT(error_of(pki, "../other"), Catch::Contains("is not an identity name"));
  CHECK_THAT(error_of((scratch.path / "none").string(), "world"), Catch::Contains("is not a folder"));
  CHECK_THAT(error_of(pki, "stale"), Catch::Contains("certificate of stale") && Catch::Contains("expired on"));
  CHECK_THAT(error_of(pki, "foreign"), Catch::Contains("is not signed by the identity CA"));
  fs::remove(fs::path(pki) / "world" / "permissions.p7s");
  CHECK_THAT(error_of(pki, "world"), Catch::Contains("cannot read the permissions"));
}

TEST_CASE("permissions grant each role the writers of the topic table, and every role reads every topic",
          "[security]") {
  ScratchFolder scratch;
  const fs::path pki = scratch.path / "pki";
  make_pki(pki.string() + " --hosts 1");
  const std::pair<const char*, Role> identities[] = {
      {"world", Role::world}, {"stations", Role::stations}, {"host-0", Role::vehicles}, {"monitor", Role::monitor}};
  for (const auto& [identity, role] : identities) {
    INFO(identity);
    CHECK(published_topics(pki / identity / "permissions.xml") == table_writes(role));
    std::ifstream in(pki / identity / "permissions.xml");
    std::stringstream text;
    text << in.rdbuf();
    for (const auto topic : yard::transport::kDdsTopicNames) {
      CHECK(text.str().find("<topic>" + std::string(topic) + "</topic>") != std::string::npos);
    }
  }
}

TEST_CASE("a participant publishes only what its role writes", "[security]") {
  auto network = yard::transport::InprocNetwork::create();
  auto vehicles = network->join(Role::vehicles);
  auto world = network->join(Role::world);
  auto monitor = network->join(Role::monitor);
  yard::core::TickMessage tick;
  CHECK_THROWS_WITH(vehicles->publish(tick), Catch::Contains("vehicles participant does not publish Tick"));
  CHECK_NOTHROW(world->publish(tick));
  CHECK_THROWS_AS(world->publish(yard::core::ParticipantStatus{}), yard::transport::TransportError);
  CHECK_THROWS_AS(monitor->publish(yard::core::VehicleState{}), yard::transport::TransportError);
  CHECK_NOTHROW(vehicles->publish(yard::core::VehicleState{}));
  CHECK_NOTHROW(network->join()->publish(yard::core::RunConfig{}));  // Role::any
}
