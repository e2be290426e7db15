#include <dlfcn.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cerrno>
#include <set>
#include <string>
#include <thread>
#include <vector>

// yard_tests links yard::thread_id_cache as the yardmesh executables do.

TEST_CASE("the executable's syscall() is the one libraries loaded later bind to", "[thread_id]") {
  void* libc = dlopen("libc.so.6", RTLD_NOW | RTLD_NOLOAD);
  REQUIRE(libc != nullptr);
  void* from_libc = dlsym(libc, "syscall");
  void* bound = dlsym(RTLD_DEFAULT, "syscall");
  dlclose(libc);
  REQUIRE(from_libc != nullptr);
  CHECK(bound != from_libc);
}

TEST_CASE("syscall(SYS_gettid) gives each thread its own id, every time", "[thread_id]") {
  // gettid() of the C library asks the kernel itself, not through syscall().
  CHECK(syscall(SYS_gettid) == gettid());
  CHECK(syscall(SYS_gettid) == gettid());
  constexpr int kThreads = 4;
  std::vector<long> cached(kThreads), kernel(kThreads);
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&, i] {
      cached[static_cast<std::size_t>(i)] = syscall(SYS_gettid);
      kernel[static_cast<std::size_t>(i)] = gettid();
      if (syscall(SYS_gettid) != cached[static_cast<std::size_t>(i)]) cached[static_cast<std::size_t>(i)] = -1;
    });
  }
  for (auto& t : threads) t.join();
  CHECK(cached == kernel);
  std::set<long> distinct(cached.begin(), cached.end());
  distinct.insert(gettid());
  CHECK(distinct.size() == kThreads + 1);
}

TEST_CASE("a forked child's syscall(SYS_gettid) is its own id, not its parent's thread's", "[thread_id]") {
  const long parent = syscall(SYS_gettid);
  const pid_t child = fork();
  REQUIRE(child >= 0);
  if (child == 0) _exit(syscall(SYS_gettid) == getpid() && syscall(SYS_gettid) != parent ? 0 : 1);
  int status = 0;
  REQUIRE(waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 0);
}

TEST_CASE("every other system call goes through with its arguments", "[thread_id]") {
  CHECK(syscall(SYS_getpid) == getpid());
  int fds[2];
  REQUIRE(pipe(fds) == 0);
  const std::string sent = "yardmesh";
  CHECK(syscall(SYS_write, fds[1], sent.data(), sent.size()) == static_cast<long>(sent.size()));
  char got[16] = {};
  CHECK(syscall(SYS_read, fds[0], got, sizeof got) == static_cast<long>(sent.size()));
  CHECK(std::string(got) == sent);
  close(fds[0]);
  close(fds[1]);
  // A call that fails sets errno and returns -1, as the C library's does.
  errno = 0;
  CHECK(syscall(SYS_close, -1) == -1);
  CHECK(errno == EBADF);
}
