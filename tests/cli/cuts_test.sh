#!/usr/bin/env bash
# Cutting along drawn curves from the command line (issue 14, part 4): `flatten MESH --cuts
# CURVES.json` cuts the mesh along the file's curves and flattens each piece; the report's "cuts"
# says how many pieces and seam edges, all opened by the result; `--curve CURVES.json:K` makes a
# file's curve the initial curve of a Bennis piece; bad files are refused in one line naming them. A
# built-in surface is drawn on, smoothed and cut as its grid's mesh.
# usage: cuts_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# A sphere of radius 50 mm (the octahedron subdivided 3 times), the section at z = 5 as a closed
# curve of edge points, the equator (z = 0, through vertices and along edges) as a second file, and
# an open curve from the north pole down a meridian that ends above the equator (a slit).
python3 - "$TMP" <<'PY'
import json, math, sys
d = sys.argv[1]
V = [(1,0,0),(-1,0,0),(0,1,0),(0,-1,0),(0,0,1),(0,0,-1)]
F = [(0,2,4),(2,1,4),(1,3,4),(3,0,4),(2,0,5),(1,2,5),(3,1,5),(0,3,5)]
for _ in range(3):
    mid = {}
    def m(a, b):
        k = (min(a, b), max(a, b))
        if k not in mid:
            p = [V[a][i] + V[b][i] for i in range(3)]
            n = math.sqrt(sum(x * x for x in p))
            V.append(tuple(x / n for x in p))
            mid[k] = len(V) - 1
        return mid[k]
    G = []
    for a, b, c in F:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        G += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    F = G
with open(f"{d}/sphere.obj", "w") as f:
    for v in V: f.write("v %.12f %.12f %.12f\n" % tuple(50 * x for x in v))
    for t in F: f.write("f %d %d %d\n" % tuple(i + 1 for i in t))
edges = sorted({(min(a, b), max(a, b)) for t in F for a, b in ((t[0], t[1]), (t[1], t[2]), (t[2], t[0]))})
def section(c):
    pts = []
    for i, v in enumerate(V):
        if v[2] == c: pts.append((math.atan2(v[1], v[0]), {"vertex": i}))
    for a, b in edges:
        sa, sb = V[a][2] - c, V[b][2] - c
        if sa * sb < 0:
            t = sa / (sa - sb)
            x = [(1 - t) * V[a][i] + t * V[b][i] for i in range(3)]
            pts.append((math.atan2(x[1], x[0]), {"edge": [a, b], "t": t}))
    pts.sort(key=lambda p: p[0])
    return [p[1] for p in pts]
def write(name, curves, n=len(V)):
    json.dump({"format": "unfurl-curves", "version": 1, "vertex_count": n, "curves": curves}, open(f"{d}/{name}", "w"))
write("section.json", [{"name": "z=5", "closed": True, "points": section(0.1)}])
write("equator.json", [{"name": "equator", "closed": True, "points": section(0.0)}])
write("other_mesh.json", [{"closed": True, "points": section(0.1)}], len(V) + 1)
# The meridian y = 0, x > 0 from the pole (vertex 4) down to the vertex nearest 45 degrees.
mer = sorted((i for i, v in enumerate(V) if v[1] == 0 and v[0] > 0 and v[2] > 0.5), key=lambda i: -V[i][2])
write("slit.json", [{"name": "slit", "points": [{"vertex": 4}] + [{"vertex": i} for i in mer]}])
print(len(V), file=open(f"{d}/nv", "w"))
PY
field() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2], {'r': r}))" "$@"; }

# A closed curve separates the sphere: two pieces, one chart each with --pieces one, every seam edge
# of the curve opened, no problem (--strict).
expect 0 - flatten "$TMP/sphere.obj" --cuts "$TMP/section.json" --method lscm --pieces one --out "$TMP/a.obj" \
  --report "$TMP/a.json" --strict
[ "$(field "$TMP/a.json" "r['cuts']['pieces']")" = 2 ] && pass || fail "section: $(field "$TMP/a.json" "r['cuts']['pieces']") pieces"
[ "$(field "$TMP/a.json" "r['pieces']")" = 2 ] && pass || fail "section: $(field "$TMP/a.json" "r['pieces']") charts"
[ "$(field "$TMP/a.json" "r['cuts']['seam_edges'] == r['cuts']['seam_edges_open'] > 0")" = True ] && pass ||
  fail "section: seams $(field "$TMP/a.json" "r['cuts']")"
