#!/usr/bin/env bash
# Chaos matrix over DDS, as separate processes: yards x UDP loss rates x seeds x policies.
# Each run is deploy/run-local.sh (yardsim, yard-station, K yard-agent hosts over --vendor)
# inside its own network namespace (profiles deploy/dds/cyclonedds-lossy.xml and
# fastdds-lossy.xml), where nftables drops the given share of every UDP datagram leaving any
# socket (this kernel has no netem), compared with the in-process run of
# the same seed. Prints one Markdown row per yard, rate and policy: runs, collisions, capacity
# violations, failed runs (in brackets: in process), throughput relative to in-process, traces
# equal, datagrams dropped, stalled ticks and the slowest run's wall time. Needs root (unshare, nft).
#
#   deploy/chaos-dds.sh [--yards "small"] [--rates "0 10 30"] [--seeds 2] [--first-seed 201]
#                       [--policies "isolated orchestrated"] [--hosts 3] [--vendor cyclonedds]
# YARD_BIN names the build directory (default: build).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${YARD_BIN:-$here/../build}
yards="small" rates="0 10 30" seeds=2 first=201 policies="isolated orchestrated" hosts=3 vendor=cyclonedds
while (($#)); do
  case $1 in
    --yards) yards=$2; shift 2 ;;
    --rates) rates=$2; shift 2 ;;
    --seeds) seeds=$2; shift 2 ;;
    --first-seed) first=$2; shift 2 ;;
    --policies) policies=$2; shift 2 ;;
    --hosts) hosts=$2; shift 2 ;;
    --vendor) vendor=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "chaos-dds: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ $seeds =~ ^[1-9][0-9]*$ ]] || { echo "chaos-dds: --seeds must be a positive number" >&2; exit 2; }
for rate in $rates; do
  [[ $rate =~ ^[0-9]+$ ]] && ((rate < 100)) || { echo "chaos-dds: a rate is a percentage 0-99, got [$rate]" >&2; exit 2; }
done
[ "$(id -u)" -eq 0 ] || { echo "chaos-dds: needs root for network namespaces and nftables" >&2; exit 2; }
[ -x "$bin/yardsim/yardsim" ] || { echo "chaos-dds: $bin/yardsim/yardsim not built (run deploy/setup.sh)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
demand_of() { case $1 in small) echo 80 ;; medium) echo 160 ;; large) echo 225 ;; *) echo 100 ;; esac; }
field() { python3 -c "import json,sys; j=json.load(open(sys.argv[1])); print(j$2)" "$1"; }

# One run in a private network namespace with RATE % of UDP datagrams dropped.
run_lossy() {
  local rate=$1 yard=$2 demand=$3 policy=$4 seed=$5 out=$6
  unshare -n bash -s "$rate" "$yard" "$demand" "$policy" "$seed" "$out" "$here" "$bin" "$hosts" "$vendor" <<'EOF'
set -euo pipefail
rate=$1 yard=$2 demand=$3 policy=$4 seed=$5 out=$6 here=$7 bin=$8 hosts=$9 vendor=${10}
ip link set lo up
ip link set lo multicast on
nft add table inet yard_chaos
nft add chain inet yard_chaos out '{ type filter hook output priority 0; }'
nft add rule inet yard_chaos out meta l4proto udp numgen random mod 100 '<' "$rate" counter drop
start=$(date +%s)
YARD_CYCLONEDDS_PROFILE=$here/dds/cyclonedds-lossy.xml YARD_FASTDDS_PROFILE=$here/dds/fastdds-lossy.xml YARD_BIN=$bin "$here/run-local.sh" --yard "$yard" --demand "$demand" --policy "$policy" --seed "$seed" \
  --hosts "$hosts" --vendor "$vendor" --trace "$out.jsonl" --json --logs "$out.logs" >"$out.json"
echo $(( $(date +%s) - start )) >"$out.seconds"
nft list ruleset | grep -o 'counter packets [0-9]*' | grep -o '[0-9]*$' >"$out.dropped"
EOF
}

echo "| yard | demand | policy | UDP loss | runs | collisions | capacity violations | failed runs (in process) | throughput vs in-process | traces equal | datagrams dropped | stalled ticks | slowest run |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for yard in $yards; do
  demand=$(demand_of "$yard")
  for policy in $policies; do
    for ((s = first; s < first + seeds; ++s)); do
      "$bin/yardsim/yardsim" run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$s" --json \
        --trace "$work/clean-$s.jsonl" >"$work/clean-$s.json"
    done
    for rate in $rates; do
      for ((s = first; s < first + seeds; ++s)); do
        out="$work/lossy-$rate-$s"
        if ! run_lossy "$rate" "$yard" "$demand" "$policy" "$s" "$out"; then
          echo "chaos-dds: $yard $policy seed $s at $rate % did not finish; logs:" >&2
          tail -n 3 "$out.logs"/*.log >&2 || true
          exit 1
        fi
        cmp -s "$out.jsonl" "$work/clean-$s.jsonl" && echo equal >"$out.equal"
      done
      python3 - "$work" "$yard" "$demand" "$policy" "$rate" "$first" "$seeds" <<'PY'
import json, os, sys
work, yard, demand, policy, rate, first, seeds = sys.argv[1:]
seeds = range(int(first), int(first) + int(seeds))
lossy = [json.load(open(f"{work}/lossy-{rate}-{s}.json")) for s in seeds]
clean = [json.load(open(f"{work}/clean-{s}.json")) for s in seeds]
total = lambda runs, key: sum(r[key] for r in runs)
failed = lambda runs: sum(r["result"] != "completed" for r in runs)
equal = sum(os.path.exists(f"{work}/lossy-{rate}-{s}.equal") for s in seeds)
dropped = sum(int(open(f"{work}/lossy-{rate}-{s}.dropped").read() or 0) for s in seeds)
slowest = max(int(open(f"{work}/lossy-{rate}-{s}.seconds").read()) for s in seeds)
relative = 100 * total(lossy, "throughput_window") / max(total(clean, "throughput_window"), 1e-9)
print(f"| {yard} | {demand} | {policy} | {rate} % | {len(lossy)} | {total(lossy, 'collisions')} | "
      f"{total(lossy, 'capacity_violations')} | {failed(lossy)} ({failed(clean)}) | {relative:.1f} % | "
      f"{equal} of {len(lossy)} | {dropped:,} | {total(lossy, 'stalled_ticks')} | {slowest} s |")
PY
    done
  done
done
