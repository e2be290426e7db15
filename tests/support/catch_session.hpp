#pragma once
/// Runs the Catch2 session of a test executable, whose implementation is compiled once
/// (support/catch_session.cpp) for all of them.

namespace yard::test {

/// Runs the test cases the command line selects; returns the process's exit code.
int run_catch_session(int argc, char** argv);

}  // namespace yard::test