# The seam is the section circle of radius 50 sqrt(1 - 0.01), inscribed polygon: a little shorter.
[ "$(field "$TMP/a.json" "0.97 * 2 * 3.14159265 * 50 * 0.99499 < r['cuts']['seam_length_mm'] <= 2 * 3.14159265 * 50 * 0.99499")" = True ] &&
  pass || fail "section: seam length $(field "$TMP/a.json" "r['cuts']['seam_length_mm']")"
[ "$(field "$TMP/a.json" "r['cuts']['piece_details'][0]['curves'] == [0] and r['cuts']['piece_details'][1]['curves'] == [0]")" = True ] &&
  pass || fail "section: pieces not bounded by curve 0"
grep -q "into 2 piece(s)" "$TMP/out" && pass || fail "no cut summary: $(cat "$TMP/out")"
# Along vertices and edges (the equator), with automatic pieces and arap.
expect 0 - flatten "$TMP/sphere.obj" --cuts "$TMP/equator.json" --method arap --out "$TMP/b.obj" --report "$TMP/b.json" --strict
[ "$(field "$TMP/b.json" "r['cuts']['pieces'] == 2 and r['pieces'] >= 2 and r['cuts']['seam_edges'] == 32")" = True ] &&
  pass || fail "equator: $(field "$TMP/b.json" "r['cuts']")"
# A slit: one piece of the cut, flattened in automatic pieces.
expect 0 - flatten "$TMP/sphere.obj" --cuts "$TMP/slit.json" --method lscm --out "$TMP/c.obj" --report "$TMP/c.json" --strict
[ "$(field "$TMP/c.json" "r['cuts']['pieces']")" = 1 ] && pass || fail "slit: $(field "$TMP/c.json" "r['cuts']")"

# The equator as the initial curve of a Bennis piece: the piece starts on its vertices.
expect 0 - flatten "$TMP/sphere.obj" --method geodesic --curve "$TMP/equator.json:0" --curve auto --out "$TMP/d.obj" \
  --report "$TMP/d.json"
[ "$(field "$TMP/d.json" "len(r['piece_details'][0]['initial_curve'].split(','))")" = 33 ] && pass ||
  fail "file curve: initial curve $(field "$TMP/d.json" "r['piece_details'][0]['initial_curve']")"
# Inside a piece of a cut, as points of the cut mesh.
expect 0 - flatten "$TMP/sphere.obj" --cuts "$TMP/section.json" --method relax --curve "$TMP/equator.json:0" --curve auto \
  --out "$TMP/e.obj" --report "$TMP/e.json"
[ "$(field "$TMP/e.json" "r['cuts']['pieces']")" = 2 ] && pass || fail "relax on a cut: $(field "$TMP/e.json" "r['cuts']")"

# Bad files, one line each naming the file; curves of another mesh are refused.
expect 1 "$TMP/missing.json" flatten "$TMP/sphere.obj" --cuts "$TMP/missing.json" --out "$TMP/x.obj"
echo '{"format": "unfurl-curves", "version": 1, ' >"$TMP/broken.json"
expect 1 "$TMP/broken.json: not JSON" flatten "$TMP/sphere.obj" --cuts "$TMP/broken.json" --method lscm --out "$TMP/x.obj"
expect 1 "$TMP/other_mesh.json: the curves were drawn on a mesh of $(( $(cat "$TMP/nv") + 1 )) vertices, this mesh has $(cat "$TMP/nv")" \
  flatten "$TMP/sphere.obj" --cuts "$TMP/other_mesh.json" --method lscm --out "$TMP/x.obj"
expect 1 "$TMP/other_mesh.json: the curves were drawn on a mesh of" \
  flatten "$TMP/sphere.obj" --method geodesic --curve "$TMP/other_mesh.json:0" --out "$TMP/x.obj"
expect 1 "$TMP/equator.json: has no curve 3 (it has 1, numbered from 0)" \
  flatten "$TMP/sphere.obj" --method geodesic --curve "$TMP/equator.json:3" --out "$TMP/x.obj"
[ ! -e "$TMP/x.obj" ] && pass || fail "a refused run wrote its output"

# A sampled surface is cut as its grid's mesh, the one `unfurl sample --out` writes: the curve drawn on
# the surface is the curve drawn on that file, and the cut flattens as the file's does. The equator of
# the 33x33 sphere runs through 32 grid vertices: its seam is the inscribed 32-gon, 2 32 50 sin(pi/32).
expect 0 - sample --surface sphere --grid 33x33 --out "$TMP/grid.obj"
eq="p:50,0,0/0,50,0/-50,0,0/0,-50,0"
expect 0 - curve draw --surface sphere --grid 33x33 --points "$eq" --closed --out "$TMP/grid_eq.json"
expect 0 - curve draw "$TMP/grid.obj" --points "$eq" --closed --out "$TMP/file_eq.json"
cmp -s "$TMP/grid_eq.json" "$TMP/file_eq.json" && pass || fail "the curve on the surface is not the curve on its sampled file"
expect 0 - flatten --surface sphere --grid 33x33 --cuts "$TMP/grid_eq.json" --out "$TMP/g.obj" --report "$TMP/g.json" --strict
[ "$(field "$TMP/g.json" "r['method']")" = arap ] && pass || fail "--cuts default method: $(field "$TMP/g.json" "r['method']")"
[ "$(field "$TMP/g.json" "r['cuts']['pieces'] == 2 and r['cuts']['seam_edges'] == r['cuts']['seam_edges_open'] == 32")" = True ] &&
  pass || fail "surface equator: $(field "$TMP/g.json" "r['cuts']")"
