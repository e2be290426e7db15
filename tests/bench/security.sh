#!/usr/bin/env bash
# What DDS Security costs: the same run of separate processes (deploy/run-local.sh) plain and
# secured (deploy/security/make-pki.sh), over each vendor, inside a private network namespace.
# Prints one Markdown row per vendor and mode: lockstep tick p50 and p99 as yardsim measures
# them, the run's wall time, and whether its trace equals the in-process run's.
#
#   tests/bench/security.sh [--yard small] [--demand 60] [--seed 8] [--hosts 3] [--vendors "cyclonedds fastdds"]
# YARD_BIN names the build directory (default: build). Needs root (unshare -n).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
src=$(cd "$here/../.." && pwd)
export YARD_BIN=${YARD_BIN:-$src/build}
yard=small demand=60 seed=8 hosts=3 vendors="cyclonedds fastdds"
while (($#)); do
  case $1 in
    --yard) yard=$2; shift 2 ;;
    --demand) demand=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --hosts) hosts=$2; shift 2 ;;
    --vendors) vendors=$2; shift 2 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "security: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
if [ "${YARD_IN_NAMESPACE:-}" != 1 ]; then
  exec env YARD_IN_NAMESPACE=1 "$src/tests/transport/netns-run.sh" "$0" --yard "$yard" --demand "$demand" \
    --seed "$seed" --hosts "$hosts" --vendors "$vendors"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$src/deploy/security/make-pki.sh" "$work/pki" --hosts "$hosts" >/dev/null
"$YARD_BIN/yardsim/yardsim" run --yard "$yard" --demand "$demand" --seed "$seed" --policy orchestrated \
  --trace "$work/in.jsonl" >/dev/null
echo "| vendor | mode | tick p50 ms | tick p99 ms | wall s | trace |"
echo "|---|---|---|---|---|---|"
for vendor in $vendors; do
  for mode in plain secured; do
    security=()
    [ "$mode" = secured ] && security=(--security "$work/pki")
    start=$EPOCHREALTIME
    "$src/deploy/run-local.sh" --yard "$yard" --demand "$demand" --seed "$seed" --policy orchestrated \
      --hosts "$hosts" --vendor "$vendor" "${security[@]}" --trace "$work/$mode.jsonl" --json \
      --logs "$work/logs-$vendor-$mode" >"$work/summary.json"
    same=identical
    cmp -s "$work/in.jsonl" "$work/$mode.jsonl" || same=DIFFERS
    python3 - "$work/summary.json" "$vendor" "$mode" "$start" "$same" <<'PY'
import json, sys, time
s = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {sys.argv[3]} | {s['tick_p50_ms']:.2f} | {s['tick_p99_ms']:.2f} | {time.time() - float(sys.argv[4]):.0f} | {sys.argv[5]} |")
PY
  done
done
