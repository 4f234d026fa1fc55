#!/usr/bin/env bash
# One entry point for a fresh Debian 12 machine: installs what is missing (apt), builds, then
#   ./setup.sh run    runs the flagship setup and prints where its results went
#   ./setup.sh test   runs the whole test suite (ctest): first its sanitizer stage, which builds
#                     build-sanitize/ (the preset "sanitize": clang-14, ASan and UBSan, a unity
#                     build) and runs there the unit, malformed-input and fuzz ctests, while the
#                     Python venv of the OpenSim/Pinocchio cross-checks is made beside it
#                     (Tests/CrossCheck/setup_venv.sh, pip from PyPI; SPACETIME_NO_CROSSCHECK=1
#                     leaves it out, and with it the crosscheck ctests); then the optimized build
#                     and the rest of the ctests
set -euo pipefail
cd "$(dirname "$0")"

# libopenblas0-serial: through Debian's BLAS alternatives, the BLAS that MUMPS (Ipopt's linear
# solver) uses in place of the reference BLAS: about 15 % less time per factorization of the
# Luxo setups' KKT systems (Tests/Benchmarks/RESULTS.md).
# libsuitesparse-dev: AMD and LDL, under SparseLdlt (IpoptSolver's linear_solver ldlt).
# python3-pandas: Result.dataframe() in the Python module (optional there; its test needs it).
# python3-distributed, python3-tqdm: `spacetime-tool study` runs its variants on Dask, with a
# progress bar.
# clang-14, libclang-rt-14-dev: the sanitizer stage (ASan, UBSan and libFuzzer runtimes);
# libomp-14-dev: SUNDIALS's CMake package asks for OpenMP of the compiler, clang's too.
PACKAGES=(cmake ninja-build g++ pkg-config
  libsimbody-dev coinor-libipopt-dev libsundials-dev liburdfdom-dev libeigen3-dev libtinyxml2-dev
  libopenblas0-serial libsuitesparse-dev
  libcli11-dev libspdlog-dev libgtest-dev libbenchmark-dev liblbfgspp-dev nlohmann-json3-dev
  pybind11-dev python3-dev python3-venv python3-numpy python3-matplotlib python3-pandas python3-pytest
  python3-dask python3-distributed python3-tqdm
  chromium chromium-driver
  clang-14 libclang-rt-14-dev libomp-14-dev)
FLAGSHIP=Setups/luxo_jump.xml
BUILD_DIR=${SPACETIME_BUILD_DIR:-build}

install_missing() {
  local missing=()
  for p in "${PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "setup: installing ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo=sudo
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
}

# Before configuring: CMake registers the crosscheck ctests only where the venv exists.
crosscheck_venv() {
  if [ "${SPACETIME_NO_CROSSCHECK:-0}" = 1 ]; then
    echo "setup: cross-check venv not created (SPACETIME_NO_CROSSCHECK=1)"
    return 0
  fi
  Tests/CrossCheck/setup_venv.sh "$BUILD_DIR/crosscheck-venv"
}

# Its arguments go to CMake (test: -DSPACETIME_UNIT_TESTS=OFF, the unit tests being the sanitizer
# stage's; -DCMAKE_UNITY_BUILD=ON, a unity build).
build() {
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" > "$BUILD_DIR.configure.log" 2>&1 \
    || { cat "$BUILD_DIR.configure.log"; exit 1; }
  cmake --build "$BUILD_DIR" -j "$(nproc)"
}

# The sanitizer stage: the unit, malformed-input and fuzz ctests, each once, in a build with
# AddressSanitizer and UndefinedBehaviorSanitizer, where a report fails the test.
sanitizer_stage() {
  cmake --preset sanitize > build-sanitize.configure.log 2>&1 || { cat build-sanitize.configure.log; exit 1; }
  cmake --build --preset sanitize -j "$(nproc)"
  ctest --preset sanitize -j "$(nproc)"
}

case "${1:-}" in
  run)
    install_missing
    build
    "$BUILD_DIR/bin/spacetime-tool" "$FLAGSHIP"
    ;;
  test)
    install_missing
    # The venv downloads from PyPI while the sanitizer stage compiles; only the optimized build's
    # configuration needs it.
    crosscheck_venv > "$BUILD_DIR.venv.log" 2>&1 &
    venv=$!
    sanitizer_stage
    wait "$venv" || { cat "$BUILD_DIR.venv.log"; exit 1; }
    cat "$BUILD_DIR.venv.log"
    # A unity build, since parsing the heavy headers (Eigen, Simbody, gtest) dominates the build time.
    build -DSPACETIME_UNIT_TESTS=OFF -DCMAKE_UNITY_BUILD=ON  # the unit tests: built and run in the sanitizer stage
    # The rest of the suite; the sanitizer stage ran the unit and malformed-input tests.
    # The variant grid (label variants, 17 Luxo solves: about 5 minutes on 2 cores) is left to
    # `ctest --test-dir build -L variants`, to keep this command within CI's 30 minutes.
    ctest --test-dir "$BUILD_DIR" --output-on-failure -j "$(nproc)" -LE '^(unit|malformed|variants)$'
    ;;
  *)
    echo "usage: ./setup.sh run|test" >&2
    exit 2
    ;;
esac