[ "$(field "$TMP/g.json" "abs(r['cuts']['seam_length_mm'] - 2 * 32 * 50 * __import__('math').sin(__import__('math').pi / 32)) < 1e-6")" = True ] &&
  pass || fail "surface equator: seam $(field "$TMP/g.json" "r['cuts']['seam_length_mm']")"
expect 0 - flatten "$TMP/grid.obj" --cuts "$TMP/file_eq.json" --method arap --out "$TMP/h.obj" --report "$TMP/h.json" --strict
[ "$(field "$TMP/g.json" "(r['pieces'], r['triangles'], round(sum(p['distortion']['area_3d_mm2'] for p in r['piece_details']), 6))")" = \
  "$(field "$TMP/h.json" "(r['pieces'], r['triangles'], round(sum(p['distortion']['area_3d_mm2'] for p in r['piece_details']), 6))")" ] &&
  pass || fail "surface cut and file cut differ: $(field "$TMP/g.json" "r['pieces']") / $(field "$TMP/h.json" "r['pieces']") pieces"
# Smoothing and isolines on the surface likewise.
expect 0 - curve smooth --surface sphere --grid 33x33 "$TMP/grid_eq.json" --max-deviation 1 --out "$TMP/grid_smooth.json"
expect 0 - curve smooth "$TMP/grid.obj" "$TMP/file_eq.json" --max-deviation 1 --out "$TMP/file_smooth.json"
cmp -s "$TMP/grid_smooth.json" "$TMP/file_smooth.json" && pass || fail "smoothing on the surface differs from its file"
expect 0 - curve isolines --surface sphere --grid 33x33 --field distance --from v:0 --levels 3 --out "$TMP/grid_iso.json"
expect 0 - flatten --surface sphere --grid 33x33 --cuts "$TMP/grid_iso.json" --method lscm --out "$TMP/i.obj" --report "$TMP/i.json" --strict
[ "$(field "$TMP/i.json" "r['cuts']['pieces']")" = 4 ] && pass || fail "three isolines: $(field "$TMP/i.json" "r['cuts']['pieces']") pieces"
# Rendered without --view: the cut surface has no Catmull coordinates, so the flat view, not an error.
expect 0 - render --surface sphere --grid 33x33 --cuts "$TMP/grid_eq.json" --size 160x90 --out "$TMP/g.png"
grep -q "(arap, view flat)" "$TMP/out" && [ -s "$TMP/g.png" ] && pass || fail "render of a cut surface: $(cat "$TMP/out")"
expect 2 "--view split needs Catmull's parameter coordinates, which only a built-in or formula surface not cut by --cuts has" \
  render --surface sphere --grid 33x33 --cuts "$TMP/grid_eq.json" --view split --size 160x90 --out "$TMP/x.png"
# Refused: curves of another grid, grid curves and surface-only methods on a cut surface.
expect 1 "$TMP/grid_eq.json: the curves were drawn on a mesh of 994 vertices, this mesh has" \
  flatten --surface sphere --cuts "$TMP/grid_eq.json" --out "$TMP/x.obj"
expect 2 "--curve u=3: with --cuts the surface sphere is cut as a mesh" \
  flatten --surface sphere --grid 33x33 --method geodesic --cuts "$TMP/grid_eq.json" --curve u=3 --out "$TMP/x.obj"
expect 2 "--cuts: the pieces of a cut surface are meshes, and revolution needs" \
  flatten --surface sphere --grid 33x33 --method revolution --cuts "$TMP/grid_eq.json" --out "$TMP/x.obj"
expect 2 "curve smooth: expected a curves file besides --surface" \
  curve smooth --surface sphere --max-deviation 1 --out "$TMP/x.json"
expect 2 "curve draw: expected one mesh file (or --surface S)" curve draw --points "$eq" --out "$TMP/x.json"
[ ! -e "$TMP/x.obj" ] && [ ! -e "$TMP/x.json" ] && pass || fail "a refused run wrote its output"
finish
