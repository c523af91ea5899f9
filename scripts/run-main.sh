#!/usr/bin/env bash
# Installs every dependency, builds, and runs the main job: the PID vs FOPID-P
# comparison on the telehandler twin (step response, disturbance rejection,
# variable set point), with the paper's Table 1 gains and with the gains tuned
# on the twin (examples/gains/tuned.yaml, scripts/tune-shipped.sh) side by
# side. Prints the Table-2-style table, writes the CSVs to results/, the
# step-response figure to results/step_response.png and the browser view of
# the two step responses (PID and FOPID-P side by side) to
# results/step_response.html.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
mkdir -p results
tuned=examples/gains/tuned.yaml
build/default/master/telecosim compare --output-dir results \
  --algorithms "pid,fopid_p,pid@${tuned},fopid_p@${tuned}" \
  examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml
/usr/bin/python3 examples/plot.py response results/step_response_pid.csv \
  results/step_response_fopid_p.csv results/step_response_pid_tuned.csv \
  results/step_response_fopid_p_tuned.csv --axes slew,luff,extension,fork \
  --out results/step_response.png --title "Step response on the twin: Table 1 and tuned gains"
build/default/master/telecosim view results/step_response_pid.csv \
  results/step_response_fopid_p.csv -o results/step_response.html \
  --title "Step response on the twin: PID (left) vs FOPID-P (right), Table 1 gains"
