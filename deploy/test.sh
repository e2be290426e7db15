#!/usr/bin/env bash
# Builds and runs the tests. docs/testing.md lists what each set covers.
#
#   deploy/test.sh           the CI set: every test but those labelled "full" in build/, then
#                            under AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/
#                            everything but the runs of separate processes and namespace hosts
#                            (timing-bound integration tests; the library, the transport
#                            conformance suite and in-process DDS runs are all covered there),
#                            and last the libFuzzer targets for YARD_FUZZ_SECONDS (default 30) each
#   deploy/test.sh --full    the same with the "full" set too: the whole equivalence matrix
#                            (every vendor x preset), Fast DDS under packet loss, the long
#                            scenario sweeps
#   deploy/test.sh --quick   the inner loop, after an incremental build of build/: the unit
#                            tests, the conformance suite over the in-memory bus and one
#                            Cyclone DDS equivalence run (labels "unit" and "quick")
set -euo pipefail
cd "$(dirname "$0")/.."
mode=ci
case ${1:-} in
  "") ;;
  --quick) mode=quick ;;
  --full) mode=full ;;
  -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
  *) echo "test.sh: unknown option $1 (--quick, --full or none)" >&2; exit 2 ;;
esac
# ccache keys on paths relative to the checkout, so that a clone elsewhere reuses the objects.
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=true

if [ "$mode" = quick ]; then
  if [ -f build/build.ninja ]; then cmake --build build -j2; else bash deploy/setup.sh; fi
  exec ctest --test-dir build --output-on-failure -j2 -L "^(unit|quick)$"
fi

bash deploy/setup.sh
main_filter=(-LE full)
[ "$mode" = full ] && main_filter=()
ctest --test-dir build --output-on-failure -j2 "${main_filter[@]}"

# The sanitizer and fuzz trees are unity builds with line tables only (-g1: all that the
# sanitizers' reports use), which cuts most of what a change to a widely included header costs
# them; build/ stays a build of one object per source with full debug information.
unity_flags=(-DCMAKE_UNITY_BUILD=ON)
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DYARD_SANITIZE=ON -DYARD_WARNINGS_AS_ERRORS=ON \
  -DYARD_BUILD_BENCHMARKS=OFF "${unity_flags[@]}" -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DCMAKE_C_FLAGS_DEBUG=-g1 >/dev/null
cmake --build build-asan -j2
# intercept_tls_get_addr=0: up to GCC 13, the sanitizer's __tls_get_addr hook takes a dynamic
# TLS block that malloc happened to place 16 bytes past a 4 KiB boundary for a pre-2.25 glibc
# block with a header, and reads an address and a length from the two words before it; the
# leak check at exit then scans that range and dies ("Tracer caught signal 11") after a test
# passed. The DDS vendors' dlopen'ed modules have such blocks on every thread. Without the
# hook the blocks are still found: they are heap blocks that each thread's TLS points to.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:intercept_tls_get_addr=0 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2 -LE "slow|full|processes|hosts"

# libFuzzer targets (clang, ASan+UBSan), each fuzzing for YARD_FUZZ_SECONDS.
cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DYARD_FUZZ=ON -DYARD_SANITIZE=ON -DYARD_WARNINGS_AS_ERRORS=ON \
  -DYARD_BUILD_TESTS=OFF -DYARD_BUILD_BENCHMARKS=OFF -DYARD_FUZZ_SECONDS="${YARD_FUZZ_SECONDS:-30}" \
  "${unity_flags[@]}" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG" >/dev/null
cmake --build build-fuzz -j2 --target fuzz-yard-file fuzz-messages fuzz-wire
ctest --test-dir build-fuzz --output-on-failure -j2 -L fuzz
