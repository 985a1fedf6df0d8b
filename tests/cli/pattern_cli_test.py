#!/usr/bin/env python3
"""`unfurl flatten --pattern` as a cutting room reads it: the DXF through ezdxf's audit (no error),
on the ASTM D6673 layers, its outlines equal to the pieces' (areas and lengths from the report);
the report's seams and nesting; the flags' refusals. Usage: pattern_cli_test.py UNFURL SCRATCH_DIR"""
import json
import math
import os
import subprocess
import sys

import ezdxf

unfurl, scratch = sys.argv[1], sys.argv[2]
os.makedirs(scratch, exist_ok=True)
failures = []


def check(cond, what):
    if not cond:
        failures.append(what)
        print("FAIL:", what)


def run(*args):
    return subprocess.run([unfurl, *args], capture_output=True, text=True)


def shoelace(pts):
    return 0.5 * sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1]
                     for i in range(len(pts)))


def perimeter(pts):
    return sum(math.dist(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts)))


base = ["flatten", "shoe-last", "--cut", "last-regions", "--method", "geodesic", "--grid", "41x31", "--quiet"]

# 1. DXF with a seam allowance: audit, layers, outlines against the report.
dxf, rep, obj = (os.path.join(scratch, n) for n in ("last.dxf", "last.json", "last.obj"))
r = run(*base, "--seam-allowance", "6", "--pattern", dxf, "--report", rep, "--out", obj)
check(r.returncode == 0, f"dxf run exit {r.returncode}: {r.stderr}")
doc = ezdxf.readfile(dxf)
check(doc.dxfversion == "AC1009", f"DXF version {doc.dxfversion}, expected AC1009 (R12)")
auditor = doc.audit()
check(len(auditor.errors) == 0, f"ezdxf audit errors: {[str(e) for e in auditor.errors]}")
# ezdxf 0.18 re-reading any R12 block POLYLINE (its own files too) "fixes" the SEQEND's owner: the one fix allowed
check(all(f.code == 202 and "SEQEND" in f.message for f in auditor.fixes), f"ezdxf audit fixes: {[f.message for f in auditor.fixes]}")
report = json.load(open(rep))
pieces = report["pattern_pieces"]
check([p["name"] for p in pieces] == ["sole", "interior", "exterior"], f"piece names {[p['name'] for p in pieces]}")
layers = {l.dxf.name for l in doc.layers}
check({"1", "4", "7", "14", "15"} <= layers, f"layers {sorted(layers)}")
blocks = [b for b in doc.blocks if b.name.startswith("PIECE")]
check(len(blocks) == 3, f"{len(blocks)} piece blocks")
for k, b in enumerate(blocks):
    by_layer = {}
    for e in b:
        by_layer.setdefault((e.dxf.layer, e.dxftype()), []).append(e)
    cut = [[(v.dxf.location.x, v.dxf.location.y) for v in e.vertices] for e in by_layer.get(("1", "POLYLINE"), [])]
    sew = [[(v.dxf.location.x, v.dxf.location.y) for v in e.vertices] for e in by_layer.get(("14", "POLYLINE"), [])]
    check(len(cut) == 1 and len(sew) == 1, f"piece {k}: {len(cut)} cut and {len(sew)} sew polylines")
    if cut and sew:
        p = pieces[k]
        check(abs(shoelace(sew[0]) - p["flat_area_mm2"]) < 1e-6 * p["flat_area_mm2"] + 1e-3,
              f"piece {k}: sew line area {shoelace(sew[0])} != flat area {p['flat_area_mm2']}")
        check(abs(perimeter(sew[0]) - p["sewing_perimeter_mm"]) < 1e-3, f"piece {k}: sew line length")
        check(abs(shoelace(cut[0]) - p["cut_area_mm2"]) < 1e-6 * p["cut_area_mm2"] + 1e-2,
              f"piece {k}: cut line area {shoelace(cut[0])} != {p['cut_area_mm2']}")
        check(shoelace(cut[0]) > p["flat_area_mm2"] + 6 * 0.95 * p["sewing_perimeter_mm"], f"piece {k}: allowance too small")
    check(len(by_layer.get(("7", "LINE"), [])) == 1, f"piece {k}: one grain line")
    check(len(by_layer.get(("4", "LINE"), [])) >= 4, f"piece {k}: notches")
    check(any(t.dxf.text.startswith("Piece Name: ") for t in by_layer.get(("1", "TEXT"), [])), f"piece {k}: name")

