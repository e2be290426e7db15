#!/bin/bash
# outside-reader.sh BUILD_DIR SOURCE_DIR: builds tests/outside-reader (a Cyclone DDS reader and
# a Fast DDS reader generated from idl/yard.idl alone by idlc and by fastddsgen at its default
# options, linked against nothing of the project) into a scratch folder, starts both once a
# run over mixed vendors is live, and checks what they decoded against the run's trace
# (tests/transport/outside_check.py). Runs inside the caller's network namespace.
set -euo pipefail
build=$(realpath "$1") src=$(realpath "$2")
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
cmake -S "$src/tests/outside-reader" -B "$dir/readers" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DYARD_IDL="$src/idl/yard.idl" >/dev/null
cmake --build "$dir/readers" >/dev/null

yard=small seed=11 demand=30 policy=orchestrated policy_code=1 domain=5
YARD_BIN=$build "$src/deploy/run-local.sh" --yard $yard --demand $demand --policy $policy --seed $seed --hosts 2 \
  --vendor mixed --domain $domain --trace "$dir/run.jsonl" --json --logs "$dir/logs" >"$dir/summary.json" &
run=$!
# Join while the run is live, as a monitor would: once both agent hosts have joined it.
for _ in $(seq 300); do
  [ "$(cat "$dir"/logs/agent-*.log 2>/dev/null | grep -c 'serving vehicles')" -ge 2 ] && break
  kill -0 $run 2>/dev/null || break
  sleep 0.1
done
CYCLONEDDS_URI="file://$src/deploy/dds/cyclonedds-loopback.xml" \
  "$dir/readers/cyclonedds-reader" $domain 240 >"$dir/cyclonedds.out" 2>"$dir/cyclonedds.err" &
cyclone=$!
"$dir/readers/fastdds-reader" $domain 240 >"$dir/fastdds.out" 2>"$dir/fastdds.err" &
fast=$!
status=0
wait $run || { echo "outside-reader: the run failed" >&2; cat "$dir"/logs/*.log >&2; status=1; }
wait $cyclone || { echo "outside-reader: the Cyclone DDS reader failed" >&2; cat "$dir/cyclonedds.err" >&2; status=1; }
wait $fast || { echo "outside-reader: the Fast DDS reader failed" >&2; cat "$dir/fastdds.err" >&2; status=1; }
((status == 0)) || exit 1
grep -q '"result":"completed"' "$dir/summary.json"
python3 "$src/tests/transport/outside_check.py" "$dir/run.jsonl" $yard $seed $demand $policy_code \
  "$dir/cyclonedds.out" "$dir/fastdds.out"
