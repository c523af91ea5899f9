#!/usr/bin/env bash
# Installs every dependency, builds, and runs the main job: the PID vs FOPID-P
# comparison on the telehandler twin (step response, disturbance rejection,
# variable set point, with the paper's Table 1 gains). Prints the Table-2-style
# table, writes the CSVs to results/ and the step-response figure to
# results/step_response.png.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p results
build/default/master/telecosim compare --output-dir results \
  examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml
/usr/bin/python3 examples/plot.py response results/step_response_pid.csv \
  results/step_response_fopid_p.csv --axes slew,luff,extension,fork \
  --out results/step_response.png --title "Step response on the twin (Table 1 gains)"
