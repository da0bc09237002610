#!/usr/bin/env bash
# Install every Debian package Raceway needs to build, test and benchmark (Debian 12).
# Idempotent: when everything is already installed it changes nothing and needs no network.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libtomlplusplus-dev   # TOML case files
  libcli11-dev          # command line
  libfmt-dev            # formatting
  nlohmann-json3-dev    # --json output
  libeigen3-dev         # linear algebra (statics, stiffness matrices)
  libhdf5-dev           # results files (serial HDF5)
  libsundials-dev       # time integration (ARKODE, CVODE)
  libfftw3-dev          # FFT (random base excitation from a PSD)
  libmatio-dev          # MATLAB .mat input for `raceway analyze` (measured data)
  libsndfile1-dev       # WAV/FLAC input for `raceway analyze` (recorder exports)
  sox                   # tests: WAV/FLAC files written by another tool than the reader
  libopenmpi-dev openmpi-bin  # `mpirun -np N raceway sweep` (optional: built without it if absent)
  libgtest-dev libgmock-dev  # tests
  libbenchmark-dev      # benchmarks
  clang-format          # code style
  ccache                # compiler cache: rebuilds and repeated CI builds reuse objects
  ninja-build           # build tool: scripts/test.sh builds with Ninja when present
  python3-matplotlib    # `raceway report` figures (drawn by /usr/bin/python3)
  python3-h5py          # reading results files from Python (docs/results.md)
  pybind11-dev          # the Python module `import raceway` (optional: skipped if absent)
  python3-dev python3-numpy  # building it against /usr/bin/python3; its arrays
  python3-pytest        # the Python API tests (tests/python)
  clang libclang-rt-14-dev  # libFuzzer targets (scripts/fuzz.sh, -DRACEWAY_FUZZ=ON)
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
