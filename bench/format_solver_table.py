#!/usr/bin/env python3
"""The table "Mesh solvers (issue 13)" of bench/README.md from bench/run_solver_bench.sh's output.

usage: format_solver_table.py OUT_DIR "72 225 [708]" README.md
Replaces everything between '<!-- solvers:begin -->' and '<!-- solvers:end -->'.
"""
import datetime
import json
import os
import re
import sys

ROWS = [
    ("BM_LscmNormalEquations", "LSCM solve, old normal equations (baseline: 2n real unknowns, Eigen SimplicialLDLT)"),
    ("BM_LscmSolve", "LSCM solve, Hermitian form (n complex unknowns, CHOLMOD supernodal)"),
    ("BM_Lscm", "flatten_lscm (the whole method: solve, layout, checks)"),
    ("BM_LscmResolve", "LSCM re-solve, pins moved, factor kept"),
    ("BM_Arap", "flatten_arap (LSCM start, Laplacian factored once, iterations)"),
]
PEAK = [("mesh", "the mesh alone"), ("old", "old LSCM solve"), ("lscm", "flatten_lscm"), ("arap", "flatten_arap")]


def main(out_dir, sizes, readme):
    sizes = [int(s) for s in sizes.split()]
    data = json.load(open(os.path.join(out_dir, "bench.json")))
    ctx = data["context"]
    cpu, faces, extra = {}, {}, {}
    for b in data["benchmarks"]:
        name, n = b["name"].split("/")[:2]
        n = int(n)
        scale = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        cpu[(name, n)] = b["cpu_time"] * scale
        faces[n] = int(b["faces"])
        if name == "BM_Arap":
            extra[("iters", n)] = int(b.get("arap_iterations", b["iterations"]))
        if "max_diff_rel" in b:
            extra[("diff", n)] = b["max_diff_rel"]
    smallest = min(cpu.values())
    load = ctx.get("load_avg", [])
    out = [
        f"Measured {datetime.datetime.now(datetime.timezone.utc).isoformat(timespec='seconds')} on "
        f"{ctx.get('num_cpus')} CPUs at {ctx.get('mhz_per_cpu')} MHz, load average at the start "
        f"{', '.join(f'{x:.2f}' for x in load)} (other builds running: CPU times of a shared core), "
        f"one core (`taskset -c 0`, OMP_NUM_THREADS=1). Open hemisphere grids (radius 50 mm) of "
        + ", ".join(f"{n} x {n}" for n in sizes) + ". CPU ms per run, in brackets the ratio to the "
        f"smallest time of the table ({smallest:.2f} ms).",
        "",
        "| method | " + " | ".join(f"{faces.get(n, '?')} faces" for n in sizes) + " |",
        "|---|" + "---:|" * len(sizes),
    ]
    for key, label in ROWS:
        cells = []
        for n in sizes:
            t = cpu.get((key, n))
            cells.append("-" if t is None else f"{t:.1f} ({t / smallest:.0f})" if t / smallest >= 10
                         else f"{t:.2f} ({t / smallest:.1f})")
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    out.append("| old / new LSCM solve | " + " | ".join(
        f"{cpu[('BM_LscmNormalEquations', n)] / cpu[('BM_LscmSolve', n)]:.1f}"
        if ("BM_LscmNormalEquations", n) in cpu and ("BM_LscmSolve", n) in cpu else "-" for n in sizes) + " |")
    out.append("| max difference old / new map, relative to its size | " + " | ".join(
        f"{extra[('diff', n)]:.1e}" if ("diff", n) in extra else "-" for n in sizes) + " |")
    out.append("| ARAP iterations | " + " | ".join(str(extra.get(("iters", n), "-")) for n in sizes) + " |")
    out += ["", "Peak memory (maximum resident set size of one run, `/usr/bin/time -v`), MB; in brackets the "
            "method's own part (minus the mesh alone) per 1000 faces:", "",
            "| run | " + " | ".join(f"{faces.get(n, '?')} faces" for n in sizes) + " |",
            "|---|" + "---:|" * len(sizes)]
    rss = {}
    for m, _ in PEAK:
        for n in sizes:
            p = os.path.join(out_dir, f"peak_{m}_{n}.txt")
            if os.path.exists(p):
                mt = re.search(r"Maximum resident set size \(kbytes\): (\d+)", open(p).read())
                if mt:
                    rss[(m, n)] = int(mt.group(1)) / 1024
    for m, label in PEAK:
        cells = []
        for n in sizes:
            r = rss.get((m, n))
            if r is None:
                cells.append("-")
            elif m == "mesh":
                cells.append(f"{r:.0f}")
            else:
                own = (r - rss.get(("mesh", n), 0)) / (faces.get(n, 1) / 1000)
                cells.append(f"{r:.0f} ({own:.2f})")
        out.append(f"| {label} | " + " | ".join(cells) + " |")
    text = open(readme).read()
    begin, end = "<!-- solvers:begin -->", "<!-- solvers:end -->"
    block = begin + "\n" + "\n".join(out) + "\n" + end
    if begin in text:
        text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
    else:
        text = text.rstrip() + "\n\n## Mesh solvers (issue 13)\n\n" + block + "\n"
    open(readme, "w").write(text)


if __name__ == "__main__":
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    main(*sys.argv[1:])
