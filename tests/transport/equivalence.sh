#!/bin/sh
# equivalence.sh YARDSIM TRANSPORT PROFILE YARD DEMAND POLICY SEED
# Runs one scenario in process and again with every participant on its own DDS participant
# (inside the caller's network namespace); the two traces must be byte-identical.
set -eu
yardsim=$1 transport=$2 profile=$3 yard=$4 demand=$5 policy=$6 seed=$7
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$yardsim" run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$seed" --trace "$dir/inproc.jsonl" --json >/dev/null
"$yardsim" run --yard "$yard" --demand "$demand" --policy "$policy" --seed "$seed" --trace "$dir/dds.jsonl" --json \
  --transport "$transport" --profile "$profile" >/dev/null
if cmp -s "$dir/inproc.jsonl" "$dir/dds.jsonl"; then
  echo "identical: $(wc -l <"$dir/dds.jsonl") trace lines over $transport"
else
  echo "traces differ over $transport:" >&2
  diff "$dir/inproc.jsonl" "$dir/dds.jsonl" | head -20 >&2
  exit 1
fi
