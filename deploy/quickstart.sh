#!/usr/bin/env bash
# Sets up, builds and runs the main job: the medium yard at 160 vehicles, both policies,
# and prints each run's throughput and failures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
for policy in isolated orchestrated; do
  ./build/yardsim/yardsim run --yard medium --demand 160 --policy "$policy" --seed 1
done
