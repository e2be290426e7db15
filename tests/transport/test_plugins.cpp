// The DDS backends are modules loaded when chosen: a process maps only the vendor it uses, and
// a module it cannot trust is refused with an error that names it. Each case is its own
// process (a module stays loaded once loaded), inside a private network namespace.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "yard/transport/builtin.hpp"
#include "yard/transport/registry.hpp"

namespace {

using yard::transport::BusOptions;
using yard::transport::make_bus;
using yard::transport::TransportError;

std::string own_mappings() {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str();
}

BusOptions options_from_environment() {
  BusOptions options;
  options.domain_id = yard::transport::domain_from_environment(0);
  return options;
}

std::string error_of_make_bus(const std::string& name) {
  try {
    make_bus(name, options_from_environment());
  } catch (const TransportError& e) {
    return e.what();
  }
  return "";
}

/// A participant over `name` maps its module and `library` (the vendor's), and neither the
/// other module nor `other_library`; nothing of the vendor is mapped before.
void check_maps_only(const std::string& name, const std::string& library, const std::string& other,
                     const std::string& other_library) {
  yard::transport::register_builtin_transports();
  REQUIRE(own_mappings().find(library) == std::string::npos);
  auto bus = make_bus(name, options_from_environment());
  const std::string maps = own_mappings();
  CHECK(maps.find("yardmesh-transport-" + name + ".so") != std::string::npos);
  CHECK(maps.find(library) != std::string::npos);
  CHECK(maps.find(other_library) == std::string::npos);
  CHECK(maps.find("yardmesh-transport-" + other + ".so") == std::string::npos);
}

}  // namespace

TEST_CASE("a Cyclone DDS participant maps no Fast DDS library", "[plugins][cyclonedds]") {
  check_maps_only("cyclonedds", "libddsc", "fastdds", "libfastrtps");
}

TEST_CASE("a Fast DDS participant maps no Cyclone DDS library", "[plugins][fastdds]") {
  check_maps_only("fastdds", "libfastrtps", "cyclonedds", "libddsc");
}

TEST_CASE("modules of another build, or not modules at all, are refused by name", "[plugins][foreign]") {
  // The foreign folder (YARD_FOREIGN_PLUGIN_DIR) holds a module named like Cyclone DDS's with
  // another build identity, and a file named like Fast DDS's that is no library.
  const char* foreign = std::getenv("YARD_FOREIGN_PLUGIN_DIR");
  REQUIRE(foreign != nullptr);
  REQUIRE(setenv("YARD_TRANSPORT_PLUGIN_DIR", foreign, 1) == 0);
  yard::transport::register_builtin_transports();

  const std::string other_build = error_of_make_bus("cyclonedds");
  CHECK(other_build.find(std::string(foreign) + "/yardmesh-transport-cyclonedds.so") != std::string::npos);
  CHECK(other_build.find("is from another build (another-build, this is ") != std::string::npos);

  const std::string not_a_library = error_of_make_bus("fastdds");
  CHECK(not_a_library.find("cannot load " + std::string(foreign) + "/yardmesh-transport-fastdds.so") !=
        std::string::npos);
  // Neither was cached as loaded: the same refusal again, not a crash in a half-loaded module.
  CHECK(error_of_make_bus("cyclonedds") == other_build);
  CHECK(own_mappings().find("libddsc") == std::string::npos);
}
