#!/usr/bin/env bash
# Runs an experiment grid as N deterministic shards with GNU parallel, on this machine or on
# several (--sshlogin), then merges them into the files one unsharded run writes.
#
#   deploy/sweep.sh --out DIR --shards N [--jobs J] [--sshlogin LOGINS] [--resume] [-- EXPERIMENT...]
#
# EXPERIMENT: the options of `yardsim experiment` that define the grid (--yards, --demands,
# --policies, --seeds, --policy-file). Shard I runs `yardsim experiment --shard I/N --out
# DIR/shard-I`; GNU parallel's job log DIR/joblog records every shard that finished. A shard
# that failed or never ran (a host killed mid-sweep) has no shard.json: --resume runs those
# again and keeps the rest. --jobs: shards at once per host (default: 1 per core).
# --sshlogin: passed to GNU parallel (e.g. "2/node1,2/node2,:"); every host needs yardsim at
# YARD_BIN (default: build) and DIR on a folder all of them share. Prints the merged summary.csv.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${YARD_BIN:-build}
bin=$(cd "$bin" && pwd)
out= shards= jobs=100% sshlogin= resume=()
while (($#)); do
  case $1 in
    --out) out=$2; shift 2 ;;
    --shards) shards=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    --sshlogin) sshlogin=$2; shift 2 ;;
    --resume) resume=(--resume-failed); shift ;;
    --) shift; break ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "sweep: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ -n "$out" ] && [ -n "$shards" ] || { echo "sweep: --out DIR and --shards N are required" >&2; exit 2; }
[[ $shards =~ ^[1-9][0-9]*$ ]] || { echo "sweep: --shards needs a positive number, got $shards" >&2; exit 2; }
command -v parallel >/dev/null || { echo "sweep: GNU parallel is missing (apt-get install parallel)" >&2; exit 2; }
mkdir -p "$out"
out=$(cd "$out" && pwd)
remote=()
[ -n "$sshlogin" ] && remote=(--sshlogin "$sshlogin")
experiment=("$@")
# A shard folder left by a failed attempt holds no shard.json; it is written anew.
status=0
parallel --joblog "$out/joblog" "${resume[@]}" --jobs "$jobs" "${remote[@]}" --halt never --line-buffer \
  "$bin/yardsim/yardsim" experiment --shard {}/"$shards" --out "$out/shard-{}" --jobs 1 --quiet "${experiment[@]@Q}" \
  ::: $(seq 0 $((shards - 1))) || status=$?
if [ "$status" -ne 0 ]; then
  echo "sweep: $status shard(s) failed or did not run (see $out/joblog); run again with --resume" >&2
  exit 1
fi
dirs=()
for i in $(seq 0 $((shards - 1))); do dirs+=("$out/shard-$i"); done
"$bin/yardsim/yardsim" experiment merge --out "$out" "${dirs[@]}"
cat "$out/summary.csv"
