#!/bin/bash
# The model's choices one at a time: Eq. 1's four weights (orchestrated), the truncation of
# the charge-need distribution and the parking dwell (isolated and orchestrated), each at two
# values beside the default, on the high-demand cell of each preset. Prints a Markdown table
# of every variant against the default: failures, window and drain throughput with their 95 %
# intervals, and "moves" where the difference is larger than its own interval
# (sqrt(ci_a^2 + ci_b^2) for the throughputs; for failures, the two-proportion interval).
#
#   tests/bench/sensitivity.sh [--seeds N] [--jobs J] [--cells "small:100 medium:225 large:340"]
#                              [--yardsim build/yardsim/yardsim] [--out DIR]
set -euo pipefail
seeds=20 jobs=2 cells="small:100 medium:225 large:340" yardsim=build/yardsim/yardsim out=""
while [ $# -gt 0 ]; do
  case $1 in
    --seeds) seeds=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --cells) cells=$2; shift 2 ;;
    --yardsim) yardsim=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "sensitivity.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$yardsim" ] || { echo "sensitivity.sh: no yardsim at $yardsim (build first)" >&2; exit 2; }
[ -n "$out" ] || { out=$(mktemp -d); trap 'rm -rf "$out"' EXIT; }
mkdir -p "$out"

# name | policies | extra yardsim options
variants=(
  "default|isolated orchestrated|"
  "battery 0|orchestrated|priority.battery=0"
  "battery 120|orchestrated|priority.battery=120"
  "completed 0|orchestrated|priority.completed=0"
  "completed 40|orchestrated|priority.completed=40"
  "overtime 0|orchestrated|priority.overtime=0"
  "overtime 10|orchestrated|priority.overtime=10"
  "trust 0|orchestrated|priority.trust=0"
  "trust 3|orchestrated|priority.trust=3"
  "charge max 90 min|isolated orchestrated|--charge-max 90"
  "charge max 150 min|isolated orchestrated|--charge-max 150"
  "parking dwell 1 min|isolated orchestrated|--parking-dwell 1"
  "parking dwell 5 min|isolated orchestrated|--parking-dwell 5"
)

for i in "${!variants[@]}"; do
  IFS='|' read -r name policies extra <<<"${variants[$i]}"
  args=()
  if [[ $extra == priority.* ]]; then
    key=${extra#priority.}
    printf 'priority:\n  %s: %s\n' "${key%%=*}" "${key#*=}" >"$out/policy-$i.yaml"
    args=(--policy-file "$out/policy-$i.yaml")
  elif [ -n "$extra" ]; then
    read -r -a args <<<"$extra"
  fi
  for cell in $cells; do
    "$yardsim" experiment --out "$out/v$i-${cell/:/-}" --yards "${cell%%:*}" --demands "${cell#*:}" \
      --policies $policies --seeds "$seeds" --jobs "$jobs" --quiet --no-plots "${args[@]}"
  done
  echo "$name" >"$out/v$i.name"
done

python3 - "$out" "${#variants[@]}" <<'EOF'
import csv, glob, math, os, sys
out, count = sys.argv[1], int(sys.argv[2])
rows = {}
for i in range(count):
    name = open(f"{out}/v{i}.name").read().strip()
    for path in sorted(glob.glob(f"{out}/v{i}-*/summary.csv")):
        for r in csv.DictReader(open(path)):
            rows[(name, r["yard"], r["demand"], r["policy"])] = r
print("| choice | cell | policy | failures | window | vs default | drain | vs default |")
print("|---|---|---|---|---|---|---|---|")
def mean_ci(r, key):
    return float(r[f"throughput_{key}_mean"]), float(r[f"throughput_{key}_ci95"])
for (name, yard, demand, policy), r in rows.items():
    base = rows[("default", yard, demand, policy)]
    n, f, fb = int(r["runs"]), int(r["failures"]), int(base["failures"])
    cells = [name, f"{yard} {demand}", policy]
    p = (f + fb) / (2 * n)
    moved = name != "default" and abs(f - fb) / n > 1.96 * math.sqrt(max(p * (1 - p), 1e-12) * 2 / n)
    cells.append(f"{f}/{n}" + (" moves" if moved else ""))
    for key in ("window", "drain"):
        m, ci = mean_ci(r, key)
        bm, bci = mean_ci(base, key)
        cells.append(f"{m:.2f} ± {ci:.2f}")
        if name == "default":
            cells.append("")
        else:
            d = m - bm
            cells.append(f"{d:+.2f}" + (" moves" if abs(d) > math.sqrt(ci * ci + bci * bci) else ""))
    print("| " + " | ".join(cells) + " |")
EOF
