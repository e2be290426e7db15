#!/usr/bin/env bash
# The DDS vendors side by side: the same run of separate processes (deploy/run-local.sh) over
# each vendor in turn, inside a private network namespace. Prints one Markdown row per vendor
# and repetition: lockstep tick p50 and p99 as yardsim measures them, each against the first
# vendor's median of the same scenario, the time every participant took to match, the run's
# wall time, and whether its trace equals the in-process run's.
#
#   tests/bench/vendors.sh [--yard small] [--demand 60] [--seed 8123] [--hosts 3] [--policy orchestrated]
#                          [--runs 2] [--vendors "cyclonedds fastdds mixed"]
# YARD_BIN names the build directory (default: build); YARD_CYCLONEDDS_PROFILE and
# YARD_FASTDDS_PROFILE replace a vendor's loopback profile, as for run-local. Needs root (unshare -n).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
export YARD_BIN=${YARD_BIN:-$src/build}
yard=small demand=60 seed=8123 hosts=3 policy=orchestrated runs=2 vendors="cyclonedds fastdds mixed"
while (($#)); do
  case $1 in
    --yard) yard=$2; shift 2 ;;
    --demand) demand=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --hosts) hosts=$2; shift 2 ;;
    --policy) policy=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --vendors) vendors=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "vendors: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $runs =~ ^[1-9][0-9]*$ ]] || { echo "vendors: --runs must be a positive number" >&2; exit 2; }
if [ "${YARD_IN_NAMESPACE:-}" != 1 ]; then
  exec env YARD_IN_NAMESPACE=1 "$src/tests/transport/netns-run.sh" "$0" --yard "$yard" --demand "$demand" \
    --seed "$seed" --hosts "$hosts" --policy "$policy" --runs "$runs" --vendors "$vendors"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$YARD_BIN/yardsim/yardsim" run --yard "$yard" --demand "$demand" --seed "$seed" --policy "$policy" \
  --trace "$work/in.jsonl" >/dev/null
for vendor in $vendors; do
  for ((i = 1; i <= runs; i++)); do
    start=$EPOCHREALTIME
    "$src/deploy/run-local.sh" --yard "$yard" --demand "$demand" --seed "$seed" --policy "$policy" \
      --hosts "$hosts" --vendor "$vendor" --trace "$work/$vendor-$i.jsonl" --json \
      --logs "$work/logs-$vendor-$i" >"$work/$vendor-$i.json"
    same=identical
    cmp -s "$work/in.jsonl" "$work/$vendor-$i.jsonl" || same=DIFFERS
    printf '%s %s %s\n' "$vendor" "$(echo "$EPOCHREALTIME - $start" | bc)" "$same" >>"$work/runs.txt"
  done
done
python3 - "$work" <<'PY'
import json, statistics, sys
work = sys.argv[1]
runs = {}
for line in open(f"{work}/runs.txt"):
    vendor, wall, same = line.split()
    results = runs.setdefault(vendor, [])
    summary = json.load(open(f"{work}/{vendor}-{len(results) + 1}.json"))
    results.append((summary, float(wall), same))
first = next(iter(runs))
p50_0 = statistics.median(s["tick_p50_ms"] for s, _, _ in runs[first])
p99_0 = statistics.median(s["tick_p99_ms"] for s, _, _ in runs[first])
print(f"| vendor | tick p50 ms | x {first} | tick p99 ms | x {first} | matched after s | wall s | trace |")
print("|---|---|---|---|---|---|---|---|")
for vendor, results in runs.items():
    for s, wall, same in results:
        p50, p99 = s["tick_p50_ms"], s["tick_p99_ms"]
        print(f"| {vendor} | {p50:.2f} | {p50 / p50_0:.1f} | {p99:.2f} | {p99 / p99_0:.1f} | {s['join_s']:.2f} | {wall:.0f} | {same} |")
PY
