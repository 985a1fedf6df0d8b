#!/usr/bin/env bash
# Regenerates the table "Nesting" of bench/README.md: nest_pieces on the shoe last's three regions
# (sheet 450 mm) and on the torus's automatic ARAP pieces (sheet 300 mm), 6 mm allowance, 5 mm
# spacing (bench/bench_nesting.cpp), on one core; the ratio is the
# nesting's time over make_pattern's of the same pieces, measured in the same run.
# usage: bench/run_nesting_bench.sh [build-dir]   (a Release build; default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_nesting_bench >/dev/null
JSON=$(mktemp)
trap 'rm -f "$JSON"' EXIT
taskset -c 0 "$BUILD/bench/unfurl_nesting_bench" --benchmark_format=json --benchmark_min_time=0.3 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON" 2>/dev/null \
  || "$BUILD/bench/unfurl_nesting_bench" --benchmark_format=json --benchmark_min_time=0.3 \
       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON"
python3 - "$JSON" bench/README.md <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
rows = []
for case, label in (("shoe_last", "shoe last, 3 regions (geodesic 81x41)"), ("torus_arap", "torus 49x25, automatic ARAP pieces")):
    base = runs[f"BM_MakePattern/{case}"]
    b = runs[f"BM_Nest/{case}"]
    rows.append(f"| {label} | {int(b['pieces'])} | {b['sheet_width_mm']:.0f} | {b['sheet_length_mm']:.1f} | "
                f"{b['material_percent']:.1f} | {int(b['overlapping_pairs'])} | {b['cpu_time']:.1f} | "
                f"{base['cpu_time']:.1f} | {b['cpu_time'] / base['cpu_time']:.2f} |")
table = ("| pieces of | pieces | sheet width mm | sheet length mm | material used % | overlapping pairs | "
         "nest ms (CPU) | make_pattern ms (CPU) | nest / pattern |\n"
         "|---|---|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
text = open(sys.argv[2]).read()
begin, end = "<!-- nesting:begin -->\n", "<!-- nesting:end -->"
a, z = text.index(begin) + len(begin), text.index(end)
open(sys.argv[2], "w").write(text[:a] + table + text[z:])
print(table)
PY
