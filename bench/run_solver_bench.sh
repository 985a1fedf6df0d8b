#!/usr/bin/env bash
# Regenerates the table "Mesh solvers (issue 13)" of bench/README.md: unfurl_solver_bench on one core
# (taskset -c 0, CHOLMOD's OpenMP limited to one thread), CPU time, and the peak memory of one run of
# each method per size under /usr/bin/time -v.
# usage: bench/run_solver_bench.sh [build-dir] [--1m]   (a Release build; --1m adds the ~1M-face
#        cases: minutes, and the old normal equations need about 2 GB there)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
SIZES="72 225"
if [[ "${2:-}" == --1m ]]; then
  export UNFURL_BENCH_1M=1
  SIZES="72 225 708"
fi
export OMP_NUM_THREADS=1
cmake --build "$BUILD" -j2 --target unfurl_solver_bench >/dev/null
OUT="$BUILD/bench/solver_bench"
mkdir -p "$OUT"
taskset -c 0 "$BUILD/bench/unfurl_solver_bench" --benchmark_format=json --benchmark_min_time=0.5 >"$OUT/bench.json"
for n in $SIZES; do
  for m in mesh old lscm arap; do
    /usr/bin/time -v taskset -c 0 "$BUILD/bench/unfurl_solver_bench" --peak "$m" "$n" 2>"$OUT/peak_${m}_$n.txt" >/dev/null
  done
done
python3 bench/format_solver_table.py "$OUT" "$SIZES" bench/README.md
echo "updated bench/README.md (mesh solvers)"