# 2. The report's seams: both flat lengths and the surface length.
seams = report["seams"]
check(len(seams) >= 2, f"{len(seams)} seams")
for s in seams:
    a, b = s["flat_length_mm"]
    check(abs(abs(a - b) - s["difference_mm"]) < 1e-9, "difference_mm")
    check(0.9 < a / s["length_3d_mm"] < 1.1 and 0.9 < b / s["length_3d_mm"] < 1.1, f"seam lengths {s}")
check(any(sorted(s["pieces"]) == [0, 1] for s in seams), "a seam joins the sole and the interior")

# 3. Nesting: the report, the mesh's texture coordinates inside the sheet.
rep2 = os.path.join(scratch, "nest.json")
obj2 = os.path.join(scratch, "nest.obj")
svg2 = os.path.join(scratch, "nest.svg")
r = run(*base, "--sheet-width", "450", "--spacing", "4", "--pattern", svg2, "--report", rep2, "--out", obj2)
check(r.returncode == 0, f"nest run exit {r.returncode}: {r.stderr}")
n = json.load(open(rep2))["nesting"]
check(n["sheet_width_mm"] == 450 and n["overlapping_pairs"] == 0, f"nesting {n}")
check(0 < n["material_used_percent"] <= 100 and n["sheet_length_mm"] > 0, f"nesting {n}")
vt = [tuple(map(float, l.split()[1:3])) for l in open(obj2) if l.startswith("vt ")]
check(min(u for u, _ in vt) >= 2 - 1e-6 and max(u for u, _ in vt) <= 448 + 1e-6, "vt inside the sheet's width")
check(max(v for _, v in vt) <= n["sheet_length_mm"] + 1e-6 and min(v for _, v in vt) >= -1e-6, "vt inside the sheet's length")
check(json.load(open(rep2))["problems"] == [], "nested result has problems")

# 3b. The mesh's texture coordinates do not depend on a pattern option: --seam-allowance lays the
# pattern apart for its cut lines, the OBJ keeps the flattening's layout; nesting (asked) is the
# layout of every output.
plain_obj, allow_obj, allow_dxf = (os.path.join(scratch, n) for n in ("plain.obj", "allow.obj", "allow.dxf"))
r = run(*base, "--out", plain_obj)
check(r.returncode == 0, f"plain run exit {r.returncode}: {r.stderr}")
r = run(*base, "--seam-allowance", "6", "--pattern", allow_dxf, "--out", allow_obj)
check(r.returncode == 0 and "overlap" not in r.stderr, f"allowance run exit {r.returncode}: {r.stderr}")
check(open(plain_obj).read() == open(allow_obj).read(), "--seam-allowance changed the OBJ")
check(open(plain_obj).read() != open(obj2).read(), "--sheet-width left the OBJ's layout")
allow_doc = ezdxf.readfile(allow_dxf)
cuts = [[(v.dxf.location.x, v.dxf.location.y) for v in e.vertices] for b in allow_doc.blocks if b.name.startswith("PIECE")
        for e in b if e.dxf.layer == "1" and e.dxftype() == "POLYLINE"]
check(len(cuts) == 3, f"{len(cuts)} cut lines in the allowance pattern")

# 3c. Mirroring only when asked: without --mirror-pieces no piece is mirrored (report, DXF labels);
# with it, on a 250 mm sheet, one piece mirrored makes the sheet shorter (537.6 -> 517.3 mm when
# measured), with no overlap and no problem (a mirrored piece's clockwise triangles are no flips), and
# the report, the DXF labels and the nesting agree on which are mirrored.
def dxf_texts(path):
    return [t.dxf.text for b in ezdxf.readfile(path).blocks for t in b if t.dxftype() == "TEXT"]
for mirror in (False, True):
    d, j = (os.path.join(scratch, f"mirror{int(mirror)}.{e}") for e in ("dxf", "json"))
    r = run(*base, "--sheet-width", "250", *(["--mirror-pieces"] if mirror else []), "--pattern", d, "--report", j,
            "--out", os.path.join(scratch, f"mirror{int(mirror)}.obj"))
    check(r.returncode == 0, f"mirror={mirror} run exit {r.returncode}: {r.stderr}")
    rm = json.load(open(j))
    flags = [q["mirrored"] for q in rm["pattern_pieces"]]
    labels = sum(1 for t in dxf_texts(d) if t.startswith("Piece Name:") and t.endswith("(mirrored)"))
    check(rm["nesting"]["mirrored_pieces"] == sum(flags) == labels, f"mirror={mirror}: {rm['nesting']}, {flags}, {labels} labels")
    check(mirror or sum(flags) == 0, f"unasked mirror: {flags}")
    check(rm["nesting"]["overlapping_pairs"] == 0 and rm["problems"] == [], f"mirror={mirror}: {rm['nesting']} {rm['problems']}")
    check(rm["distortion"]["flipped"] == 0, f"mirror={mirror}: flipped {rm['distortion']['flipped']}")
    if not mirror:
        unmirrored_length = rm["nesting"]["sheet_length_mm"]
    else:
        check(rm["nesting"]["sheet_length_mm"] < unmirrored_length - 1 and sum(flags) >= 1,
              f"mirroring saved nothing: {rm['nesting']} against {unmirrored_length} mm")

