// The Fast DDS backend's way out of a teardown that would never end (teardown.hpp): a process
// whose exit handlers include one that blocks for good still ends, with its exit status and
// everything it wrote to its standard output.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "teardown.hpp"

namespace {

struct Ended {
  int status = 0;
  std::string output;
};

/// Forks a child that writes "left unflushed" to a pipe as its standard output, registers an
/// exit handler that never returns (as Fast DDS's factory destructor does over an event thread
/// that spins), then, when `skip` is set, calls skip_vendor_teardown_at_exit, and exits with 7.
/// Returns how it ended, or nullopt when it had not after `patience` (it is killed then).
std::optional<Ended> run_child(bool skip, std::chrono::milliseconds patience) {
  int pipe_ends[2];
  REQUIRE(pipe(pipe_ends) == 0);
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    dup2(pipe_ends[1], STDOUT_FILENO);
    close(pipe_ends[0]);
    std::atexit([] {
      for (;;) pause();
    });
    if (skip) yard::transport::fastdds::skip_vendor_teardown_at_exit();
    std::fputs("left unflushed", stdout);  // a pipe: fully buffered until exit flushes it
    std::exit(7);
  }
  close(pipe_ends[1]);
  Ended ended;
  const auto deadline = std::chrono::steady_clock::now() + patience;
  bool open = true;
  while (std::chrono::steady_clock::now() < deadline) {
    if (open) {
      pollfd readable{pipe_ends[0], POLLIN, 0};
      if (poll(&readable, 1, 50) > 0) {
        char buffer[256];
        const ssize_t n = read(pipe_ends[0], buffer, sizeof buffer);
        if (n > 0) ended.output.append(buffer, static_cast<std::size_t>(n));
        open = n > 0;
      }
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    if (waitpid(pid, &ended.status, WNOHANG) == pid) {
      close(pipe_ends[0]);
      return ended;
    }
  }
  kill(pid, SIGKILL);
  waitpid(pid, nullptr, 0);
  close(pipe_ends[0]);
  return std::nullopt;
}

}  // namespace

TEST_CASE("an exit handler that never returns holds a process that does not skip the teardown", "[fastdds]") {
  CHECK_FALSE(run_child(false, std::chrono::milliseconds(1000)).has_value());
}

TEST_CASE("skipping the vendor teardown ends the process with its status and its output", "[fastdds]") {
  const auto ended = run_child(true, std::chrono::seconds(10));
  REQUIRE(ended.has_value());
  REQUIRE(WIFEXITED(ended->status));
  CHECK(WEXITSTATUS(ended->status) == 7);
  CHECK(ended->output == "left unflushed");
}
