#!/usr/bin/env bash
# Re-creates examples/gains/tuned.yaml (docs/tuning.md, "The shipped tune"),
# on the three Table 2 scenarios with randomised payload, configuration and
# twin parameters:
#   1. the PID, every axis (examples/tuning/shipped.yaml);
#   2. on top, its slew and basket with a long hold (examples/tuning/long_hold.yaml);
#   3. on top, with the controller's flow sharing (examples/gains/flow_sharing.yaml,
#      appended to the gains file), its slew, luff, extension and basket
#      (examples/tuning/flow_sharing.yaml);
#   4. the basket's integrator dead zone, 3 mrad, against its stiction hunting;
#   5. the FOPID-P, starting as that PID (examples/tuning/fopid_from_pid.yaml);
# then compares Table 1 and the tuned gains of both on the held-out trials.
# Run it again whenever the twin changes. Reports and the convergence
# history go to results/tune/.
#   scripts/tune-shipped.sh            # this machine's cores
#   MPIRUN="mpirun -n 2" scripts/tune-shipped.sh
set -euo pipefail
cd "$(dirname "$0")/.."
scenarios=(examples/step_response.yaml examples/disturbance.yaml examples/variable_setpoint.yaml)
gains=examples/gains/tuned.yaml
tune() {
  local tuning=$1 output=$2
  shift 2
  ${MPIRUN:-} build/default/master/telecosim tune --tuning "$tuning" "${scenarios[@]}" \
    --output-dir "$output" --gains-out $gains "$@"
}
rm -f $gains
start=$SECONDS
tune examples/tuning/shipped.yaml results/tune --algorithm pid
tune examples/tuning/long_hold.yaml results/tune/long_hold --set ctrl.gains_file=$gains --algorithm pid
sed -n '/^flow_sharing:/,$p' examples/gains/flow_sharing.yaml >> $gains
tune examples/tuning/flow_sharing.yaml results/tune/flow_sharing --set ctrl.gains_file=$gains \
  --algorithm pid
# A tenth of the 0.05 rad placement budget is 5 mrad (docs/twin.md).
sed -i -e '/^pid:/,/^[a-z]/ s/^\(  basket: {.*\)}$/\1, integral_dead_band: 0.003}/' \
  -e 's/^pid:$/# then the basket given an integrator dead zone of 3 mrad by scripts\/tune-shipped.sh\n&/' \
  $gains
grep -q 'basket: {.*integral_dead_band: 0.003}' $gains
pid=$((SECONDS - start))
tune examples/tuning/fopid_from_pid.yaml results/tune/fopid_p --set ctrl.gains_file=$gains \
  --algorithm fopid_p
echo "pid: $pid s; fopid_p (from the pid): $((SECONDS - start - pid)) s" >&2
${MPIRUN:-} build/default/master/telecosim tune "${scenarios[@]}" --output-dir results/tune \
  --evaluate pid,fopid_p,pid@$gains,fopid_p@$gains
