#!/usr/bin/env bash
# Regenerates the table "Reports of many pieces" of bench/README.md: lscm on a torus triangle soup of
# 1024 and 4096 triangles (every triangle its own piece; bench/bench_report.cpp), what --report adds
# to the run as a ratio to the flattening with its self-check measured in the same run, and the
# pattern's overlap check of the cut lines (box sweep) against intersecting every pair, on one core.
# usage: bench/run_report_bench.sh [build-dir]   (a Release build; default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_report_bench >/dev/null
JSON=$(mktemp)
trap 'rm -f "$JSON"' EXIT
LOAD=$(cut -d' ' -f1 /proc/loadavg)
taskset -c 0 "$BUILD/bench/unfurl_report_bench" --benchmark_format=json --benchmark_min_time=0.3 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON" 2>/dev/null \
  || "$BUILD/bench/unfurl_report_bench" --benchmark_format=json --benchmark_min_time=0.3 \
       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON"
python3 - "$JSON" bench/README.md "$LOAD" <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
rows = []
for n in (1024, 4096):
    base, rep = runs[f"BM_SoupFlatten/{n}"], runs[f"BM_SoupReport/{n}"]
    sweep = runs[f"BM_CutOverlapSweep/{n}"]
    pair = runs.get(f"BM_CutOverlapEveryPair/{n}")
    rows.append(f"| {n} | {int(base['pieces'])} | {base['cpu_time']:.1f} | {rep['cpu_time']:.1f} | "
                f"{rep['cpu_time'] / base['cpu_time']:.2f} | {rep['json_bytes'] / 1e6:.2f} | {sweep['cpu_time']:.2f} | "
                + (f"{pair['cpu_time']:.0f} | {pair['cpu_time'] / sweep['cpu_time']:.0f} |" if pair else "| |"))
table = ("| triangles | pieces | flatten + check ms (CPU) | report ms (CPU) | report / flatten | JSON MB | "
         "cut overlap check ms (CPU) | every pair ms (CPU) | every pair / check |\n"
         "|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n"
         f"\nLoad average when it ran: {sys.argv[3]}.\n")
text = open(sys.argv[2]).read()
begin, end = "<!-- report:begin -->\n", "<!-- report:end -->"
a, z = text.index(begin) + len(begin), text.index(end)
open(sys.argv[2], "w").write(text[:a] + table + text[z:])
print(table)
PY
