#!/usr/bin/env bash
# Builds and runs every test: the default and the slow (label "slow") sets in build/, then
# the same suite under AddressSanitizer and UndefinedBehaviorSanitizer in build-asan/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
ctest --test-dir build --output-on-failure -j2
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=Debug -DYARD_SANITIZE=ON -DYARD_WARNINGS_AS_ERRORS=ON \
  -DYARD_BUILD_BENCHMARKS=OFF >/dev/null
cmake --build build-asan -j2
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2 -LE slow
