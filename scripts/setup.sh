#!/usr/bin/env bash
# Installs every dependency of Ferro from Debian's packages and builds it (Release) in build/.
# Idempotent: packages already installed are not fetched again. Needs root for apt-get
# (uses sudo when not root). Installs the Python module ferro for /usr/bin/python3.
# Usage: bash scripts/setup.sh [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev            # linear algebra
  libsuitesparse-dev       # CHOLMOD sparse Cholesky
  libsundials-dev          # CVODE (vehicle integrator)
  libyaml-cpp-dev          # model files
  libcli11-dev             # command line
  libfmt-dev               # formatting
  libboost-dev             # Boost.Interprocess (memory-mapped co-simulation)
  nlohmann-json3-dev       # summary.json and other JSON outputs
  libspectra-dev           # eigenvalues of the track (modes)
  libgtest-dev libgmock-dev libbenchmark-dev
  clang                    # the sanitizer + fuzzing build (scripts/run-sanitizers, scripts/fuzz)
  libclang-rt-14-dev       # clang's ASan/UBSan/libFuzzer runtimes: only recommended by clang, so
                           # --no-install-recommends leaves them out and -fsanitize=fuzzer cannot link
  clang-format             # the layout check of every C++ source (scripts/check-format, a CTest)
  llvm-14                  # llvm-symbolizer: file:line in sanitizer and fuzzer reports
  python3-numpy python3-matplotlib python3-yaml   # plots and scripts (for /usr/bin/python3)
  python3-dev pybind11-dev # the Python module ferro (python/)
  python3-pandas           # its result tables
  python3-distributed      # its studies (dask.distributed)
  python3-tables           # the studies' HDF5 table (pandas.to_hdf)
  python3-pytest           # its tests
  calculix-ccx             # independent FE reference in the tests
  chromium                 # headless browser: the test that renders `ferro report`'s HTML page
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  echo "setup: installing ${missing[*]}"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ "${1:-}" != "--no-build" ]; then
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release ${FERRO_CMAKE_ARGS:-}
  cmake --build build -j2
  # The Python module for /usr/bin/python3 (its site-packages; docs/python.md).
  if [ "$(id -u)" -eq 0 ]; then cmake --install build --component python; else sudo cmake --install build --component python; fi
fi
