#!/usr/bin/env bash
# Regenerates the speed tables of bench/README.md (section "Speed") from Google Benchmark. The
# relaxation study table has its own command, given in its section of bench/README.md.
# usage: bench/run_benchmarks.sh [build-dir]   (a Release build; run on an otherwise idle machine)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_bench >/dev/null
JSON=$(mktemp)
taskset -c 0 "$BUILD/bench/unfurl_bench" --benchmark_format=json --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.5 >"$JSON" 2>/dev/null \
  || "$BUILD/bench/unfurl_bench" --benchmark_format=json --benchmark_min_time=0.2 --benchmark_min_warmup_time=0.5 >"$JSON"
python3 bench/format_tables.py "$JSON" "$BUILD" bench/README.md
rm -f "$JSON"
echo "updated bench/README.md"
