#!/bin/bash
# plan.sh BUILD_DIR SOURCE_DIR: `yardsim plan` on a preset and on a generated yard file gives
# the run summary's keys with sane values; bad input is refused with a reason; its forecast
# of an overloaded cell is within 10 % of the mean of 12 simulated runs, for the window and
# the drain throughput, under each gated policy, and so is that of two generated yards under
# adaptive and one under orchestrated-metered; and `yardsim size` recommends a yard that
# simulation confirms, or says by how much a target nothing reaches falls short.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
yardsim=$build/yardsim/yardsim

"$yardsim" plan --yard medium --demand 225 --policy orchestrated --json >"$dir/medium.json"
"$yardsim" yard generate --seed 9 --out "$dir/g9.yaml"
"$yardsim" plan --yard "$dir/g9.yaml" --demand 90 --policy adaptive --json >"$dir/g9.json"
"$yardsim" plan --yard small --demand 100 >"$dir/small.txt"
grep -q "bottleneck: charging, bound 14.00 veh/h" "$dir/small.txt" || { cat "$dir/small.txt" >&2; exit 1; }
python3 - "$dir" <<'PY'
import json, sys
d = sys.argv[1]
m = json.load(open(f"{d}/medium.json"))
g = json.load(open(f"{d}/g9.json"))
for f in (m, g):
    for key in ("throughput_window", "throughput_drain", "bottleneck", "bound_per_hour", "failure_risk", "utilization"):
        assert key in f, key
    assert 0 < f["throughput_window"] <= f["bound_per_hour"], f
    assert 0 < f["throughput_drain"] <= f["bound_per_hour"], f
assert m["bottleneck"] == "charging" and m["bound_per_hour"] == 28.0, m
assert m["load"] > 1.5 and 0.2 < m["failure_risk"] < 1.0, m
assert g["failure_risk"] == 0.0, g
assert set(m["utilization"]) == {"charging", "inspection", "cleaning", "loading", "parking"}, m
PY

refused() {  # refused "reason" command...: the command fails and says why
  local reason=$1; shift
  if "$@" >"$dir/out" 2>"$dir/err"; then echo "accepted: $*" >&2; exit 1; fi
  grep -q -- "$reason" "$dir/err" || { echo "no [$reason] in:" >&2; cat "$dir/err" >&2; exit 1; }
}
refused "unknown policy \[fast\]" "$yardsim" plan --yard small --demand 60 --policy fast
refused "no-such.yaml" "$yardsim" plan --yard no-such.yaml --demand 60
refused "demand" "$yardsim" plan --yard small --demand -4
refused "demand" "$yardsim" plan --yard small

# within_a_tenth NAME YARD DEMAND POLICY: the forecast of the cell against 12 simulated runs.
within_a_tenth() {
  local name=$1 yard=$2 demand=$3 policy=$4
  "$yardsim" experiment --out "$dir/$name" --yards "$yard" --demands "$demand" --policies "$policy" --seeds 12 \
    --jobs 2 --quiet --no-plots
  "$yardsim" plan --yard "$yard" --demand "$demand" --policy "$policy" --json >"$dir/$name.json"
  python3 - "$dir/$name/summary.csv" "$dir/$name.json" "$name" <<'PY'
import csv, json, sys
row = next(csv.DictReader(open(sys.argv[1])))
plan = json.load(open(sys.argv[2]))
for key in ("window", "drain"):
    sim = float(row[f"throughput_{key}_mean"])
    error = (plan[f"throughput_{key}"] - sim) / sim
    print(f"{sys.argv[3]} {key}: simulated {sim:.2f}, planned {plan[f'throughput_{key}']:.2f}, {100 * error:+.1f} %")
    assert abs(error) <= 0.10, key
PY
}
for policy in orchestrated-metered adaptive; do within_a_tenth "small-100-$policy" small 100 $policy; done
# Generated yards under adaptive: cleaning almost as tight as charging at 1.5 times the
# bound, where vehicles charged early must go first at the other kinds; and a yard whose
# 3 loading bays get vehicles almost as fast as they serve them in the window, where
# vehicles wait for loading at random.
"$yardsim" yard generate --seed 40 --out "$dir/g40.yaml"
"$yardsim" yard generate --seed 17 --out "$dir/g17.yaml"
within_a_tenth g40-120-adaptive "$dir/g40.yaml" 120 adaptive
within_a_tenth g17-45-adaptive "$dir/g17.yaml" 45 adaptive
# And under the metered gate at 1.5 times the bound, where a wait at charging would leave
# its bays idle while the gate holds the yard at its parking.
"$yardsim" yard generate --seed 25 --out "$dir/g25.yaml"
within_a_tenth g25-45-metered "$dir/g25.yaml" 45 orchestrated-metered
"$yardsim" size --yard small --demand 100 --policy adaptive --drain 13 --seeds 4 --out "$dir/sized.yaml" \
  2>"$dir/size.err"
cat "$dir/size.err"
grep -q "recommended: the yard below meets the target" "$dir/size.err"
"$yardsim" yard show "$dir/sized.yaml" >"$dir/sized.txt"
charging=$(sed -n 's/.*capacity by kind: charging \([0-9]*\).*/\1/p' "$dir/sized.txt")
[ "$charging" -gt 14 ] || { echo "sizing added no charging bay: $charging" >&2; exit 1; }
python3 - "$dir/size.err" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
drain = float(re.findall(r"simulated \(4 seeds\): window [0-9.]+ ± [0-9.]+ veh/h, drain ([0-9.]+)", text)[-1])
assert drain >= 13.0, drain
PY
rc=0
"$yardsim" size --yard small --demand 100 --throughput 40 --seeds 2 >"$dir/unmet.yaml" 2>"$dir/unmet.err" || rc=$?
[ "$rc" = 3 ] || { echo "an unreachable target exited $rc, not 3" >&2; exit 1; }
grep -q "falls short by" "$dir/unmet.err" && grep -q "window throughput [0-9.]* of 40.00 veh/h" "$dir/unmet.err"
"$yardsim" yard show "$dir/unmet.yaml" >/dev/null
refused "give --throughput, --drain or both" "$yardsim" size --yard small --demand 100
echo "plan: ok"
