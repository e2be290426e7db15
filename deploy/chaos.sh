#!/usr/bin/env bash
# Chaos matrix, in one process: yards x drop rates x seeds x policies, each run with messages
# dropped (plus 5 % duplicated, 10 % reordered, 5 % delayed by 2 ticks when the rate is not 0)
# above the Bus, compared with the same run without faults. Prints one Markdown row per yard,
# rate and policy: runs, collisions, capacity violations, failed runs (facility failure,
# gridlock, or the run stopping with an error; in brackets without faults), throughput
# relative to the fault-free run, and how many traces equal the fault-free trace. Below the
# table, every faulty run that failed or whose trace differs, with the command that repeats it.
#
# Each faulty run draws its own fault seed: the first is random unless --fault-seed S gives
# it, the others follow it, and the first line printed names it so that a run can be repeated.
#
#   deploy/chaos.sh [--yards "small medium large"] [--rates "0 0.1 0.3"] [--seeds N]
#                   [--first-seed S] [--policies "isolated orchestrated adaptive"]
#                   [--fault-seed S] [--jobs N]
# YARD_BIN names the build directory (default: build). Exits 1 when a faulty run failed or
# its trace differs from the fault-free one.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${YARD_BIN:-$here/../build}
yards="small medium large" rates="0 0.1 0.3" seeds=3 first=101 policies="isolated orchestrated adaptive"
fault_first=$(( $(od -An -N4 -tu4 /dev/urandom) % 1000000000 + 1 )) jobs=$(nproc)
while (($#)); do
  case $1 in
    --yards) yards=$2; shift 2 ;;
    --rates) rates=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --first-seed) first=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    --fault-seed) fault_first=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "chaos: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
for n in "$seeds" "$jobs" "$fault_first"; do
  [[ $n =~ ^[1-9][0-9]*$ ]] || { echo "chaos: --seeds, --jobs and --fault-seed take positive numbers" >&2; exit 2; }
done
[ -x "$bin/yardsim/yardsim" ] || { echo "chaos: $bin/yardsim/yardsim not built (run deploy/setup.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
demand_of() { case $1 in small) echo 80 ;; medium) echo 160 ;; large) echo 225 ;; *) echo 100 ;; esac; }
faults_of() {
  [ "$1" = 0 ] || echo "--drop $1 --duplicate 0.05 --reorder 0.1 --delay 2 --delay-share 0.05"
}

# One run: writes NAME.json (the summary, or {"error": ...} when yardsim stopped with one)
# and NAME.jsonl (the trace).
run_one() {
  local name=$1
  shift
  if ! "$bin/yardsim/yardsim" run "$@" --json --trace "$work/$name.jsonl" >"$work/$name.json" 2>"$work/$name.err"; then
    python3 -c 'import json, sys; print(json.dumps({"error": open(sys.argv[1]).read().strip()[-300:]}))' \
      "$work/$name.err" >"$work/$name.json"
  fi
}
throttle() { while (($(jobs -rp | wc -l) >= jobs)); do wait -n || true; done; }

# Every run of the matrix, in one order, so that fault seeds do not depend on --jobs.
fault_seed=$fault_first
: >"$work/cells"
for yard in $yards; do
  demand=$(demand_of "$yard")
  for policy in $policies; do
    for ((s = first; s < first + seeds; ++s)); do
      throttle
      run_one "clean-$yard-$policy-$s" --yard "$yard" --demand "$demand" --policy "$policy" --seed "$s" &
    done
    for rate in $rates; do
      echo "$yard $demand $policy $rate $fault_seed" >>"$work/cells"
      for ((s = first; s < first + seeds; ++s)); do
        throttle
        # shellcheck disable=SC2046 # the fault options are words
        run_one "chaos-$yard-$policy-$rate-$s" --yard "$yard" --demand "$demand" --policy "$policy" --seed "$s" \
          --fault-seed "$fault_seed" $(faults_of "$rate") &
        fault_seed=$((fault_seed + 1))
      done
    done
  done
done
wait

echo "fault seeds $fault_first to $((fault_seed - 1)) (--fault-seed $fault_first repeats them)"
echo
python3 - "$work" "$first" "$seeds" <<'PY'
import json, os, sys
work, first, seeds = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
def load(name):
    return json.load(open(f"{work}/{name}.json"))
def same_trace(a, b):
    pa, pb = f"{work}/{a}.jsonl", f"{work}/{b}.jsonl"
    return os.path.exists(pa) and os.path.exists(pb) and open(pa, "rb").read() == open(pb, "rb").read()
def failed(summary):
    return "error" in summary or summary["result"] != "completed"
print("| yard | demand | policy | drop | runs | collisions | capacity violations | failed runs (fault-free) "
      "| throughput vs fault-free | traces equal | dropped samples |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
bad = []
for line in open(f"{work}/cells"):
    yard, demand, policy, rate, fault_seed = line.split()
    runs = collisions = violations = failures = clean_failures = equal = dropped = 0
    clean_tp = chaos_tp = 0.0
    for i, s in enumerate(range(first, first + seeds)):
        clean_name, chaos_name = f"clean-{yard}-{policy}-{s}", f"chaos-{yard}-{policy}-{rate}-{s}"
        clean, chaos = load(clean_name), load(chaos_name)
        runs += 1
        clean_failures += failed(clean)
        clean_tp += clean.get("throughput_window", 0.0)
        if "error" in chaos:
            failures += 1
        else:
            collisions += chaos["collisions"]
            violations += chaos["capacity_violations"]
            failures += chaos["result"] != "completed"
            chaos_tp += chaos["throughput_window"]
            dropped += chaos.get("faults", {}).get("dropped", 0)
        same = same_trace(clean_name, chaos_name)
        equal += same
        if not same or (failed(chaos) and not failed(clean)):
            why = chaos.get("error", chaos.get("result", "")) if failed(chaos) else "trace differs"
            faults = "" if rate == "0" else f" --drop {rate} --duplicate 0.05 --reorder 0.1 --delay 2 --delay-share 0.05"
            bad.append(f"- `yardsim run --yard {yard} --demand {demand} --policy {policy} --seed {s} "
                       f"--fault-seed {int(fault_seed) + i}{faults}`: {why}")
    relative = f"{100.0 * chaos_tp / clean_tp:.1f} %" if clean_tp > 0 else "n/a"
    print(f"| {yard} | {demand} | {policy} | {float(rate) * 100:.0f} % | {runs} | {collisions} | {violations} | "
          f"{failures} ({clean_failures}) | {relative} | {equal} of {runs} | {dropped} |")
if bad:
    print(f"\n{len(bad)} faulty run(s) failed or differ from the fault-free run:")
    print("\n".join(bad))
sys.exit(1 if bad else 0)
PY
