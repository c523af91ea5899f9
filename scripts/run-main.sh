#!/usr/bin/env bash
# Installs every dependency, builds, and runs the main job: the most complete
# end-to-end loop that exists today (reference -> joint controller -> plant
# stand-in), once with each controller. Results go to results/.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p results
for algorithm in pid fopid_p; do
  echo "== ${algorithm}"
  build/default/master/telecosim run examples/lag_loop.yaml \
    --set ctrl.algorithm="${algorithm}" --output "results/lag_loop_${algorithm}.csv"
done
