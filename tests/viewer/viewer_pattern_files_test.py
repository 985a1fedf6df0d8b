#!/usr/bin/env python3
"""The viewer writes the command line's pattern files: for the same surface, method and pattern
options, `unfurl-viewer --pattern FILE` (under Xvfb, the Pattern panel's writer) writes the SVG, PDF
and DXF that `unfurl flatten --pattern FILE` writes, byte for byte (the PDF's creation date aside),
and prints the same seams; a result that makes no pattern fails with one line.
Usage: viewer_pattern_files_test.py XVFB_RUN VIEWER UNFURL SCRATCH_DIR"""
import os
import re
import subprocess
import sys

xvfb, viewer, unfurl, scratch = sys.argv[1:5]
os.makedirs(scratch, exist_ok=True)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def comparable(path):
    data = open(path, "rb").read()
    data = re.sub(rb'id="surface[0-9]+"', b"", data)  # cairo numbers its surfaces through the process
    if path.endswith(".pdf"):  # cairo stamps the time of writing
        data = re.sub(rb"/CreationDate \(D:[^)]*\)", b"", data)
        data = re.sub(rb"/ModDate \(D:[^)]*\)", b"", data)
    return data


def seams(text):
    return sorted(l.strip() for l in text.splitlines() if l.strip().startswith("seam "))


cases = [
    ("sphere", ["--method", "geodesic"], ["--seam-allowance", "5", "--notch-spacing", "30"]),
    ("sphere", ["--method", "geodesic"], ["--grain", "20", "--page", "a4"]),
    ("shoe-last", ["--method", "relax"], ["--seam-allowance", "4", "--sheet-width", "600", "--spacing", "4"]),
]
for k, (surface, method, opts) in enumerate(cases):
    for ext in ("svg", "pdf", "dxf"):
        if "--page" in opts and ext != "pdf":
            continue
        ours = os.path.join(scratch, f"viewer_{k}.{ext}")
        theirs = os.path.join(scratch, f"cli_{k}.{ext}")
        for p in (ours, theirs):
            if os.path.exists(p):
                os.remove(p)
        v = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x800x24", viewer, "--surface", surface, *method, *opts,
                            "--frames", "2", "--size", "800x500", "--hide-panels", "--pattern", ours],
                           capture_output=True, text=True, timeout=240)
        c = subprocess.run([unfurl, "flatten", surface, *method, *opts, "--quiet", "--pattern", theirs,
                            "--out", os.path.join(scratch, f"cli_{k}.obj")], capture_output=True, text=True, timeout=240)
        check(v.returncode == 0, f"case {k} {ext}: viewer exit {v.returncode}: {v.stderr}")
        check(c.returncode == 0, f"case {k} {ext}: unfurl exit {c.returncode}: {c.stderr}")
        if v.returncode or c.returncode:
            continue
        check(comparable(ours) == comparable(theirs), f"case {k} {ext}: {ours} differs from {theirs}")
        check(seams(v.stdout) != [] and [s.replace("  OVER", "") for s in seams(v.stdout)] == seams(c.stdout),
              f"case {k}: seams\n{seams(v.stdout)}\n{seams(c.stdout)}")

# A result that makes no pattern (a piece wider than the sheet): one line naming the reason, exit 1,
# no file.
narrow = os.path.join(scratch, "narrow.svg")
v = subprocess.run([xvfb, "-a", "-s", "-screen 0 1280x800x24", viewer, "--surface", "cone", "--sheet-width", "30",
                    "--frames", "2", "--hide-panels", "--pattern", narrow], capture_output=True, text=True, timeout=240)
lines = v.stderr.strip().splitlines()
check(v.returncode == 1 and len(lines) == 1 and "more than the sheet's 30.0 mm" in v.stderr,
      f"narrow sheet: exit {v.returncode}, {v.stderr!r}")
check(not os.path.exists(narrow), "narrow sheet: a file was written")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
