#!/usr/bin/env bash
# Install what is missing, then build and run the whole test suite under AddressSanitizer +
# UndefinedBehaviorSanitizer (optimised at -O1, warnings are errors; the benchmarks are built
# too, so they cannot rot). One build: two (optimised + sanitised) took 21 min on the 2-core CI
# machine, the sanitised one alone finds everything the optimised run did and more.
# An optimised build with tests: cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
jobs="$(nproc)"

run_suite() {  # name build-dir cmake-args...
  local name=$1 dir=$2
  shift 2
  echo "== $name: configure and build ($dir)"
  cmake -S . -B "$dir" -DRACEWAY_WERROR=ON "$@" > "$dir/configure.log" 2>&1 || {
    cat "$dir/configure.log"; return 1; }
  cmake --build "$dir" -j"$jobs"
  echo "== $name: tests"
  ctest --test-dir "$dir" --output-on-failure -j"$jobs"
}

mkdir -p build-asan
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  run_suite sanitizers build-asan -DCMAKE_BUILD_TYPE=Debug -DRACEWAY_SANITIZE=ON \
  -DRACEWAY_BUILD_BENCHMARKS=ON -DCMAKE_CXX_FLAGS="-O1"
echo "== all test suites passed"
