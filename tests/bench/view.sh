#!/usr/bin/env bash
# What a live yard-view costs the run it watches: the same run of separate processes
# (deploy/run-local.sh) without and with a yard-view joined to it, over each vendor, inside a
# private network namespace, each pair --reps times. Prints one Markdown row per vendor, view
# and repetition: lockstep tick p50 and p99 as yardsim measures them, the run's wall time,
# whether its trace equals the in-process run's, and how far the view had got when the run
# ended (its newest tick, against the run's last).
#
#   tests/bench/view.sh [--yard medium] [--demand 160] [--seed 1] [--hosts 3] [--reps 2]
#                       [--vendors "cyclonedds fastdds"]
# YARD_BIN names the build directory (default: build). Needs root (unshare -n).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
export YARD_BIN=${YARD_BIN:-$src/build}
yard=medium demand=160 seed=1 hosts=3 reps=2 vendors="cyclonedds fastdds"
while (($#)); do
  case $1 in
    --yard) yard=$2; shift 2 ;;
    --demand) demand=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --hosts) hosts=$2; shift 2 ;;
    --reps) reps=$2; shift 2 ;;
    --vendors) vendors=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "view: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ "${YARD_IN_NAMESPACE:-}" != 1 ]; then
  exec env YARD_IN_NAMESPACE=1 "$src/tests/transport/netns-run.sh" "$0" --yard "$yard" --demand "$demand" \
    --seed "$seed" --hosts "$hosts" --reps "$reps" --vendors "$vendors"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"; pkill -P $$ 2>/dev/null || true' EXIT
"$YARD_BIN/yardsim/yardsim" run --yard "$yard" --demand "$demand" --seed "$seed" --policy orchestrated \
  --trace "$work/in.jsonl" >/dev/null
echo "| vendor | yard-view | rep | tick p50 ms | tick p99 ms | wall s | trace | view's newest tick at the end |"
echo "|---|---|---|---|---|---|---|---|"
for vendor in $vendors; do
  for rep in $(seq 1 "$reps"); do
    for mode in without with; do
      view_pid=
      if [ "$mode" = with ]; then
        "$YARD_BIN/view/yard-view" --port 0 --transport "$vendor" --profile "$src/deploy/dds/$vendor-loopback.xml" \
          >"$work/view.out" 2>"$work/view.err" &
        view_pid=$!
      fi
      start=$EPOCHREALTIME
      "$src/deploy/run-local.sh" --yard "$yard" --demand "$demand" --seed "$seed" --policy orchestrated \
        --hosts "$hosts" --vendor "$vendor" --trace "$work/dds.jsonl" --json --logs "$work/logs" >"$work/summary.json"
      wall=$(python3 -c "import sys,time; print(f'{time.time() - float(sys.argv[1]):.1f}')" "$start")
      newest=-
      if [ -n "$view_pid" ]; then
        url=$(grep -o 'http://[0-9.]*:[0-9]*' "$work/view.out")
        newest=$(curl -s "$url/api/run" | python3 -c 'import json,sys; print(json.load(sys.stdin)["newest"])')
        kill "$view_pid"
        wait "$view_pid" 2>/dev/null || true
      fi
      same=identical
      cmp -s "$work/in.jsonl" "$work/dds.jsonl" || same=DIFFERS
      python3 - "$work/summary.json" "$vendor" "$mode" "$rep" "$wall" "$same" "$newest" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
vendor, mode, rep, wall, same, newest = sys.argv[2:]
print(f"| {vendor} | {mode} | {rep} | {s['tick_p50_ms']:.2f} | {s['tick_p99_ms']:.2f} | {wall} | {same} | {newest} of {s['end_tick']} |")
PY
    done
  done
done
