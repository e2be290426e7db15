#!/usr/bin/env bash
# Chaos matrix, in one process: yards x drop rates x seeds x policies, each run with messages
# dropped (plus 5 % duplicated, 10 % reordered, 5 % delayed by 2 ticks when the rate is not 0)
# above the Bus, compared with the same run without faults. Prints one Markdown row per yard,
# rate and policy: runs, collisions, capacity violations, failed runs (facility failure or
# gridlock; in brackets without faults), throughput
# relative to the fault-free run, and how many traces equal the fault-free trace.
#
#   deploy/chaos.sh [--yards "small medium large"] [--rates "0 0.1 0.3"] [--seeds N]
#                   [--first-seed S] [--policies "isolated orchestrated"]
# YARD_BIN names the build directory (default: build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${YARD_BIN:-$here/../build}
yards="small medium large" rates="0 0.1 0.3" seeds=3 first=101 policies="isolated orchestrated"
while (($#)); do
  case $1 in
    --yards) yards=$2; shift 2 ;;
    --rates) rates=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --first-seed) first=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "chaos: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $seeds =~ ^[1-9][0-9]*$ ]] || { echo "chaos: --seeds must be a positive number" >&2; exit 2; }
[ -x "$bin/yardsim/yardsim" ] || { echo "chaos: $bin/yardsim/yardsim not built (run deploy/setup.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
demand_of() { case $1 in small) echo 80 ;; medium) echo 160 ;; large) echo 225 ;; *) echo 100 ;; esac; }

echo "| yard | demand | policy | drop | runs | collisions | capacity violations | failed runs (fault-free) | throughput vs fault-free | traces equal | dropped samples |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
for yard in $yards; do
  demand=$(demand_of "$yard")
  for policy in $policies; do
    for ((s = first; s < first + seeds; ++s)); do
      "$bin/yardsim/yardsim" run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$s" --json \
        --trace "$work/clean-$s.jsonl" >"$work/clean-$s.json"
    done
    for rate in $rates; do
      faults=()
      if [ "$rate" != 0 ]; then
        faults=(--drop "$rate" --duplicate 0.05 --reorder 0.1 --delay 2 --delay-share 0.05)
      fi
      for ((s = first; s < first + seeds; ++s)); do
        "$bin/yardsim/yardsim" run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$s" --json \
          --trace "$work/chaos-$s.jsonl" --fault-seed "$s" "${faults[@]}" >"$work/chaos-$s.json"
        if cmp -s "$work/clean-$s.jsonl" "$work/chaos-$s.jsonl"; then echo same; else echo differs; fi \
          >"$work/equal-$s"
      done
      python3 - "$work" "$first" "$seeds" "$yard" "$demand" "$policy" "$rate" <<'PY'
import json, sys
work, first, seeds, yard, demand, policy, rate = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), *sys.argv[4:]
runs = collisions = violations = failures = clean_failures = equal = dropped = 0
clean_tp = chaos_tp = 0.0
for s in range(first, first + seeds):
    clean = json.load(open(f"{work}/clean-{s}.json"))
    chaos = json.load(open(f"{work}/chaos-{s}.json"))
    runs += 1
    collisions += chaos["collisions"]
    violations += chaos["capacity_violations"]
    failures += chaos["result"] != "completed"
    clean_failures += clean["result"] != "completed"
    clean_tp += clean["throughput_window"]
    chaos_tp += chaos["throughput_window"]
    equal += open(f"{work}/equal-{s}").read().strip() == "same"
    dropped += chaos.get("faults", {}).get("dropped", 0)
relative = f"{100.0 * chaos_tp / clean_tp:.1f} %" if clean_tp > 0 else "n/a"
print(f"| {yard} | {demand} | {policy} | {float(rate) * 100:.0f} % | {runs} | {collisions} | {violations} | "
      f"{failures} ({clean_failures}) | {relative} | {equal} of {runs} | {dropped} |")
PY
    done
  done
done
