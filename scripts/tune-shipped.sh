#!/usr/bin/env bash
# Re-creates examples/gains/tuned.yaml: tunes the PID and the FOPID-P on the
# three Table 2 scenarios (randomised payload, configuration and twin
# parameters; docs/tuning.md; the settings in examples/tuning/shipped.yaml),
# re-tunes each one's slew and basket with a long hold on top
# (examples/tuning/long_hold.yaml), then compares all four controllers on
# the held-out trials. Run it again whenever the twin changes. Reports and
# the convergence history go to results/tune/.
#   scripts/tune-shipped.sh            # this machine's cores
#   MPIRUN="mpirun -n 2" scripts/tune-shipped.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scenarios=(examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml)
tune=(${MPIRUN:-} build/default/master/telecosim tune --tuning examples/tuning/shipped.yaml "${scenarios[@]}"
      --output-dir results/tune --gains-out examples/gains/tuned.yaml)
hold=(${MPIRUN:-} build/default/master/telecosim tune --tuning examples/tuning/long_hold.yaml "${scenarios[@]}"
      --set ctrl.gains_file=examples/gains/tuned.yaml --output-dir results/tune/long_hold
      --gains-out examples/gains/tuned.yaml)
rm -f examples/gains/tuned.yaml
for algorithm in pid fopid_p; do
  start=$SECONDS
  "${tune[@]}" --algorithm $algorithm
  first=$((SECONDS - start))
  "${hold[@]}" --algorithm $algorithm
  echo "$algorithm: first stage $first s, second stage $((SECONDS - start - first)) s" >&2
done
${MPIRUN:-} build/default/master/telecosim tune "${scenarios[@]}" --output-dir results/tune \
  --evaluate pid,fopid_p,pid@examples/gains/tuned.yaml,fopid_p@examples/gains/tuned.yaml
