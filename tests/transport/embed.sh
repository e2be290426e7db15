#!/bin/bash
# embed.sh BUILD_DIR SOURCE_DIR: installs yardmesh into a fresh prefix, builds the embedding
# example against the installed package only, and runs it as vehicle 0 of a live run over
# Cyclone DDS (inside the caller's network namespace), every process with one policy file.
set -euo pipefail
build=$1 src=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
cmake --install "$build" --prefix "$dir/prefix" >/dev/null
cmake -S "$src/deploy/examples/embed" -B "$dir/example" -DCMAKE_PREFIX_PATH="$dir/prefix" >/dev/null
cmake --build "$dir/example" >/dev/null
profile="$src/deploy/dds/cyclonedds-loopback.xml"
# Every process, the embedded vehicle included, runs with the same non-default policy file
# (each refuses a run whose parameters differ from its own).
sed 's/battery: 60 /battery: 45 /' "$src/deploy/policies/paper.yaml" >"$dir/policy.yaml"
grep -q "battery: 45" "$dir/policy.yaml"
export YARD_POLICY_FILE="$dir/policy.yaml"
common=(--transport cyclonedds --profile "$profile")
"$build/station/yard-station" --yard small --all "${common[@]}" 2>/dev/null &
"$build/agent/yard-agent" --yard small --host-range 1-1000 "${common[@]}" 2>/dev/null &
"$dir/example/vehicle-main" small 0 cyclonedds "$profile" >"$dir/vehicle.out" 2>"$dir/vehicle.err" &
vehicle=$!
# The vehicle's library loads the Cyclone DDS module installed beside it, not the build tree's,
# and no Fast DDS library at all.
module="$dir/prefix/lib/yardmesh/yardmesh-transport-cyclonedds.so"
for _ in $(seq 100); do grep -q "$module" "/proc/$vehicle/maps" 2>/dev/null && break; sleep 0.1; done
grep -q "$module" "/proc/$vehicle/maps" || { echo "embed: vehicle-main did not map $module" >&2; exit 1; }
if grep -q -e libfastrtps -e yardmesh-transport-fastdds "/proc/$vehicle/maps"; then
  echo "embed: vehicle-main mapped Fast DDS while running on Cyclone DDS" >&2
  exit 1
fi
"$build/yardsim/yardsim" run --yard small --demand 40 --seed 4 "${common[@]}" --external 3 --json >"$dir/summary.json"
wait $vehicle
cat "$dir/vehicle.out"
grep -q '"result":"completed"' "$dir/summary.json"
grep -q "exited" "$dir/vehicle.out"
grep -q "run over" "$dir/vehicle.out"
