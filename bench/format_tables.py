#!/usr/bin/env python3
"""Turns Google Benchmark JSON into the markdown tables of bench/README.md (section "Speed").

usage: format_tables.py BENCH.json BUILD_DIR README.md
Replaces everything between '<!-- speed:begin -->' and '<!-- speed:end -->' in README.md.
"""
import json
import subprocess
import sys

bench_json, build_dir, readme = sys.argv[1], sys.argv[2], sys.argv[3]
data = json.load(open(bench_json))
rows = {b["name"]: b for b in data["benchmarks"] if b.get("run_type", "iteration") == "iteration"}
ctx = data["context"]


def ms(b):
    t = b["cpu_time"]
    unit = b.get("time_unit", "ns")
    return t * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[unit]


out = []
out.append(f"Measured on {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, "
           f"{ctx.get('library_build_type', '?')} Google Benchmark, one core (taskset), CPU time. "
           "Ratios are against the baseline measured in the same run.\n")

# Grid methods: one piece covering the grid, points per second, ratio to Catmull's mapping.
out.append("### Grid methods, one piece over the whole grid (points/s; ratio = time / catmull time)\n")
out.append("| surface | grid | points | method | time ms | points/s | x catmull |")
out.append("|---|---|---:|---|---:|---:|---:|")
for surface in ["cone", "hemisphere"]:
    for grid in ["61/21", "17/17", "100/100", "300/300", "1000/1000"]:
        base = rows.get(f"BM_FlattenOnePiece/cone_catmull/{grid}")
        for method in ["catmull", "revolution", "geodesic", "relax"]:
            b = rows.get(f"BM_FlattenOnePiece/{surface}_{method}/{grid}")
            if not b or (surface == "hemisphere" and method == "catmull"):
                continue
            nu, nv = grid.split("/")
            pts = int(nu) * int(nv)
            ratio = ms(b) / ms(base) if base else float("nan")
            out.append(f"| {surface} | {nu}x{nv} | {pts} | {method} | {ms(b):.3f} | {b['points/s']:.3g} | {ratio:.2f} |")
out.append("")
out.append("Paper (GOULD 9000): cone of 1281 points 0.05 s (revolution), 0.5 s (geodesic); hemisphere of about "
           "300 points 0.008 s and 0.2 s. Rows 61x21 (1281 points) and 17x17 (289 points) are those grids.\n")

out.append("### Relaxation\n")
out.append("| benchmark | time ms |")
out.append("|---|---:|")
for name, b in rows.items():
    if "Relax" in name:
        out.append(f"| {name} | {ms(b):.3f} |")
out.append("")

out.append("### Automatic piece placement on the shoe last (81x41, geodesic, threshold 0.03)\n")
out.append("| rule | pieces | time ms |")
out.append("|---|---:|---:|")
for rule in ["largest_piece", "least_kg"]:
    b = rows.get(f"BM_AutoCover/{rule}")
    if b:
        out.append(f"| {rule} | {int(b['pieces'])} | {ms(b):.2f} |")
out.append("")

out.append("### Sampling, analysis and topology\n")
out.append("| benchmark | time ms | rate |")
out.append("|---|---:|---:|")
for name, b in rows.items():
    if name.startswith(("BM_SampleGrid", "BM_Catmull", "BM_AffineDistortion", "BM_SummarizeDistortion",
                        "BM_EdgeTopology", "BM_Validate")):
        rate = b.get("points/s") or b.get("tris/s")
        rate_s = f"{rate:.3g}/s" if rate else f"{int(b.get('triangles', 0))} triangles"
        out.append(f"| {name} | {ms(b):.2f} | {rate_s} |")
out.append("")

text = open(readme).read() if __import__("os").path.exists(readme) else "# Benchmarks\n"
begin, end = "<!-- speed:begin -->", "<!-- speed:end -->"
block = begin + "\n" + "\n".join(out) + "\n" + end
if begin in text:
    text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
else:
    text = text.rstrip() + "\n\n## Speed\n\nRegenerate with `bench/run_benchmarks.sh`.\n\n" + block + "\n"
open(readme, "w").write(text)
