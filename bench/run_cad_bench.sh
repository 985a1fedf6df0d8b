#!/usr/bin/env bash
# Regenerates the table "CAD faces" of bench/README.md: a B-spline face and a rational (NURBS) face
# evaluated with position, first and second derivatives through Open CASCADE (bench/bench_cad.cpp),
# beside the built-in cylinder and torus in the same run, on one core. Goal of issue 16: at least
# 1e6 points per second for the B-spline face.
# usage: bench/run_cad_bench.sh [build-dir]   (a Release build with UNFURL_CAD; default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_cad_bench >/dev/null
JSON=$(mktemp)
trap 'rm -f "$JSON"' EXIT
taskset -c 0 "$BUILD/bench/unfurl_cad_bench" --benchmark_format=json --benchmark_min_time=0.3 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON" 2>/dev/null \
  || "$BUILD/bench/unfurl_cad_bench" --benchmark_format=json --benchmark_min_time=0.3 \
       --benchmark_repetitions=3 --benchmark_report_aggregates_only=true >"$JSON"
python3 - "$JSON" bench/README.md <<'PY'
import json, sys
runs = {b["run_name"]: b for b in json.load(open(sys.argv[1]))["benchmarks"] if b.get("aggregate_name") == "median"}
rows = []
for bench in ("BM_CadDerivatives", "BM_CadSampleGrid"):
    base = runs.get(f"{bench}/cylinder_builtin/300")
    for name in ("cylinder_builtin", "torus_builtin", "bspline_face", "nurbs_face", "bspline_face_occt_d2",
                 "nurbs_face_occt_d2"):
        b = runs.get(f"{bench}/{name}/300")
        if not b or not base:
            continue
        rows.append(f"| {bench[6:]} | {name.replace('_', ' ')} 300x300 | {b['cpu_time']:.2f} | "
                    f"{b['points/s'] / 1e6:.2f} | {b['cpu_time'] / base['cpu_time']:.2f} |")
table = ("| what | surface | ms (CPU) | Mpoints/s | / built-in cylinder |\n"
         "|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
text = open(sys.argv[2]).read()
begin, end = "<!-- cad:begin -->\n", "<!-- cad:end -->"
a, z = text.index(begin) + len(begin), text.index(end)
open(sys.argv[2], "w").write(text[:a] + table + text[z:])
print(table)
PY
