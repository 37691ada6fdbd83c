#!/usr/bin/env bash
# Builds and runs the showcase: every result of the paper that lumbricus reproduces, in one
# table (quantity, paper value, lumbricus value, relative difference).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LUMBRICUS_BUILD_DIR:-$root/build}"
"$root/scripts/install-deps.sh"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" --parallel "$(nproc)" --target showcase
"$build/examples/showcase" "$@"
