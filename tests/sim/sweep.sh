#!/bin/bash
# sweep.sh BUILD_DIR SOURCE_DIR: a grid run as 4 shards through deploy/sweep.sh (GNU parallel,
# two at a time), with one shard killed mid-sweep and the sweep resumed, merges into exactly the
# runs.csv and summary.csv of the unsharded grid; merge refuses a missing, doubled or foreign shard.
set -euo pipefail
build=$(cd "$1" && pwd) src=$(cd "$2" && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"; pkill -P $$ 2>/dev/null || true' EXIT
yardsim=$build/yardsim/yardsim
grid=(--yards small --demands 60 100 --policies isolated orchestrated adaptive --seeds 3)
"$yardsim" experiment --out "$dir/whole" --jobs 2 --quiet --no-plots "${grid[@]}"

# Shard 1 is killed as soon as it runs (its runs take seconds; the watch looks every 50 ms).
export YARD_BIN=$build
(
  for _ in $(seq 1 600); do
    pid=$(pgrep -f -- "--shard 1/4" || true)
    if [ -n "$pid" ]; then kill $pid; echo "killed shard 1 (pid $pid)"; exit 0; fi
    sleep 0.05
  done
  echo "shard 1 never ran" >&2
) &
killer=$!
if "$src/deploy/sweep.sh" --out "$dir/sweep" --shards 4 --jobs 2 -- "${grid[@]}" >"$dir/first.out" 2>"$dir/first.err"; then
  echo "the sweep did not fail although shard 1 was to be killed" >&2
  exit 1
fi
wait $killer
grep -q "run again with --resume" "$dir/first.err" || { cat "$dir/first.err" >&2; exit 1; }
[ ! -f "$dir/sweep/shard-1/shard.json" ] || { echo "the killed shard left a shard.json" >&2; exit 1; }
# The job log (tab-separated): Seq Host Starttime JobRuntime Send Receive Exitval Signal Command.
# Killed before yardsim handles SIGTERM, a shard has Exitval 0 and Signal 15; after, Exitval 130.
killed_exit=$(awk -F'\t' 'NR > 1 && $9 ~ /--shard 1\/4 / {print $7 "/" $8}' "$dir/sweep/joblog")
[ -n "$killed_exit" ] && [ "$killed_exit" != 0/0 ] || { echo "shard 1 did not fail: [$killed_exit]" >&2; cat "$dir/sweep/joblog" >&2; exit 1; }
finished=$(awk -F'\t' 'NR > 1 && $7 == 0 && $8 == 0' "$dir/sweep/joblog" | wc -l)
echo "first attempt: $finished of 4 shards finished, shard 1 killed (exit/signal $killed_exit)"

"$src/deploy/sweep.sh" --out "$dir/sweep" --shards 4 --jobs 2 --resume -- "${grid[@]}" >"$dir/second.out" 2>"$dir/second.err"
reran=$(awk 'NR > 1' "$dir/sweep/joblog" | wc -l)
echo "resumed: the job log holds $reran attempts"
[ "$reran" -eq 5 ] || { echo "the resumed sweep should have run shard 1 alone again" >&2; cat "$dir/sweep/joblog" >&2; exit 1; }
for f in runs.csv summary.csv; do
  cmp "$dir/whole/$f" "$dir/sweep/$f"
  echo "$f: merged shards equal the unsharded grid ($(wc -l <"$dir/sweep/$f") lines)"
done

expect_refusal() {
  local what=$1 pattern=$2
  shift 2
  if "$yardsim" experiment merge --out "$dir/bad" --no-plots "$@" 2>"$dir/err"; then echo "$what: merged" >&2; exit 1; fi
  grep -q "$pattern" "$dir/err" || { echo "$what: no \"$pattern\" in" >&2; cat "$dir/err" >&2; exit 1; }
  echo "$what: $(cat "$dir/err")"
}
s=$dir/sweep
expect_refusal "a shard missing" "shard 3 of 4 is missing" "$s/shard-0" "$s/shard-1" "$s/shard-2"
expect_refusal "a shard twice" "is in both" "$s/shard-0" "$s/shard-0" "$s/shard-1" "$s/shard-2" "$s/shard-3"
"$yardsim" experiment --shard 3/4 --out "$dir/other" --quiet --yards small --demands 60 --policies isolated --seeds 3
expect_refusal "another grid" "another grid" "$s/shard-0" "$s/shard-1" "$s/shard-2" "$dir/other"
expect_refusal "not a shard" "no shard here" "$s/shard-0" "$dir/whole"
