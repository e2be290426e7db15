#!/usr/bin/env bash
# One yard-agent process per vehicle, as on vehicle computers: the run in one process first (for
# its trace and its arrival count), then the same run with every arrival's agent a process and
# DDS participant of its own (deploy/run-local.sh --per-vehicle N --hosts 0: each started shortly
# before its arrival, ending after it left), inside a private network namespace. Prints one
# Markdown row: agents in all and the most alive at once (sampled every second), the seconds
# until the first participants had matched each other, the seconds yardsim waited for an
# arriving vehicle's agent, lockstep tick p50 and p99 as yardsim measures them (waits for
# agents not counted), the run's wall time, the agents' memory (the largest VmRSS each
# reached, and its PSS then: what each more agent adds on a machine that runs many), and
# whether the trace equals the in-process run's.
#
#   tests/bench/per-vehicle.sh [--yard small] [--demand 40] [--seed 1] [--policy orchestrated]
#                              [--vendor cyclonedds] [--profile deploy/dds/cyclonedds-crowded.xml]
# --profile gives every process of the DDS run that Cyclone DDS profile (YARD_CYCLONEDDS_PROFILE).
# YARD_BIN names the build directory (default: build). Needs root (unshare -n).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
export YARD_BIN=${YARD_BIN:-$src/build}
yard=small demand=40 seed=1 policy=orchestrated vendor=cyclonedds
while (($#)); do
  case $1 in
    --yard) yard=$2; shift 2 ;;
    --demand) demand=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --policy) policy=$2; shift 2 ;;
    --vendor) vendor=$2; shift 2 ;;
    --profile) export YARD_CYCLONEDDS_PROFILE; YARD_CYCLONEDDS_PROFILE=$(realpath "$2"); shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "per-vehicle: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ "${YARD_IN_NAMESPACE:-}" != 1 ]; then
  exec env YARD_IN_NAMESPACE=1 "$src/tests/transport/netns-run.sh" "$0" --yard "$yard" --demand "$demand" \
    --seed "$seed" --policy "$policy" --vendor "$vendor"
fi
work=$(mktemp -d)
sampler=""
trap '[ -n "$sampler" ] && kill "$sampler" 2>/dev/null; rm -rf "$work"' EXIT
scenario=(--yard "$yard" --demand "$demand" --seed "$seed" --policy "$policy")
"$YARD_BIN/yardsim/yardsim" run "${scenario[@]}" --trace "$work/in.jsonl" --json >"$work/in.json"
arrivals=$(python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["arrivals"])' "$work/in.json")

# Every second, each vehicle agent's resident and proportional set sizes (kB), one line each.
sample_memory() {
  while sleep 1; do
    echo "#"  # one round
    for pid in $(pgrep -f 'yard-agent .*--vehicle ' || true); do
      awk -v pid="$pid" '/^Rss:/ { rss = $2 } /^Pss:/ { pss = $2 } END { if (rss) print pid, rss, pss }' \
        "/proc/$pid/smaps_rollup" 2>/dev/null || true
    done
  done
}
sample_memory >"$work/memory.txt" &
sampler=$!
start=$EPOCHREALTIME
"$src/deploy/run-local.sh" "${scenario[@]}" --vendor "$vendor" --per-vehicle "$arrivals" --hosts 0 \
  --trace "$work/dds.jsonl" --json --logs "$work/logs" >"$work/dds.json"
wall=$(echo "$EPOCHREALTIME - $start" | bc)
kill "$sampler"
sampler=""
same=identical
cmp -s "$work/in.jsonl" "$work/dds.jsonl" || same=DIFFERS
python3 - "$work" "$arrivals" "$wall" "$same" "$vendor" <<'PY'
import json, statistics, sys
work, arrivals, wall, same, vendor = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4], sys.argv[5]
s = json.load(open(f"{work}/dds.json"))
peak = {}  # pid -> (rss, pss) at its largest rss
at_once = [0]  # agents alive in each round of samples
for line in open(f"{work}/memory.txt"):
    if line.startswith("#"):
        at_once.append(0)
        continue
    at_once[-1] += 1
    pid, rss, pss = line.split()
    if int(rss) > peak.get(pid, (0, 0))[0]:
        peak[pid] = (int(rss), int(pss))
rss = sorted(r for r, _ in peak.values()) or [0]
pss = sorted(p for _, p in peak.values()) or [0]
print("| vendor | agents in all / at once (most) | matched after | waited for arrivals' agents | tick p50 | tick p99 "
      "| whole run | agent RSS median / max | agent PSS median | trace |")
print("|---|---|---|---|---|---|---|---|---|---|")
print(f"| {vendor} | {arrivals} / {max(at_once)} | {s['join_s']:.1f} s | {s.get('roster_wait_s', 0):.1f} s "
      f"| {s['tick_p50_ms']:.2f} ms | {s['tick_p99_ms']:.2f} ms | {wall:.0f} s "
      f"| {statistics.median(rss) / 1024:.1f} / {rss[-1] / 1024:.1f} MB | {statistics.median(pss) / 1024:.1f} MB | {same} |")
PY
