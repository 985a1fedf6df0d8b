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

for f in h.off h.stl h.ply; do
  expect 0 - flatten "$TMP/$f" --method lscm --out "$TMP/$f.mm.obj" --report "$TMP/$f.mm.json"
  expect 0 - flatten "$TMP/$f" --method lscm --units m --out "$TMP/$f.m.obj" --report "$TMP/$f.m.json"
done
# analyze: positions and (with --scale physical) UVs in the file's unit; the figures do not change,
# the areas scale by 25.4^2 at --units in, and the JSON says the unit.
expect 0 - analyze "$TMP/h.off.mm.obj" --scale physical --json
cp "$TMP/out" "$TMP/an_mm.json"
expect 0 - analyze "$TMP/h.off.mm.obj" --scale physical --json --units in
cp "$TMP/out" "$TMP/an_in.json"

# The numbers, checked in one go (one line per check: "ok" or what failed).
python3 - "$TMP" >"$TMP/checks" <<'PY'
import json, math, sys
tmp = sys.argv[1]
def check(ok, what):
    print("ok" if ok else "FAIL " + what)
def flat_edges(path):
    vt, out = [], []
    for line in open(path):
        s = line.split()
        if s and s[0] == "vt":
            vt.append((float(s[1]), float(s[2])))
        elif s and s[0] == "f":
            c = [int(x.split("/")[1]) - 1 for x in s[1:]]
            out += [math.dist(vt[c[i]], vt[c[(i + 1) % 3]]) for i in range(3)]
    return out
def ratios(a, b):  # median of the flat edge-length ratios b/a and their largest relative spread
    r = sorted(y / x for x, y in zip(flat_edges(a), flat_edges(b)))
    med = r[len(r) // 2]
    return med, max(abs(x - med) for x in r) / med
rep = lambda f, u: json.load(open(f"{tmp}/{f}.{u}.json"))
for f in ("h.off", "h.stl", "h.ply"):
    med, dev = ratios(f"{tmp}/{f}.mm.obj", f"{tmp}/{f}.m.obj")
    check(abs(med - 1000) < 1e-6 and dev < 1e-9, f"{f}: flat lengths at --units m / mm = {med} (spread {dev}), want 1000")
    check(rep(f, "mm")["input_units"] == "mm", f"{f}: default report unit is not mm")
    check(rep(f, "m")["input_units"] == "m", f"{f}: --units m report does not say m")
    a_mm, a_m = (rep(f, u)["distortion"]["area_3d_mm2"] for u in ("mm", "m"))
    check(abs(a_m / a_mm - 1e6) < 1e-3, f"{f}: surface area at m / mm = {a_m} / {a_mm}, want 10^6")
# The hemisphere of radius 50 mm has area 2 pi 50^2 = 15708 mm^2; its 8x8 sampling a little less.
a = rep("h.stl", "mm")["distortion"]["area_3d_mm2"]
check(0.9 * 2 * math.pi * 2500 < a < 2 * math.pi * 2500, f"STL hemisphere area {a} is not about 15708 mm^2")
# The PLY (double) copy flattens exactly as the OFF does; STL's welded vertices come in another
# order (LSCM then pins others): compare its surface area.
med, dev = ratios(f"{tmp}/h.off.mm.obj", f"{tmp}/h.ply.mm.obj")
check(abs(med - 1) < 1e-12 and dev < 1e-12, f"PLY flat lengths differ from OFF: {med} {dev}")
a_off = rep("h.off", "mm")["distortion"]["area_3d_mm2"]
check(abs(a / a_off - 1) < 1e-6, f"STL surface area {a} differs from OFF's {a_off}")
b_mm, b_in = (json.load(open(f"{tmp}/an_{u}.json")) for u in ("mm", "in"))
check(b_in["input_units"] == "in" and b_mm["input_units"] == "mm", "analyze --json does not state the unit")
d_mm, d_in = b_mm["distortion"], b_in["distortion"]
for k in ("area_3d_mm2", "area_flat_mm2"):
    check(abs(d_in[k] / d_mm[k] - 25.4 ** 2) < 1e-9 * 25.4 ** 2, f"analyze --units in: {k} is not 25.4^2 x")
check(abs(d_in["conformal"]["mean"] - d_mm["conformal"]["mean"]) < 1e-9, "analyze --units in changed the distortion")
PY
while read -r line; do
  [ "$line" = ok ] && pass || fail "${line#FAIL }"
done <"$TMP/checks"
[ "$(grep -c . "$TMP/checks")" = 19 ] && pass || fail "the numeric checks did not all run: $(cat "$TMP/checks")"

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

# A header line with an unknown keyword (Blender 2.47's "Created by ...") is skipped, not refused:
# one warning on stderr naming the file and the line, the same note in the report, and the mesh read.
printf 'ply\nformat ascii 1.0\nCreated by Blender3D 247\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n' >"$TMP/blender.ply"
note="header line 3 skipped: unknown keyword 'Created' (a comment without 'comment'?)"
expect 0 "unfurl: warning: $TMP/blender.ply: $note" flatten "$TMP/blender.ply" --method lscm --out "$TMP/blender.obj" --report "$TMP/blender.json"
python3 -c 'import json, sys; r = json.load(open(sys.argv[1])); sys.exit(0 if sys.argv[2] in r["notes"] and r["triangles"] == 1 else 1)' \
  "$TMP/blender.json" "$TMP/blender.ply: $note" && pass || fail "the report lacks the reader's note: $(cat "$TMP/blender.json")"
expect 0 "unfurl: warning: $TMP/blender.ply: $note" info "$TMP/blender.ply"

finish
