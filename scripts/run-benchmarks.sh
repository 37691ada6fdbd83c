#!/usr/bin/env bash
# Builds and runs the lumbricus benchmarks, then the peer comparison (SciPy solve_ivp RK45 and
# GNU Octave ode45 on the circle manoeuvre), then the instruction counts (lumbricus_icount
# under valgrind's callgrind: instructions per call of the same loops, library and baseline).
# Installs what is missing (libbenchmark-dev, python3-scipy, octave, valgrind) through
# scripts/install-deps.sh; if Octave cannot be installed the peer script says so and compares
# with SciPy only; without valgrind the counts are skipped (said so) and the rest runs.
# Usage: scripts/run-benchmarks.sh [build-dir] [extra Google Benchmark flags...]
#   LUMBRICUS_BENCH_REPETITIONS (default 5): repetitions, interleaved, medians reported.
#   LUMBRICUS_BENCH_CPU (default: the last CPU): the CPU the benchmarks are pinned to (taskset);
#     the two vCPUs of this project's VM differ by up to ~1.4x, so unpinned runs mix machines.
#   LUMBRICUS_UPDATE_DOCS (default 1): store this run's benchmarks.json, peers.md and icount.json
#     in docs/performance-data/ and write the generated tables of README.md and
#     docs/performance.md from them (scripts/update-performance-docs.py --from); a run that lacks
#     a benchmark the tables quote (extra flags such as --benchmark_filter) leaves them alone
#     and ends with exit 1. 0 leaves them alone.
#   LUMBRICUS_ICOUNT_CALLS (default 1000): chained calls per counted loop (benchmarks/icount.py).
# Outputs: the console tables, <build-dir>/benchmarks.json (Google Benchmark JSON),
#          <build-dir>/peers.txt, <build-dir>/peers.md (the table the docs show),
#          <build-dir>/icount.txt, icount.json, icount.md (the counts and their table; the
#          callgrind dump in <build-dir>/icount/).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$root/build-bench}"
shift || true
"$root/scripts/install-deps.sh" python3-scipy python3-numpy \
  || echo "lumbricus: could not install python3-scipy" >&2
"$root/scripts/install-deps.sh" octave \
  || echo "lumbricus: could not install octave; the peer comparison will use SciPy only" >&2
"$root/scripts/install-deps.sh" valgrind \
  || echo "lumbricus: could not install valgrind; no instruction counts" >&2
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DLUMBRICUS_BUILD_BENCHMARKS=ON \
  -DLUMBRICUS_BUILD_TESTS=OFF -DLUMBRICUS_BUILD_EXAMPLES=OFF >/dev/null
cmake --build "$build" --target lumbricus_benchmarks lumbricus_circle lumbricus_icount \
  --parallel "$(nproc)"
echo "== machine"
lscpu | head -20 | grep -E "Model name|^CPU\(s\)|Thread|MHz" || true
echo "== lumbricus benchmarks"
reps="${LUMBRICUS_BENCH_REPETITIONS:-5}"
pin=()
if command -v taskset >/dev/null 2>&1; then
  cpu="${LUMBRICUS_BENCH_CPU:-$(($(nproc) - 1))}"
  pin=(taskset -c "$cpu")
  echo "pinned to CPU $cpu"
fi
"${pin[@]}" "$build/benchmarks/lumbricus_benchmarks" --benchmark_repetitions="$reps" \
  --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true \
  --benchmark_min_time=0.2 --benchmark_out="$build/benchmarks.json" \
  --benchmark_out_format=json "$@"
echo "== peers (circle manoeuvre)"
# Debian's python3 (python3-scipy), not a python3 that may shadow it on PATH.
py=/usr/bin/python3
[ -x "$py" ] || py=python3
"${pin[@]}" "$py" "$root/benchmarks/peers/run_peers.py" "$build/benchmarks/lumbricus_circle" \
  --markdown "$build/peers.md" | tee "$build/peers.txt"
echo "== instruction counts (callgrind)"
# Counts are exact and do not depend on the CPU or the load: not pinned. The driver's own
# checks (library and baseline agree) and icount.py's (every loop counted, linear in n) must pass.
rm -f "$build/icount.md" "$build/icount.json"  # no stale counts stored as this run's
if command -v valgrind >/dev/null 2>&1; then
  "$py" "$root/benchmarks/icount.py" "$build/benchmarks/lumbricus_icount" \
    --calls "${LUMBRICUS_ICOUNT_CALLS:-1000}" --check --out "$build/icount" \
    --times "$build/benchmarks.json" --json "$build/icount.json" --markdown "$build/icount.md" \
    | tee "$build/icount.txt"
else
  echo "lumbricus: valgrind is not installed: no instruction counts (the times above stand" \
    "alone; the docs keep the stored counts and say of which run they are)"
fi
if [ "${LUMBRICUS_UPDATE_DOCS:-1}" = 1 ]; then
  "$py" "$root/scripts/update-performance-docs.py" --from "$build" "$root"
fi
