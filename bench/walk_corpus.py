#!/usr/bin/env python3
"""Walks every triangle mesh of a corpus with `unfurl flatten --method M` (automatic pieces) and
prints a Markdown table: mesh, faces, pieces, seam length, flipped triangles, overlaps, mean
isometric and conformal distortion, time, or the one-line reason the mesh was refused.

    bench/walk_corpus.py build/unfurl [--method lscm] [--timeout 120] [DIR ...]

DIRs default to build/cgal_data/data/meshes (libcgal-demo) and /usr/share/assimp/models
(assimp-testmodels). Files are taken by extension (.obj .off .gltf .glb .stl .ply); a format the
reader does not take is listed with its refusal like any other. Exit status 1 when a flattened mesh
has a flipped triangle or an overlap (a refusal is not a failure: it names its reason)."""
import argparse
import json
import os
import subprocess
import sys
import tempfile

EXTS = (".obj", ".off", ".gltf", ".glb", ".stl", ".ply")


def meshes(dirs):
    for d in dirs:
        for root, _, files in os.walk(d):
            for f in sorted(files):
                if f.lower().endswith(EXTS):
                    yield os.path.join(root, f)


def one_line(text):
    lines = [l.strip() for l in text.strip().splitlines() if l.strip()]
    line = lines[-1] if lines else "(no message)"
    return line.replace("|", "/")[:160]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("unfurl")
    ap.add_argument("dirs", nargs="*")
    ap.add_argument("--method", default="lscm")
    ap.add_argument("--timeout", type=float, default=120)
    a = ap.parse_args()
    dirs = a.dirs or ["build/cgal_data/data/meshes", "/usr/share/assimp/models"]
    print("| mesh | faces | pieces | seam (mm) | flips | overlaps | isometric | conformal | time (ms) | result |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    counts = {"clean": 0, "problems": 0, "refused": 0}
    bad = 0
    with tempfile.TemporaryDirectory() as tmp:
        out, rep = os.path.join(tmp, "out.obj"), os.path.join(tmp, "report.json")
        for path in meshes(dirs):
            name = next(os.path.basename(d.rstrip("/")) + "/" + os.path.relpath(path, d) for d in dirs
                        if os.path.abspath(path).startswith(os.path.abspath(d)))
            if os.path.exists(rep):
                os.remove(rep)
            cmd = [a.unfurl, "flatten", path, "--method", a.method, "--quiet", "--out", out, "--report", rep]
            try:
                p = subprocess.run(cmd, capture_output=True, text=True, timeout=a.timeout)
            except subprocess.TimeoutExpired:
                print(f"| {name} | | | | | | | | | not finished in {a.timeout:.0f} s |")
                counts["refused"] += 1
                continue
            if p.returncode != 0 or not os.path.exists(rep):
                print(f"| {name} | | | | | | | | | refused: {one_line(p.stderr)} |")
                counts["refused"] += 1
                continue
            j = json.load(open(rep))
            d = j["distortion"]
            flips = d["flipped"]
            overlaps = sum(x["count"] for x in j["problems"] if x["kind"] in ("overlap", "self_overlap"))
            fmt = lambda v: "" if v is None else f"{v:.4f}"
            result = "ok" if not j["problems"] else "problems: " + ", ".join(sorted(set(x["kind"] for x in j["problems"])))
            if flips or overlaps:
                bad += 1
            counts["clean" if not j["problems"] else "problems"] += 1
            print(f"| {name} | {j['triangles']} | {j['pieces']} | {j['seam_length_mm']:.1f} | {flips} | {overlaps} | "
                  f"{fmt(d['isometric']['mean'])} | {fmt(d['conformal']['mean'])} | {j['time_ms']:.0f} | {result} |")
            sys.stdout.flush()
    total = sum(counts.values())
    print(f"\n{total} meshes: {counts['clean']} flattened without problem, {counts['problems']} with a problem "
          f"reported, {counts['refused']} refused; {bad} with flipped triangles or overlaps")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
