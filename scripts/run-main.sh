#!/usr/bin/env bash
# Installs every dependency, builds, and runs the main job. Results go to results/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p results
build/default/examples/first_order_lag_step results/first_order_lag_step.csv
