#!/usr/bin/env bash
# Installs every dependency, builds, and runs the main job: the luff step
# response on the telehandler twin (examples/step_response.yaml), once with
# the PID and once with the FOPID-P, printing each run's metrics. Results go
# to results/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p results
for algorithm in pid fopid_p; do
  echo "== ${algorithm}"
  build/default/master/telecosim run examples/step_response.yaml \
    --set ctrl.algorithm="${algorithm}" --output "results/step_response_${algorithm}.csv"
done
