#!/usr/bin/env bash
# Regenerates the benchmark tables of bench/README.md from Google Benchmark: section "Speed"
# (unfurl_bench, one core) and section "Frame time (offscreen llvmpipe)" (unfurl_render_bench, wall
# time, all cores for llvmpipe, median of 5 repetitions). The relaxation study and Table 1 have their
# own commands, given in their sections of bench/README.md.
# usage: bench/run_benchmarks.sh [build-dir] [speed|render|all]   (a Release build; default build, all;
#        run on an otherwise idle machine)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
WHAT="${2:-all}"
case "$WHAT" in speed | render | all) ;; *) echo "usage: $0 [build-dir] [speed|render|all]" >&2; exit 2 ;; esac
JSON=$(mktemp)
trap 'rm -f "$JSON"' EXIT
if [[ "$WHAT" != render ]]; then
  cmake --build "$BUILD" -j2 --target unfurl_bench >/dev/null
  taskset -c 0 "$BUILD/bench/unfurl_bench" --benchmark_format=json --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.5 >"$JSON" 2>/dev/null \
    || "$BUILD/bench/unfurl_bench" --benchmark_format=json --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.5 >"$JSON"
  python3 bench/format_tables.py "$JSON" "$BUILD" bench/README.md
  echo "updated bench/README.md (speed)"
fi
if [[ "$WHAT" != speed ]]; then
  cmake --build "$BUILD" -j2 --target unfurl_render_bench >/dev/null
  # Kept in the build folder so that the table can be re-formatted without re-running.
  "$BUILD/bench/unfurl_render_bench" --benchmark_format=json --benchmark_min_time=0.5 --benchmark_repetitions=5 \
    --benchmark_report_aggregates_only=true >"$BUILD/bench/render_bench.json"
  python3 bench/format_tables.py --render "$BUILD/bench/render_bench.json" bench/README.md
  echo "updated bench/README.md (frame time)"
fi
