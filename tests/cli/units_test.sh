#!/usr/bin/env bash
# Mesh files carry no unit (issue 13, item 5): --units mm|cm|m|in says what the numbers are, and the
# coordinates are multiplied by 1, 10, 1000, 25.4 into the project's millimetres. The same mesh at
# --units m flattens to flat lengths and areas 1000x / 10^6x those at mm (the default), the reports say
# the unit, STL and PLY copies of the mesh give the same result, and built-in surfaces, misspelt units
# and commands without mesh input refuse the flag with one line.
# usage: units_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# The hemisphere of radius 50 sampled 8x8, written as OFF by unfurl and as binary STL and binary PLY
# by this script (unfurl writes neither).
expect 0 - sample hemisphere --grid 8x8 --out "$TMP/h.off"
python3 - "$TMP/h.off" "$TMP/h.stl" "$TMP/h.ply" <<'PY'
import struct, sys
w = open(sys.argv[1]).read().split()
nv, nf = int(w[1]), int(w[2])
V = [tuple(float(x) for x in w[4 + 3 * i:7 + 3 * i]) for i in range(nv)]
p = 4 + 3 * nv
F = [tuple(int(x) for x in w[p + 4 * k + 1:p + 4 * k + 4]) for k in range(nf)]
with open(sys.argv[2], "wb") as f:
    f.write(b"solid (a binary STL all the same)".ljust(80) + struct.pack("<I", nf))
    for t in F:
        f.write(struct.pack("<3f", 0, 0, 0) + b"".join(struct.pack("<3f", *V[i]) for i in t) + b"\0\0")
with open(sys.argv[3], "wb") as f:
    f.write(f"ply\nformat binary_big_endian 1.0\nelement vertex {nv}\nproperty double x\nproperty double y\n"
            f"property double z\nelement face {nf}\nproperty list uchar int vertex_indices\nend_header\n".encode())
    f.write(b"".join(struct.pack(">3d", *v) for v in V) + b"".join(struct.pack(">B3i", 3, *t) for t in F))
PY

