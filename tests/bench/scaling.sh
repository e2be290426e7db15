#!/usr/bin/env bash
# How the adaptive policy's cost grows with the yard: generated yards of 1x, 2x and 4x the
# large preset's bays (charging 42, inspection 40, cleaning 40, loading 68, parking 90 at 1x;
# a one-way ring with four cross lanes and bay blocks four deep) at 340 times the factor
# vehicles, seed 1. Prints one Markdown row per factor: bays,
# demand, mean vehicles present and mean path length of a vehicle on the road (from the
# recorded run), plan p50 / p99 / longest of every tick as the run planned it and with every
# vehicle on the road re-planned (bench_replan's BM_AdaptiveEveryTick and
# BM_AdaptiveEveryTickRoadReplanned, on one core), and the in-process run's wall time and result.
#
#   tests/bench/scaling.sh [--factors "1 2 4"] [--seed N]
# YARD_BIN names the build directory (default: build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${YARD_BIN:-$here/../../build}
factors="1 2 4" seed=1
while (($#)); do
  case $1 in
    --factors) factors=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "scaling: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
for tool in yardsim/yardsim tests/bench/bench_replan; do
  [ -x "$bin/$tool" ] || { echo "scaling: $bin/$tool not built (benchmarks on: -DYARD_BUILD_BENCHMARKS=ON)" >&2; exit 2; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# Stations of each kind and bays per station: the large preset's bays, scaled. The generator
# allows 8 stations of a kind and 40 bays a station, so 4x doubles both, and its parking is
# 320 bays instead of 360.
layout() {
  case $1 in
    1) echo "charging=3:14 inspection=4:10 cleaning=4:10 loading=4:17 parking=3:30" ;;
    2) echo "charging=6:14 inspection=8:10 cleaning=8:10 loading=8:17 parking=6:30" ;;
    4) echo "charging=6:28 inspection=8:20 cleaning=8:20 loading=8:34 parking=8:40" ;;
    *) echo "scaling: factor $1 has no layout (1, 2 or 4)" >&2; exit 2 ;;
  esac
}

echo "| factor | bays | demand | vehicles present (mean) | path length (mean, cells) | plan p50 / p99 / max (ms) | road re-planned p50 / p99 / max (ms) | in-process run (s) | result |"
echo "|---|---|---|---|---|---|---|---|---|"
for f in $factors; do
  args=() bays=0
  for entry in $(layout "$f"); do
    kind=${entry%%=*} counts=${entry#*=}
    args+=(--stations "$kind=${counts%%:*}" --capacity "$kind=${counts#*:}")
    bays=$((bays + ${counts%%:*} * ${counts#*:}))
  done
  yard_file="$work/scaled-$f.yaml"
  # Deep bay blocks and every cross lane keep the ring short enough for the planner's horizon.
  "$bin/yardsim/yardsim" yard generate --seed "$seed" --depth 4 --lanes 4 --name "scaled-$f" "${args[@]}" \
    --out "$yard_file"
  demand=$((340 * f))
  YARD_BENCH_YARD=$yard_file YARD_BENCH_DEMAND=$demand taskset -c 0 "$bin/tests/bench/bench_replan" \
    --benchmark_filter='^BM_AdaptiveEveryTick' --benchmark_format=json >"$work/bench-$f.json" 2>/dev/null
  start=$(date +%s.%N)
  "$bin/yardsim/yardsim" run --yard "$yard_file" --demand "$demand" --policy adaptive --seed "$seed" --json \
    >"$work/run-$f.json"
  end=$(date +%s.%N)
  python3 - "$work/bench-$f.json" "$work/run-$f.json" "$f" "$bays" "$demand" "$start" "$end" <<'PY'
import json, sys
bench_file, run_file, f, bays, demand, start, end = sys.argv[1:]
benches = {b["name"].split("/")[0]: b for b in json.load(open(bench_file))["benchmarks"]}
run = json.load(open(run_file))
def times(b):
    return f"{b['p50_us'] / 1000:.2f} / {b['p99_us'] / 1000:.2f} / {b['max_us'] / 1000:.2f}"
b, road = benches["BM_AdaptiveEveryTick"], benches["BM_AdaptiveEveryTickRoadReplanned"]
print(f"| {f}x | {bays} | {demand} | {b['vehicles_mean']:.0f} | {b['path_mean']:.1f} | {times(b)} | {times(road)} | "
      f"{float(end) - float(start):.1f} | {run['result']} |")
PY
done
