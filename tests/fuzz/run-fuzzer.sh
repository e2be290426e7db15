#!/bin/bash
# run-fuzzer.sh FUZZER SEED_CORPUS SECONDS: fuzzes for SECONDS from a scratch copy of the seed
# corpus (the committed one stays as it is) and prints libFuzzer's final statistics.
set -euo pipefail
fuzzer=$1 seeds=$2 seconds=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$seeds/." "$work/"
"$fuzzer" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 "$work" 2>"$work.log" || {
  tail -n 60 "$work.log"; rm -f "$work.log"; exit 1; }
grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" "$work.log" | tail -n 4
rm -f "$work.log"
