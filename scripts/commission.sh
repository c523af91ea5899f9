#!/usr/bin/env bash
# The commissioning workflow end to end on a virtual machine: log -> identify
# -> tune -> compare, in one command.
#   1. log: every axis's identification excitation (examples/identification/)
#      runs through telehandler_can.fmu over `telecosim vbus` to `telecosim ecu`,
#      whose twin loads a parameter file the rest of the workflow never reads
#      (default examples/identification/virtual_machine.yaml; give another as
#      the first argument). Without the excitations' panel: with it swinging
#      on the hook every axis's fit sees the others' errors through the sway
#      (docs/identification.md); `COMMISSION_PAYLOAD=1` hooks it on the
#      virtual machine (`ecu --payload`, machine time = the master's) and
#      keeps the scenario's event, which writes the mass into the log as a
#      machine's load-moment indicator would.
#   2. identify: the valve flow, stiffness and Coulomb friction of every axis
#      from those CAN logs, starting from the default twin.
#   3. tune: the FOPID-P gains on the identified twin (a short search).
#   4. compare: Table 1 and the tuned gains on the machine (its twin with the
#      hidden file: the same, bit for bit, as through the ECU), zero-shot.
# Everything lands in results/commission/.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
machine=$(realpath "${1:-examples/identification/virtual_machine.yaml}")
out=results/commission
axes=(slew luff extension fork basket crane winch)

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
cli=$root/build/default/master/telecosim
mkdir -p "$out/logs"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  rm -f examples/identification/.hil_*.yaml
}
trap cleanup EXIT

for axis in "${axes[@]}"; do
  bus=/tmp/telecosim-commission-$$.sock
  rm -f "$bus"
  "$cli" vbus "$bus" &
  pids=($!)
  for _ in $(seq 100); do [ -S "$bus" ] && break; sleep 0.1; done
  payload=
  drop_events=('-e' '/^events:/,/^record:/{/^record:/!d}')
  if [ "${COMMISSION_PAYLOAD:-0}" = 1 ]; then
    # The scenario's payload events as TIME:KG,... for the machine's crew.
    payload=$(sed -n 's/.*time_s: *\([0-9.e+-]*\), *set: *plant\.payload_mass_kg, *value: *\([0-9.e+-]*\).*/\1:\2/p' \
      "examples/identification/$axis.yaml" | paste -sd, -)
    drop_events=()
  fi
  "$cli" ecu --bus "unix:$bus" --parameters "$machine" --payload "$payload" &
  pids+=($!)
  hil=examples/identification/.hil_$axis.yaml
  sed -e "s|    fmu: ../../build/default/fmus/telehandler_twin.fmu|    fmu: ../../build/default/fmus/telehandler_can.fmu\n    parameters: {bus: \"unix:$bus\", lockstep: true, command_period_s: 0.01}|" \
      "${drop_events[@]}" "examples/identification/$axis.yaml" > "$hil"
  "$cli" run "$hil" --output "$out/logs/$axis.csv"
  cleanup
  pids=()
done

"$cli" identify "$out"/logs/*.csv --params "*.valve_flow,*.stiffness,*.coulomb_friction" \
  --output-dir "$out/identify"
twin=$root/$out/identify/twin_identified.yaml

"$cli" tune examples/step_response.yaml --algorithm fopid_p --set "plant.parameter_file=$twin" \
  --trials 4 --population 16 --generations 20 --local-evaluations 60 --held-out 4 \
  --output-dir "$out/tune" --gains-out "$root/$out/tune/gains.yaml"

"$cli" compare examples/step_response.yaml --set "plant.parameter_file=$machine" \
  --algorithms "fopid_p,fopid_p@$root/$out/tune/gains.yaml" --output-dir "$out/compare"
