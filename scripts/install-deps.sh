#!/usr/bin/env bash
# Installs every build, test and example dependency of telecosim from Debian 12 packages.
# Idempotent: packages already present are skipped, so running it twice costs a few seconds.
set -euo pipefail

packages=(
  # toolchain
  build-essential cmake ninja-build pkg-config clang-format
  # fuzzing: clang with libFuzzer (scripts/fuzz.sh)
  clang libclang-rt-14-dev
  # tests and benchmarks
  libgtest-dev libgmock-dev libbenchmark-dev
  # fmu_api: XML and zip
  libpugixml-dev libzip-dev
  # libzip's CMake package config refers to its command-line tools
  zipcmp zipmerge ziptool
  # master: config, CLI, logging
  libyaml-cpp-dev libcli11-dev libfmt-dev libspdlog-dev
  # master statistics (Boost.Math); trials over MPI ranks; tune: optimisers
  libboost-dev libopenmpi-dev openmpi-bin libpagmo-dev libnlopt-cxx-dev
  # identify: non-linear least squares
  libceres-dev
  # plant: maths, multibody, URDF (urdf_parser.h includes <tinyxml.h>)
  libeigen3-dev libsimbody-dev liburdfdom-dev liburdfdom-headers-dev libtinyxml-dev
  # examples: figures; hardware tests: an independent socketcand client
  python3-matplotlib python3-can
  # viewer: the live view's HTTP server; its tests: a real browser (puppeteer-core drives it)
  libcpp-httplib-dev chromium
)
# The viewer is bundled with node (web/); a node already installed (with its
# own npm) is used as it is, else Debian's.
if ! command -v node >/dev/null || ! command -v npm >/dev/null; then
  packages+=(nodejs npm)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
else
  echo "install-deps: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  echo "install-deps: done"
fi

# The viewer's npm packages, exactly as web/package-lock.json pins them.
web="$(cd "$(dirname "$0")/../web" && pwd)"
stamp="$web/node_modules/.installed-lock.json"
if ! cmp -s "$web/package-lock.json" "$stamp" 2>/dev/null; then
  echo "install-deps: npm ci in web/"
  (cd "$web" && npm ci --no-audit --no-fund --loglevel=error)
  cp "$web/package-lock.json" "$stamp"
fi
