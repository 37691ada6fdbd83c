#!/usr/bin/env bash
# Builds and runs the whole lumbricus test suite (installs missing Debian packages first).
# Usage: scripts/run-tests.sh [build-dir] [extra cmake args...]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build}"
shift || true
"$root/scripts/install-deps.sh"
jobs="$(nproc)"
# The benchmarks are built and run by scripts/run-benchmarks.sh (they are not tests); set
# LUMBRICUS_BENCHMARKS=ON to compile them here too.
# The tests and examples compile at -O1 here (LUMBRICUS_DEV_OPTIMIZATION, CMakeLists.txt): the
# same results as the build type's -O3 at 12-22 % less compile CPU per TU;
# LUMBRICUS_DEV_OPTIMIZATION= (empty) keeps the build type's flags.
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE="${LUMBRICUS_BUILD_TYPE:-Release}" \
  -DLUMBRICUS_BUILD_BENCHMARKS="${LUMBRICUS_BENCHMARKS:-OFF}" -DLUMBRICUS_BUILD_EXAMPLES=ON \
  -DLUMBRICUS_BUILD_TESTS=ON -DLUMBRICUS_DEV_OPTIMIZATION="${LUMBRICUS_DEV_OPTIMIZATION--O1}" "$@"
start=$SECONDS
cmake --build "$build" --parallel "$jobs"
built=$SECONDS
ctest --test-dir "$build" --output-on-failure --parallel "$jobs"
echo "run-tests: built in $((built - start)) s, tested in $((SECONDS - built)) s ($build)"
