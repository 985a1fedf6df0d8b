#!/usr/bin/env bash
# The first seed's methods on meshes from the command line (issue 13, part 1): --curve takes a vertex
# path (v:I,J,...) or picked points (p:X,Y,Z/...), errors name the flag in one line, grid curves are
# refused on meshes and mesh curves on built-in surfaces, and the piece reports its initial curve.
# usage: mesh_curve_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# A bent sheet: 5 x 4 vertices on a cylinder of radius 20 (developable), rows of 5, 0-based index
# 5 * row + column.
python3 - "$TMP/sheet.obj" <<'PY'
import math, sys
with open(sys.argv[1], "w") as f:
    for r in range(4):
        for c in range(5):
            a = c * 0.3
            f.write(f"v {20 * math.sin(a):.9f} {10.0 * r:.9f} {20 * math.cos(a):.9f}\n")
    for r in range(3):
        for c in range(4):
            i = 5 * r + c + 1
            f.write(f"f {i} {i + 1} {i + 5}\nf {i + 1} {i + 6} {i + 5}\n")
PY
initial_curve() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(r['piece_details'][0]['initial_curve'])" "$1"; }
pieces() { python3 -c "import json,sys; print(json.load(open(sys.argv[1]))['pieces'])" "$1"; }

# A vertex path: the picks 0 and 15 (a column) are joined by the column's edges; one piece, no problem.
expect 0 - flatten "$TMP/sheet.obj" --method geodesic --curve v:0,15 --out "$TMP/a.obj" --report "$TMP/a.json" --strict
[ "$(initial_curve "$TMP/a.json")" = "v:0,5,10,15" ] && pass || fail "vertex path: initial curve $(initial_curve "$TMP/a.json")"
[ "$(pieces "$TMP/a.json")" = 1 ] && pass || fail "developable sheet in $(pieces "$TMP/a.json") pieces"
# Points snap to their nearest vertices (2 and 17, the middle column).
expect 0 - flatten "$TMP/sheet.obj" --method relax --curve p:11.8,0.2,19.1/11.8,30,19.1 --out "$TMP/b.obj" \
  --report "$TMP/b.json" --strict
[ "$(initial_curve "$TMP/b.json")" = "v:2,7,12,17" ] && pass || fail "point path: initial curve $(initial_curve "$TMP/b.json")"
# Errors name the flag, on one line.
expect 2 "--curve: $TMP/sheet.obj: curve v:0,20: vertex 20 outside the mesh (0..19)" \
  flatten "$TMP/sheet.obj" --method geodesic --curve v:0,20 --out "$TMP/c.obj"
expect 2 "--curve: curve v:0: expected v:I,J,..." flatten "$TMP/sheet.obj" --method geodesic --curve v:0 --out "$TMP/c.obj"
expect 2 "--curve: curve p:1,2/3,4,5: '1,2' is not a point x,y,z" \
  flatten "$TMP/sheet.obj" --method geodesic --curve p:1,2/3,4,5 --out "$TMP/c.obj"
expect 2 "--curve u=1: isoparametric curves need a built-in surface" \
  flatten "$TMP/sheet.obj" --method geodesic --curve u=1 --out "$TMP/c.obj"
expect 2 "--curve v:0,1: vertex and point curves need a mesh file" \
  flatten cone --method geodesic --curve v:0,1 --out "$TMP/c.obj"
expect 2 "--curve: method lscm grows no pieces" flatten "$TMP/sheet.obj" --method lscm --curve v:0,1 --out "$TMP/c.obj"
# The growth's bound on each face's isometric distortion (docs/bennis_on_meshes.md, step 4).
expect 0 - flatten "$TMP/sheet.obj" --method geodesic --max-face-distortion 1.5 --out "$TMP/e.obj" --strict
expect 0 - flatten "$TMP/sheet.obj" --method relax --max-face-distortion inf --out "$TMP/e.obj" --strict
expect 2 "--max-face-distortion" flatten "$TMP/sheet.obj" --method geodesic --max-face-distortion 0.5 --out "$TMP/e.obj"
expect 2 "--max-face-distortion: not an option of method lscm" \
  flatten "$TMP/sheet.obj" --method lscm --max-face-distortion 2 --out "$TMP/e.obj"
# The grid syntax keeps working on built-in surfaces.
expect 0 - flatten cone --method geodesic --curve u=3 --curve auto --out "$TMP/d.obj" --strict
# revolution refuses meshes with its reason.
expect 1 "revolution: needs a surface of revolution's isoparametric grid" \
  flatten "$TMP/sheet.obj" --method revolution --out "$TMP/c.obj"
finish
