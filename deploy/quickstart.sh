#!/usr/bin/env bash
# Sets up, builds and runs the main job: the medium yard at 160 vehicles as separate
# processes over Cyclone DDS on loopback (yardsim, one station process, 4 agent hosts), once
# per policy (the paper's two and adaptive), printing each run's throughput and failures.
set -euo pipefail
cd "$(dirname "$0")/.."
bash deploy/setup.sh
for policy in isolated orchestrated adaptive; do
  deploy/run-local.sh --yard medium --demand 160 --policy "$policy" --seed 1 --hosts 4 --vendor cyclonedds \
    --domain "${YARD_DDS_DOMAIN:-0}"
done
