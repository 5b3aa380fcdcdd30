#!/usr/bin/env bash
# The two set-up commands of the README:
#   scripts/marops.sh run    install what is missing, build (Release), start `marops serve` (panel on http://127.0.0.1:8080/)
#   scripts/marops.sh test   install what is missing, build with tests, run every test (C++ and browser)
# Environment: BUILD_DIR (default build), JOBS (default nproc), CI=true adds -Werror and builds the libraries,
# applications and tests as unity builds (CMAKE_UNITY_BUILD: a clean build in less time; off otherwise, where edits
# rebuild less).
# Extra arguments after `run` go to `marops serve` (e.g. scripts/marops.sh run --port 8081).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$here"
mode="${1:-}"
shift || true
build_dir="${BUILD_DIR:-build}"
jobs="${JOBS:-$(nproc)}"

# Debian 12 packages the project needs (build, tests, browser tests).
packages=(build-essential cmake ninja-build pkg-config git
          libeigen3-dev libsundials-dev libboost-dev libboost-system-dev nlohmann-json3-dev libwebsocketpp-dev
          libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev python3 python3-jsonschema chromium
          libpugixml-dev libzip-dev zipcmp zipmerge ziptool libhdf5-dev)
# (FMU import: pugixml reads modelDescription.xml, libzip unzips; libzip's CMake config needs its three tools. HDF5's C
# library writes `--format hdf5`; CMake builds without it when it is absent, and then refuses that format.)
# Only for the tests: clang and libFuzzer build the fuzz harnesses of tests/fuzz (.ci/fuzz); Open MPI builds and tests
# `marops sweep --mpi` (optional: without it marops builds without MPI and the MPI test is skipped).
# python3-h5py reads results.h5 in a test of tests/results (skipped without it).
test_packages=(clang-14 libfuzzer-14-dev openmpi-bin libopenmpi-dev python3-h5py)

install_missing() {
  local missing=()
  for p in "${packages[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  command -v node >/dev/null 2>&1 || missing+=(nodejs npm)
  if [ ${#missing[@]} -gt 0 ]; then
    echo "installing: ${missing[*]}"
    local sudo=""
    [ "$(id -u)" -eq 0 ] || sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
  fi
}

build_web() {
  # The operator panel: npm packages from the lock file, then the Vite build into web_client/dist.
  [ -f web_client/package.json ] || return 0
  if [ ! -d web_client/node_modules ] || [ web_client/package-lock.json -nt web_client/node_modules/.package-lock.json ]; then
    (cd web_client && npm ci --no-audit --no-fund --loglevel=error)
  fi
  (cd web_client && npm run --silent build >/dev/null)
  if [ -f examples/clients/package.json ] && [ ! -d examples/clients/node_modules ]; then
    (cd examples/clients && npm ci --no-audit --no-fund --loglevel=error)
  fi
}

configure_and_build() {
  local werror=OFF unity=OFF
  [ "${CI:-}" = "true" ] && werror=ON && unity=ON
  cmake -S . -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMAROPS_WERROR="$werror" \
    -DCMAKE_UNITY_BUILD="$unity" "$@" >/dev/null
  if [ -t 1 ]; then
    ninja -C "$build_dir" -j "$jobs"  # ninja shows one progress line on a terminal
  else
    echo "building in $build_dir (log: $build_dir/build.log)"
    if ! ninja -C "$build_dir" -j "$jobs" >"$build_dir/build.log" 2>&1; then
      grep -E "error|FAILED" -A4 "$build_dir/build.log" | head -80
      echo "build failed; full log: $build_dir/build.log" >&2
      exit 1
    fi
  fi
}

case "$mode" in
  run)
    install_missing
    build_web
    configure_and_build -DMAROPS_BUILD_TESTS=OFF -DMAROPS_BUILD_BENCH=OFF
    exec "$build_dir/server/marops" serve "$@"
    ;;
  test)
    install_missing "${test_packages[@]}"
    build_web
    configure_and_build -DMAROPS_BUILD_TESTS=ON
    ctest --test-dir "$build_dir" --output-on-failure -j "$jobs" "$@"
    ;;
  *)
    echo "usage: scripts/marops.sh run [serve options] | test [ctest options]" >&2
    exit 2
    ;;
esac
