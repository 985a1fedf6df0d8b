#!/usr/bin/env python3
"""Turns Google Benchmark JSON into the markdown tables of bench/README.md (section "Speed").

usage: format_tables.py BENCH.json BUILD_DIR README.md
Replaces everything between '<!-- speed:begin -->' and '<!-- speed:end -->' in README.md.

usage: format_tables.py --render BENCH.json README.md
From unfurl_render_bench run with repetitions (aggregates), replaces the section "Frame time (offscreen
llvmpipe)" between '<!-- frametime:begin -->' and '<!-- frametime:end -->'.
"""
import json
import subprocess
import sys


def replace_section(readme, begin, end, heading, out):
    import os
    text = open(readme).read() if os.path.exists(readme) else "# Benchmarks\n"
    block = begin + "\n" + "\n".join(out) + "\n" + end
    if begin in text:
        text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text = text.rstrip() + "\n\n" + heading + "\n\n" + block + "\n"
    open(readme, "w").write(text)


def render_tables(bench_json, readme):
    """Frame time, upload and piece-update tables of unfurl_render_bench (medians of the repetitions)."""
    data = json.load(open(bench_json))
    ctx = data["context"]
    med, cv, mins = {}, {}, {}
    for b in data["benchmarks"]:
        if b.get("run_type") != "aggregate":
            continue
        t = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        name = b["run_name"].removesuffix("/real_time")
        if b["aggregate_name"] == "median":
            med[name] = (t, b)
        elif b["aggregate_name"] == "min":
            mins[name] = t
        elif b["aggregate_name"] == "cv":
            cv[name] = b["real_time"]  # a fraction for the cv aggregate
    reps = next((b.get("repetitions") for b in data["benchmarks"] if "repetitions" in b), "?")

    def t(name):
        return med[name][0] if name in med else float("nan")

    def spread(name):  # "min, cv" of the repetitions
        lo = f"{mins[name]:.3g}, " if name in mins else ""
        return lo + (f"{100 * cv[name]:.0f}%" if name in cv else "?")

    sides = sorted({int(n.split("/")[-1]) for n in med if n.startswith("BM_Frame/")})
    tris = {n: int(med[f"BM_Frame/heat/{n}"][1]["triangles"]) for n in sides if f"BM_Frame/heat/{n}" in med}
    load = ", ".join(f"{x:.2f}" for x in ctx.get("load_avg", []))
    out = []
    out.append(f"Measured {ctx.get('date', '?')} on {ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz "
               f"(load average at the start {load}), "
               f"GL_RENDERER `{ctx.get('gl_renderer', '?')}`, GL_VERSION `{ctx.get('gl_version', '?')}`, "
               f"LP_NUM_THREADS {ctx.get('LP_NUM_THREADS', '?')}, {ctx.get('viewport', '?')}, "
               f"{ctx.get('msaa_samples', '?')}x MSAA (the `unfurl render` default). Wall time (llvmpipe draws on "
               f"its own threads), median of {reps} repetitions, in brackets the fastest repetition and the coefficient of variation. "
               "Meshes: the built-in torus on an n x n grid, Catmull UVs in mm, a per-face heat field "
               "(d_p / d_q), 8 pieces (bands of grid rows); no seam lines drawn. Ratios are against the "
               "baseline measured in the same run.\n")
    out.append("#### (a) One frame, buffers already on the GPU (render_scene + glFinish)\n")
    out.append("| mesh | triangles | split ms (min, cv) | heat ms (min, cv) | split fps | heat fps | split x baseline | heat x baseline "
               "| split, 8 piece buffers, x one buffer | heat, 8 piece buffers, x one buffer |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    bs, bh = t("BM_FrameBaseline/split"), t("BM_FrameBaseline/heat")
    out.append(f"| baseline: 2-triangle square | 2 | {bs:.2f} ({spread('BM_FrameBaseline/split')}) | "
               f"{bh:.2f} ({spread('BM_FrameBaseline/heat')}) | {1000 / bs:.0f} | {1000 / bh:.0f} | 1.00 | 1.00 |")
    for n in sides:
        s_, h_ = t(f"BM_Frame/split/{n}"), t(f"BM_Frame/heat/{n}")
        out.append(f"| torus {n}x{n} | {tris.get(n, '?')} | {s_:.2f} ({spread(f'BM_Frame/split/{n}')}) | "
                   f"{h_:.2f} ({spread(f'BM_Frame/heat/{n}')}) | {1000 / s_:.1f} | {1000 / h_:.1f} | "
                   f"{s_ / bs:.1f} | {h_ / bh:.1f} | {t(f'BM_FramePieces/split/{n}') / s_:.2f} | "
                   f"{t(f'BM_FramePieces/heat/{n}') / h_:.2f} |")
    out.append("")
    out.append("#### (b) One-time upload and (c) re-flattening one piece\n")
    out.append("Upload: `MeshBuffers(mesh, fields)` + glFinish (CPU mirrors, vertex adjacency, normals, UV "
               "outline, 6 vertex buffers of 3 #F corners). One piece: `update_uv` of its UV rows + "
               "`update_face_scalar` of its faces (1/8 of the mesh) + glFinish; all pieces: the same calls "
               "over the whole mesh. New triangles: the viewer's upload of one piece whose triangles changed, "
               "a `MeshBuffers` of that piece's own mesh (1/8 of the triangles) + glFinish.\n")
    out.append("| mesh | triangles | upload ms (min, cv) | upload / heat frame | one piece ms (min, cv) | all pieces ms (min, cv) "
               "| one piece / all pieces | one piece / upload | new triangles, one piece ms (min, cv) | new triangles / upload |")
    out.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for n in sides:
        up, one, al, h_ = t(f"BM_Upload/{n}"), t(f"BM_UpdatePiece/{n}"), t(f"BM_UpdateAll/{n}"), t(f"BM_Frame/heat/{n}")
        out.append(f"| torus {n}x{n} | {tris.get(n, '?')} | {up:.2f} ({spread(f'BM_Upload/{n}')}) | {up / h_:.2f} | "
                   f"{one:.3f} ({spread(f'BM_UpdatePiece/{n}')}) | {al:.2f} ({spread(f'BM_UpdateAll/{n}')}) | "
                   f"{one / al:.3f} | {one / up:.4f} | {t(f'BM_UploadPiece/{n}'):.2f} ({spread(f'BM_UploadPiece/{n}')}) | "
                   f"{t(f'BM_UploadPiece/{n}') / up:.3f} |")
    out.append("")
    replace_section(readme, "<!-- frametime:begin -->", "<!-- frametime:end -->",
                    "## Frame time (offscreen llvmpipe)\n\nRegenerate with `bench/run_benchmarks.sh build render`.", out)


if len(sys.argv) > 1 and sys.argv[1] == "--render":
    render_tables(sys.argv[2], sys.argv[3])
    sys.exit(0)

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
out.append("### Grid and mesh methods, one piece over the whole grid (points/s; ratio = time / catmull time)\n")
out.append("| surface | grid | points | method | time ms | points/s | x catmull |")
out.append("|---|---|---:|---|---:|---:|---:|")
for surface in ["cone", "hemisphere"]:
    for grid in ["61/21", "17/17", "100/100", "300/300", "1000/1000"]:
        base = rows.get(f"BM_FlattenOnePiece/cone_catmull/{grid}")
        for method in ["catmull", "revolution", "geodesic", "relax", "lscm", "arap"]:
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
