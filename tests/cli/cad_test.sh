#!/usr/bin/env bash
# CAD files on the command line: `flatten` face by face (--face, the report's "cad" section with its
# faces and seams), --join-faces (faces welded into one piece, the seams left), `info` and `analyze`
# of a STEP file, and one-line errors for missing, corrupt, empty and face-less files.
# usage: cad_test.sh <path-to-unfurl> <scratch-dir> <cad-files-dir>
# (<cad-files-dir>: what unfurl_cad_fixtures wrote, the CTest fixture cli_cad_files; only read here)
set -u
UNFURL="$1"
TMP="$2"
CAD="$3"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"
require_cad_files "$CAD"

# json <file> <python expression over j>: the expression holds for the report
json() {
  if python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if ($2) else 1)" "$1"; then
    pass
  else
    fail "$1: not ($2): $(head -c 600 "$1")"
  fi
}

# The lateral face of the cylinder: one chart, the exact rectangle 2 pi r x h (chords of the grid)
expect 0 - flatten "$CAD/cylinder.step" --face 0 --method geodesic --curve u=16 --threshold 1e9 --grid 33x9 \
  --out "$TMP/lateral.obj" --report "$TMP/lateral.json"
json "$TMP/lateral.json" 'j["cad"]["faces"][0]["kind"] == "cylinder" and j["pieces"] == 1'
json "$TMP/lateral.json" 'abs(j["distortion"]["edge_length_error"]["max"]) < 1e-9'

# Every face of the half cylinder with its top: two charts, their seam as long flat as in 3D
expect 0 - flatten "$CAD/half_cylinder.step" --method arap --grid 65x33 --out "$TMP/half.obj" --report "$TMP/half.json"
json "$TMP/half.json" 'j["pieces"] == 2 and len(j["cad"]["faces"]) == 2 and len(j["cad"]["seams"]) == 1'
json "$TMP/half.json" 'all(abs(l - j["cad"]["seams"][0]["length_3d_mm"]) < 1e-3 * j["cad"]["seams"][0]["length_3d_mm"] for l in j["cad"]["seams"][0]["flat_length_mm"])'
grep -q "seam edge 0 (faces 0 1)" "$TMP/out" "$TMP/err" && pass || fail "flatten prints no seam line: $(cat "$TMP/out" "$TMP/err")"

# The trimmed B-spline patch: trimmed, its outline as long flat as in 3D; an IGES file reads too
expect 0 - flatten "$CAD/patch.step" --method arap --out "$TMP/patch.obj" --report "$TMP/patch.json"
json "$TMP/patch.json" 'j["cad"]["faces"][0]["trimmed"] and j["cad"]["faces"][0]["kind"] == "B-spline"'
json "$TMP/patch.json" 'j["cad"]["faces"][0]["clipped_quads"] > 0 and j["cad"]["faces"][0]["outline_gap_mm"] < 0.01'
json "$TMP/patch.json" 'abs(j["cad"]["faces"][0]["outline_flat_mm"] - j["cad"]["faces"][0]["outline_3d_mm"]) < 1e-3 * j["cad"]["faces"][0]["outline_3d_mm"]'
expect 0 - flatten "$CAD/cylinder.igs" --method geodesic --out "$TMP/igs.obj" --report "$TMP/igs.json"
json "$TMP/igs.json" 'len(j["cad"]["faces"]) == 3 and len(j["cad"]["seams"]) == 2'
# A reversed face (the cone's base) is flattened as seen from outside: u mirrored, reported
expect 0 - flatten "$CAD/cone.step" --method geodesic --grid 33x33 --out "$TMP/cone.obj" --report "$TMP/cone.json"
json "$TMP/cone.json" '[f["reversed"] for f in j["cad"]["faces"]].count(True) == 1 and j["problems"] == []'

# Faces joined into one piece: the split cylinder opens into one rectangle of the full circumference
# (2 pi r x h to the grid's chords), one of its two lines welded and the other the one seam left; the
# box's six faces into one cross with seven seams left, its area the box's
expect 0 - flatten "$CAD/split_cylinder.step" --join-faces 0,1 --method arap --grid 33x9 --out "$TMP/split.obj" \
  --report "$TMP/split.json"