# flat_ratio A.obj B.obj: the largest |length_B / length_A - R| over the flat (vt) edges of the faces,
# printed as the median ratio R and that deviation.
flat_ratio() {
  python3 - "$1" "$2" <<'PY'
import math, sys
def edges(path):
    vt, out = [], []
    for line in open(path):
        s = line.split()
        if s and s[0] == "vt":
            vt.append((float(s[1]), float(s[2])))
        elif s and s[0] == "f":
            c = [int(x.split("/")[1]) - 1 for x in s[1:]]
            out += [math.dist(vt[c[i]], vt[c[(i + 1) % 3]]) for i in range(3)]
    return out
a, b = edges(sys.argv[1]), edges(sys.argv[2])
r = sorted(y / x for x, y in zip(a, b))
med = r[len(r) // 2]
print(f"{med:.9g} {max(abs(x - med) for x in r) / med:.3g}")
PY
}
json_field() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(eval('r' + sys.argv[2]))" "$1" "$2"; }

for f in h.off h.stl h.ply; do
  expect 0 - flatten "$TMP/$f" --method lscm --out "$TMP/$f.mm.obj" --report "$TMP/$f.mm.json"
  expect 0 - flatten "$TMP/$f" --method lscm --units m --out "$TMP/$f.m.obj" --report "$TMP/$f.m.json"
  read -r ratio dev < <(flat_ratio "$TMP/$f.mm.obj" "$TMP/$f.m.obj")
  python3 -c "import sys; sys.exit(not (abs($ratio - 1000) < 1e-6 and $dev < 1e-9))" && pass ||
    fail "$f: flat lengths at --units m / mm = $ratio (spread $dev), want 1000"
  [ "$(json_field "$TMP/$f.mm.json" "['input_units']")" = mm ] && pass || fail "$f: default report unit is not mm"
  [ "$(json_field "$TMP/$f.m.json" "['input_units']")" = m ] && pass || fail "$f: --units m report does not say m"
  a_mm=$(json_field "$TMP/$f.mm.json" "['distortion']['area_3d_mm2']")
  a_m=$(json_field "$TMP/$f.m.json" "['distortion']['area_3d_mm2']")
  python3 -c "import sys; sys.exit(not abs($a_m / $a_mm - 1e6) < 1e-3)" && pass ||
    fail "$f: surface area at m / mm = $a_m / $a_mm, want 10^6"
done
# The hemisphere of radius 50 mm has area 2 pi 50^2 = 15708 mm^2; its 8x8 sampling a little less.
python3 -c "import sys, math; a = $(json_field "$TMP/h.stl.mm.json" "['distortion']['area_3d_mm2']"); sys.exit(not 0.9 * 2 * math.pi * 2500 < a < 2 * math.pi * 2500)" &&
  pass || fail "STL hemisphere area is not about 15708 mm^2"
# The PLY (double) copy flattens exactly as the OFF does.
read -r ratio dev < <(flat_ratio "$TMP/h.off.mm.obj" "$TMP/h.ply.mm.obj")
python3 -c "import sys; sys.exit(not (abs($ratio - 1) < 1e-12 and $dev < 1e-12))" && pass || fail "PLY flat lengths differ from OFF: $ratio $dev"
# STL's welded vertices come in another order (LSCM then pins others): compare the surface area.
python3 -c "import sys; sys.exit(not abs($(json_field "$TMP/h.stl.mm.json" "['distortion']['area_3d_mm2']") / $(json_field "$TMP/h.off.mm.json" "['distortion']['area_3d_mm2']") - 1) < 1e-6)" &&
  pass || fail "STL surface area differs from OFF's"

# analyze: positions and (with --scale physical) UVs in the file's unit; the figures do not change,
# the areas scale by 25.4^2 at --units in, and the JSON says the unit.
expect 0 - analyze "$TMP/h.off.mm.obj" --scale physical --json
cp "$TMP/out" "$TMP/an_mm.json"
expect 0 - analyze "$TMP/h.off.mm.obj" --scale physical --json --units in
cp "$TMP/out" "$TMP/an_in.json"
[ "$(json_field "$TMP/an_in.json" "['input_units']")" = in ] && pass || fail "analyze --json does not say in"
python3 - "$TMP/an_mm.json" "$TMP/an_in.json" <<'PY' && pass || fail "analyze --units in: areas are not 25.4^2 x, or the distortion changed"
import json, sys
a, b = (json.load(open(p))["distortion"] for p in sys.argv[1:])
ok = abs(b["area_3d_mm2"] / a["area_3d_mm2"] - 25.4 ** 2) < 1e-9 * 25.4 ** 2
ok &= abs(b["area_flat_mm2"] / a["area_flat_mm2"] - 25.4 ** 2) < 1e-9 * 25.4 ** 2
ok &= abs(b["conformal"]["mean"] - a["conformal"]["mean"]) < 1e-9
sys.exit(not ok)
PY

# info: the bounding box in mm, with the unit it was read in.
expect 0 - info "$TMP/h.stl" --units cm
grep -q "^  size: 475.242 x 974.928 x 1000 mm (coordinates read in cm)$" "$TMP/out" && pass || fail "info --units cm: $(cat "$TMP/out")"
expect 0 - info "$TMP/h.ply"
grep -q "^  size: 47.5242 x 97.4928 x 100 mm (coordinates read in mm)$" "$TMP/out" && pass || fail "info default unit: $(cat "$TMP/out")"

# Refusals, one line each, exit 2.
expect 2 "--units applies to mesh files only: the built-in surface cone is in millimetres" flatten cone --units m --out "$TMP/x.obj"
expect 2 "--units applies to mesh files only" render cone --units cm --out "$TMP/x.png"
expect 2 "--units: unknown unit 'inch' (did you mean in?; units: mm, cm, m, in)" flatten "$TMP/h.stl" --units inch --out "$TMP/x.obj"
expect 2 "--units: unknown unit 'M' (did you mean m?" info "$TMP/h.stl" --units M
expect 2 "unknown option --units" sample cone --units m --out "$TMP/x.obj"
[ ! -e "$TMP/x.obj" ] && pass || fail "a refused run wrote its output"
# Bad mesh files: one line naming the file.
head -c 300 "$TMP/h.stl" >"$TMP/cut.stl"
expect 1 "$TMP/cut.stl: truncated binary STL: header declares 84 facets (84 + 50 x 84 = 4284 bytes), the file has 300 (nor ASCII STL: line 1: file ends before 'endsolid')" info "$TMP/cut.stl"
printf 'ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n' >"$TMP/bad.ply"
expect 1 "$TMP/bad.ply: line 13: face 0 index 7 out of range (3 vertices)" flatten "$TMP/bad.ply" --method lscm --out "$TMP/x.obj"

finish
