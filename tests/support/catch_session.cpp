// Catch2's implementation, compiled once for every test executable: each of them would
// otherwise compile the whole single header's implementation on its own.
#define CATCH_CONFIG_RUNNER
#include "catch_session.hpp"

#include <catch2/catch.hpp>

int yard::test::run_catch_session(int argc, char** argv) {
  return Catch::Session().run(argc, argv);
}