json "$TMP/split.json" 'j["pieces"] == 1 and j["cad"]["joins"][0]["joined_edges"] == [0] and j["cad"]["joins"][0]["open_edges"] == [1]'
json "$TMP/split.json" 'len(j["cad"]["seams"]) == 1 and all(abs(l - 50) < 1e-6 for l in j["cad"]["seams"][0]["flat_length_mm"])'
json "$TMP/split.json" 'abs(j["distortion"]["edge_length_error"]["max"]) < 1e-6 and j["problems"] == []'
grep -q "join 0 (faces 0 1): 1 chart(s), welded along edge(s) 0; 1 seam(s) remain inside it: edge 1" "$TMP/out" \
  && pass || fail "flatten prints no join line: $(cat "$TMP/out")"
expect 0 - flatten "$CAD/box.step" --join-faces all --method lscm --grid 9x9 --out "$TMP/box.obj" --report "$TMP/box.json"
json "$TMP/box.json" 'j["pieces"] == 1 and len(j["cad"]["joins"][0]["joined_edges"]) == 5 and len(j["cad"]["seams"]) == 7'
json "$TMP/box.json" 'all(f["join"] == 0 for f in j["cad"]["faces"]) and j["cad"]["joins"][0]["disc"]'
grep -q "7 seam(s) remain inside it" "$TMP/out" && pass || fail "box: $(cat "$TMP/out")"
expect 2 "--join-faces: the group '3' has one face" flatten "$CAD/box.step" --join-faces 0,1/3 --out "$TMP/x.obj"
expect 2 "--join-faces and --face: give one" flatten "$CAD/box.step" --join-faces all --face 0 --out "$TMP/x.obj"
expect 2 "--join-faces applies to CAD files" flatten cone --join-faces all --out "$TMP/x.obj"
expect 1 "joining faces 0+1: face 1 shares no edge with face(s) 0" flatten "$CAD/box.step" --join-faces 0,1 --out "$TMP/x.obj"
expect 1 "faces 0+1: revolution needs a surface of revolution's isoparametric grid" flatten "$CAD/split_cylinder.step" --join-faces 0,1 \
  --method revolution --out "$TMP/x.obj"

# info and analyze
expect 0 - info "$CAD/cylinder.step"
grep -q "3 face(s), 2 edge(s) shared" "$TMP/out" && pass || fail "info: $(cat "$TMP/out")"
grep -q "face 0: cylinder" "$TMP/out" && pass || fail "info lists no cylinder face: $(cat "$TMP/out")"
expect 0 - analyze "$CAD/cylinder.step" --json
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); sys.exit(0 if j['charts'] == 3 else 1)" "$TMP/out" \
  && pass || fail "analyze of the cylinder: not 3 charts: $(head -c 300 "$TMP/out")"
expect 0 - info --surface 'x=u; y=v; z=u*v' --domain 'atan2(1,2):pi, 0:1'
grep -q "u in \[0.463648, 3.14159\]" "$TMP/out" && pass || fail "info of a formula: $(cat "$TMP/out")"
expect 0 - analyze --surface 'x=u; y=v; z=u*v' --domain '0:1,0:1' --json

# Errors: one line naming the file and the reason
expect 1 "$TMP/missing.step: cannot open" flatten "$TMP/missing.step" --out "$TMP/x.obj"
printf 'ISO-10303-21;\nHEADER;\nnonsense\n' >"$TMP/corrupt.step"
expect 1 "$TMP/corrupt.step: not a readable STEP file" flatten "$TMP/corrupt.step" --out "$TMP/x.obj"
printf '' >"$TMP/empty.stp"
expect 1 "$TMP/empty.stp: the file is empty" info "$TMP/empty.stp"
printf 'junk\n' >"$TMP/junk.igs"
expect 1 "$TMP/junk.igs: the IGES file has no entity that makes a shape" analyze "$TMP/junk.igs"
expect 1 "face 7 is not in the model" flatten "$CAD/cylinder.step" --face 7 --out "$TMP/x.obj"
expect 2 "--face applies to CAD files" flatten cone --face 0 --out "$TMP/x.obj"
# --cuts on a CAD file: refused before any cut is tried (the curves file is not even read)
expect 2 "--cuts $TMP/none.json: $CAD/cylinder.step: curves are drawn on mesh files and sampled surfaces, not on CAD files" \
  flatten "$CAD/cylinder.step" --cuts "$TMP/none.json" --out "$TMP/x.obj"
expect 2 "--cut and vertex curves need a mesh file, not a CAD file" flatten "$CAD/cylinder.step" --method geodesic --curve v:0,1 --out "$TMP/x.obj"
expect 2 "--units applies to mesh files only: the CAD file" flatten "$CAD/cylinder.step" --units cm --out "$TMP/x.obj"
expect 2 "is a CAD file of several faces" sample "$CAD/cylinder.step" --out "$TMP/x.obj"
finish
