#!/usr/bin/env bash
# Real-time factor of the hardware-in-the-loop lockstep run (telecosim vbus +
# telecosim ecu + telehandler_can.fmu) and of the same run as pure FMI 3.0
# co-simulation over FMI-LS-BUS (telehandler_can.fmu + telehandler_ecu.fmu,
# examples/hil_step_response_lsbus.yaml), next to the same step scenario on
# telehandler_twin.fmu directly. Usage: bench/hil_bench.sh [build-dir] [runs]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build/default}
runs=${2:-3}
cli=$build/master/telecosim
work=$(mktemp -d)
trap 'kill $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
bus=/tmp/telecosim-vbus.sock  # the bus examples/hil_step_response.yaml names

wall() {  # prints the run's wall time in seconds
  "$cli" run "$1" --output "$work/out.csv" 2>&1 | sed -n 's/.* in \([0-9.]*\) s wall.*/\1/p'
}
"$cli" vbus "$bus" 2>/dev/null &
sleep 0.3
for ((i = 1; i <= runs; ++i)); do
  direct=$(wall "$root/examples/step_response.yaml")
  "$cli" ecu --bus "unix:$bus" 2>/dev/null &
  ecu=$!
  sleep 0.5
  hil=$(wall "$root/examples/hil_step_response.yaml")
  kill $ecu
  wait $ecu 2>/dev/null || true
  lsbus=$(wall "$root/examples/hil_step_response_lsbus.yaml")
  awk -v d="$direct" -v h="$hil" -v l="$lsbus" 'BEGIN {
    printf "12 s step scenario: direct twin %.3f s wall (%.0fx real time), HIL lockstep %.3f s (%.0fx), LS-BUS HIL %.3f s (%.0fx)\n",
           d, 12 / d, h, 12 / h, l, 12 / l }'
done
