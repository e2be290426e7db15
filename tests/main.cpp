#include "catch_session.hpp"

int main(int argc, char** argv) {
  return yard::test::run_catch_session(argc, argv);
}
