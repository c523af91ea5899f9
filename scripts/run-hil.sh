#!/usr/bin/env bash
# The step scenario hardware in the loop, in one command: builds, starts the
# userspace CAN bus (telecosim vbus) and the virtual telehandler ECU
# (telecosim ecu, lockstep), runs examples/hil_step_response.yaml — the
# step-response scenario with telehandler_can.fmu as the plant — and stops
# both again. Results in results/hil_step_response.csv.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
cmake --preset default >/dev/null
cmake --build --preset default -j "$(nproc)"
cli=build/default/master/telecosim
bus=/tmp/telecosim-vbus.sock  # the bus the example names
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT
"$cli" vbus "$bus" &
for _ in $(seq 50); do [ -S "$bus" ] && break; sleep 0.1; done
"$cli" ecu --bus "unix:$bus" &
mkdir -p results
"$cli" run examples/hil_step_response.yaml
