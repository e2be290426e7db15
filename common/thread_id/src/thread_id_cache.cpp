// syscall(2) as the C library has it, except that SYS_gettid is answered from a per-thread
// cache after its first call.
//
// Why: Debian's Fast DDS 2.9 keeps its debug assertions, and each of them asks the kernel for
// the calling thread's id (WriterProxy::get_thread_id is `syscall(__NR_gettid)`), about eleven
// times for every datagram a reader receives. On a virtual machine each of those system calls
// costs the tick more than the rest of the datagram's handling (docs/performance.md, "Fast DDS
// against Cyclone DDS"). A thread's id never changes while it lives; a new thread starts with
// an empty cache, and a forked child empties the forking thread's, the only one it keeps.
//
// Every other system call number goes to the C library's syscall() unchanged, with the six
// argument registers any system call can use.
#include <dlfcn.h>
#include <pthread.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cstdarg>

namespace {

using SyscallFunction = long (*)(long, ...);

thread_local long cached_thread_id = 0;

SyscallFunction c_library_syscall() {
  static const auto real = reinterpret_cast<SyscallFunction>(dlsym(RTLD_NEXT, "syscall"));
  return real;
}

[[gnu::constructor]] void forget_thread_id_in_forked_children() {
  pthread_atfork(nullptr, nullptr, [] { cached_thread_id = 0; });
}

}  // namespace

extern "C" long syscall(long number, ...) noexcept {
  va_list args;
  va_start(args, number);
  long a[6];
  for (long& arg : a) arg = va_arg(args, long);
  va_end(args);
  const SyscallFunction real = c_library_syscall();
  if (number != SYS_gettid) return real(number, a[0], a[1], a[2], a[3], a[4], a[5]);
  if (cached_thread_id == 0) cached_thread_id = real(SYS_gettid);
  return cached_thread_id;
}
