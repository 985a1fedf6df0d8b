#!/usr/bin/env bash
# Regenerates the table "Formula surfaces" of bench/README.md: each built-in surface against the same
# surface written as formulas (bench/bench_formula.cpp), on one core, both in the same run; the ratio
# is formula time over built-in time (goal of issue 16: at most 3).
# usage: bench/run_formula_bench.sh [build-dir]   (a Release build; default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_formula_bench >/dev/null
JSON=$(mktemp)
trap 'rm -f "$JSON"' EXIT
taskset -c 0 "$BUILD/bench/unfurl_formula_bench" --benchmark_format=json --benchmark_min_time=0.3 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON" 2>/dev/null \
  || "$BUILD/bench/unfurl_formula_bench" --benchmark_format=json --benchmark_min_time=0.3 \
       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON"
python3 - "$JSON" bench/README.md <<'PY'
import json, re, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
rows = []
for bench in ("BM_Derivatives", "BM_SampleGrid"):
    for surface in ("cone", "torus", "sphere"):
        b, f = runs.get(f"{bench}/{surface}_builtin/300"), runs.get(f"{bench}/{surface}_formula/300")
        if not b or not f:
            continue
        rows.append(f"| {bench[3:]} | {surface} 300x300 | {b['cpu_time']:.2f} | {f['cpu_time']:.2f} | "
                    f"{b['points/s'] / 1e6:.2f} | {f['points/s'] / 1e6:.2f} | {f['cpu_time'] / b['cpu_time']:.2f} |")
table = ("| what | surface | built-in ms (CPU) | formula ms (CPU) | built-in Mpoints/s | formula Mpoints/s | formula / built-in |\n"
         "|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
text = open(sys.argv[2]).read()
begin, end = "<!-- formula:begin -->\n", "<!-- formula:end -->"
a, z = text.index(begin) + len(begin), text.index(end)
open(sys.argv[2], "w").write(text[:a] + table + text[z:])
print(table)
PY
