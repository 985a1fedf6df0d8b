#!/usr/bin/env bash
# Regenerates the table "Curves (issue 14)" of bench/README.md: unfurl_curve_bench on one core
# (taskset -c 0), CPU time per call, with the curve's figures.
# usage: bench/run_curve_bench.sh [build-dir]   (a Release build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_curve_bench >/dev/null
OUT="$BUILD/bench/curve_bench"
mkdir -p "$OUT"
UNFURL_CGAL_MESH_DIR="${UNFURL_CGAL_MESH_DIR:-$BUILD/cgal_data/data/meshes}" taskset -c 0 "$BUILD/bench/unfurl_curve_bench" --benchmark_format=json --benchmark_min_time=0.5 >"$OUT/bench.json"
python3 - "$OUT/bench.json" bench/README.md <<'PY'
import datetime, json, re, sys
data = json.load(open(sys.argv[1]))
rows = {b["name"]: b for b in data["benchmarks"]}
ms = lambda b: b["cpu_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
base = ms(rows["BM_DrawCurveDijkstra"])
out = ["<!-- curves:begin -->",
       f"Measured {datetime.date.today()} on one core of this machine (load average {', '.join(f'{x:.1f}' for x in data['context'].get('load_avg', []))}),",
       f"Release, CPU time per call; the mesh is a {int(rows['BM_DrawCurve']['faces'])}-triangle sphere of radius 100 mm, the curve a",
       f"wavy loop sketched by 128 picks and drawn by shortest edge paths ({int(rows['BM_DrawCurve']['points'])} vertices; the long curve: 384 picks, 48 periods,",
       f"{int(rows['BM_SmoothLongCurve/1']['points_in'])} vertices). The cut: libcgal-demo's",
       f"mushroom.off ({int(rows['BM_CutAndFlatten/0']['faces'])} triangles, a disc) cut along {int(rows['BM_CutAndFlatten/0']['curves'])} isolines of x (4 levels) into {int(rows['BM_CutAndFlatten/0']['pieces'])} pieces,",
       f"then flatten_cut with lscm ({int(rows['BM_CutAndFlatten/1']['charts'])} charts, {int(rows['BM_CutAndFlatten/1']['problems'])} problems from check_flattening, which the time includes).",
       "",
       "| benchmark | CPU ms | / Dijkstra drawing (baseline) | points in -> out | steps (sweeps run) | turning before -> after (rad) | deviation, points / segments (mm) | problems |",
       "|---|---|---|---|---|---|---|---|"]
for name, label in [("BM_DrawCurveDijkstra", "128 legs by full Dijkstra (edge_distances, the drawing before A*; baseline)"),
                    ("BM_DrawCurve", "draw_surface_curve (128 A* legs)"),
                    ("BM_ProjectPicks", "project_to_surface, 128 picks"),
                    ("BM_SmoothCurve/1", "smooth_surface_curve, max_deviation 1 mm"),
                    ("BM_SmoothCurve/3", "smooth_surface_curve, max_deviation 3 mm"),
                    ("BM_SmoothCurveMonotone/1", "the same, monotone, max_deviation 1 mm"),
                    ("BM_SmoothCurveMonotone/3", "the same, monotone, max_deviation 3 mm"),
                    ("BM_SmoothCurveFree/1", "the same, free, max_deviation 1 mm"),
                    ("BM_SmoothCurveFree/3", "the same, free, max_deviation 3 mm"),
                    ("BM_SmoothLongCurve/1", "smooth_surface_curve, the long curve (384 picks), max_deviation 1 mm"),
                    ("BM_SmoothLongCurve/3", "smooth_surface_curve, the long curve, max_deviation 3 mm"),
                    ("BM_SmoothLongCurveMonotone/1", "the same, monotone, max_deviation 1 mm"),
                    ("BM_SmoothLongCurveMonotone/3", "the same, monotone, max_deviation 3 mm"),
                    ("BM_SmoothLongCurveFree/1", "the same, free, max_deviation 1 mm"),
                    ("BM_SmoothLongCurveFree/3", "the same, free, max_deviation 3 mm"),
                    ("BM_CutAndFlatten/0", "cut_along_curves alone (mushroom.off, the isolines)"),
                    ("BM_CutAndFlatten/1", "cut_along_curves + flatten_cut (lscm) of the pieces")]:
    b = rows[name]
    pts = f"{int(b['points_in'])} -> {int(b['points_out'])}" if "points_in" in b else ""
    sw = (str(int(b["sweeps"])) + (f" ({int(b['sweeps_run'])})" if "sweeps_run" in b else "")) if "sweeps" in b else ""
    tt = f"{b['turning_before']:.1f} -> {b['turning_after']:.2f}" if "turning_before" in b else ""
    dev = f"{b['deviation']:.4f} / {b['segment_deviation']:.4f}" if "deviation" in b else ""
    pr = str(int(b["problems"])) if "problems" in b else ""
    t = ms(b)
    out.append(f"| {label} | {t:.0f} | {t / base:.3f} | {pts} | {sw} | {tt} | {dev} | {pr} |" if t >= 10 else f"| {label} | {t:.3g} | {t / base:.2g} | {pts} | {sw} | {tt} | {dev} | {pr} |")
out.append("<!-- curves:end -->")
text = open(sys.argv[2]).read()
block = "\n".join(out)
if "<!-- curves:begin -->" in text:
    text = re.sub(r"<!-- curves:begin -->.*?<!-- curves:end -->", lambda m: block, text, flags=re.S)
else:
    text += "\n## Curves (issue 14)\n\n`bench/run_curve_bench.sh` (build/bench/unfurl_curve_bench, `bench/bench_curves.cpp`).\n\n" + block + "\n"
open(sys.argv[2], "w").write(text)
PY
echo "updated bench/README.md (curves)"