# 5. A result of many pieces (1600 squares apart, sides 5..11 mm): the report has every piece, its
# triangles and area, its pattern piece with the allowance's mitred cut line, no seam and no problem.
# (The pattern's overlap check once tested every pair of cut lines: 3728 pieces took 17 s.)
squares, sq_rep = os.path.join(scratch, "squares.off"), os.path.join(scratch, "squares.json")
n_sq, allowance = 1600, 2.0
side = [5.0 + k % 7 for k in range(n_sq)]
with open(squares, "w") as f:
    f.write(f"OFF\n{4 * n_sq} {2 * n_sq} 0\n")
    for k in range(n_sq):
        x, y, s = 20.0 * (k % 40), 20.0 * (k // 40), side[k]
        f.write(f"{x} {y} 0\n{x + s} {y} 0\n{x + s} {y + s} 0\n{x} {y + s} 0\n")
    for k in range(n_sq):
        f.write(f"3 {4 * k} {4 * k + 1} {4 * k + 2}\n3 {4 * k} {4 * k + 2} {4 * k + 3}\n")
r = run("flatten", squares, "--method", "lscm", "--seam-allowance", str(allowance), "--pattern",
        os.path.join(scratch, "squares.svg"), "--report", sq_rep, "--out", os.path.join(scratch, "squares.obj"), "--quiet")
check(r.returncode == 0 and r.stderr == "", f"squares run exit {r.returncode}: {r.stderr}")
rep = json.load(open(sq_rep))
details, ppieces = rep["piece_details"], rep["pattern_pieces"]
check(rep["pieces"] == n_sq and len(details) == n_sq and len(ppieces) == n_sq,
      f"squares: {rep['pieces']} pieces, {len(details)} details, {len(ppieces)} pattern pieces")
check(rep["problems"] == [] and rep["seams"] == [], f"squares: problems {rep['problems'][:3]}, seams {rep['seams'][:3]}")
check(abs(rep["distortion"]["area_3d_mm2"] - sum(s * s for s in side)) < 1e-6, "squares: total area")
check(all(d["triangles"] == 2 and d["distortion"]["flipped"] == 0 for d in details), "squares: two unflipped triangles each")
check(sorted(round(p["flat_area_mm2"], 6) for p in ppieces) == sorted(s * s for s in side), "squares: flat areas")
for d, p in zip(details, ppieces):  # piece k of the report is piece k of the pattern
    s = math.sqrt(p["flat_area_mm2"])
    ok = (abs(d["distortion"]["area_3d_mm2"] - p["flat_area_mm2"]) < 1e-9 and abs(p["sewing_perimeter_mm"] - 4 * s) < 1e-9
          and abs(p["cut_area_mm2"] - (s + 2 * allowance) ** 2) < 1e-3)
    check(ok, f"squares: {p['name']}: area {p['flat_area_mm2']}, perimeter {p['sewing_perimeter_mm']}, cut area {p['cut_area_mm2']}")
    if not ok:
        break

# 4. Refusals: one line, exit 2 for usage, 1 for a piece wider than the sheet.
for args, code, text in [
    (["--page", "a4", "--pattern", os.path.join(scratch, "x.svg")], 2, "--page tiles a PDF"),
    (["--pattern", os.path.join(scratch, "x.png")], 2, ".svg, .pdf or .dxf"),
    (["--seam-allowance", "-1", "--pattern", os.path.join(scratch, "x.svg")], 2, "--seam-allowance"),
    (["--notch-spacing", "5"], 2, "needs --pattern"),
    (["--spacing", "5"], 2, "needs --sheet-width"),
    (["--mirror-pieces"], 2, "--mirror-pieces needs --sheet-width"),
    (["--sheet-width", "30"], 1, "more than the sheet's 30.0 mm"),
]:
    r = run(*base, *args, "--out", os.path.join(scratch, "x.obj"))
    lines = r.stderr.strip().splitlines()
    check(r.returncode == code and len(lines) == 1 and text in r.stderr, f"{args}: exit {r.returncode}, stderr {r.stderr!r}")

print(f"{len(failures)} failure(s)")
sys.exit(1 if failures else 0)
