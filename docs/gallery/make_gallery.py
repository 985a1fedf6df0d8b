#!/usr/bin/env python3
"""Renders the gallery of docs/gallery: for every *.surface file, its Gaussian curvature as a heat
map (images/NAME_gauss.png) and its flattening beside Catmull's mapping (images/NAME_split.png),
and rewrites the table of README.md between its gallery markers with each surface's curvature range
and the distortion of its flattening (from `unfurl flatten --report`).

    docs/gallery/make_gallery.py [BUILD_DIR]      (default: build)
"""
import json
import pathlib
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
METHOD = "geodesic"


def run(unfurl, *args):
    subprocess.run([str(unfurl), *args, "--quiet"], check=True, stdout=subprocess.DEVNULL)


def main():
    build = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "build").resolve()
    unfurl = build / "unfurl"
    images = HERE / "images"
    images.mkdir(exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for surface in sorted(HERE.glob("*.surface")):
            stem = surface.stem
            run(unfurl, "render", str(surface), "--view", "heat:gauss", "--size", "640x400",
                "--out", str(images / f"{stem}_gauss.png"))
            run(unfurl, "render", str(surface), "--method", METHOD, "--view", "split", "--size", "960x400",
                "--out", str(images / f"{stem}_split.png"))
            report = pathlib.Path(tmp) / f"{stem}.json"
            fields = pathlib.Path(tmp) / f"{stem}.csv"
            run(unfurl, "flatten", str(surface), "--method", METHOD, "--out", str(pathlib.Path(tmp) / f"{stem}.obj"),
                "--report", str(report), "--vertex-fields", str(fields))
            r = json.loads(report.read_text())
            lines = fields.read_text().splitlines()
            col = lines[0].split(",").index("gauss")
            ks = [float(line.split(",")[col]) for line in lines[1:] if line.split(",")[col] not in ("", "nan")]
            d = r["distortion"]
            lo, hi = (0.0 if k == 0 else k for k in (min(ks), max(ks)))  # no "-0"
            rows.append(f"| [{r['input']}]({surface.name}) | {lo:.3g} .. {hi:.3g} | {r['pieces']} | "
                        f"{d['edge_length_error']['mean']:.2g} | {d['isometric']['mean']:.4f} | "
                        f"{len(r['problems'])} |")
            print(f"{stem}: {r['pieces']} piece(s), edge-length error {d['edge_length_error']['mean']:.2g}")
    table = ("| surface | K (1/mm^2) | pieces | edge-length error (mean) | isometric (mean) | problems |\n"
             "|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")
    readme = HERE / "README.md"
    text = readme.read_text()
    begin, end = "<!-- gallery:begin -->\n", "<!-- gallery:end -->"
    a, b = text.index(begin) + len(begin), text.index(end)
    readme.write_text(text[:a] + table + text[b:])


if __name__ == "__main__":
    main()
