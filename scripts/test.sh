#!/usr/bin/env bash
# Installs every dependency, builds, and runs every test: first the default
# optimised preset, then the AddressSanitizer + UndefinedBehaviorSanitizer one,
# then every libFuzzer target for 30 s (scripts/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
for preset in default asan; do
  echo "== preset ${preset}"
  cmake --preset "${preset}" >/dev/null
  cmake --build --preset "${preset}" -j "$(nproc)"
  ctest --preset "${preset}"
done
echo "== fuzzing"
scripts/fuzz.sh 30
