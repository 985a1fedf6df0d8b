#!/usr/bin/env bash
# Command-line contract of `unfurl`: exit codes (0 ok, 1 runtime/input error, 2 usage error), one-line
# errors on stderr naming the file or option, and the files each command writes.
# usage: cli_test.sh <path-to-unfurl> <scratch-dir> [<path-to-unfurl_png_check>]
set -u
UNFURL="$1"
TMP="$2"
PNG_CHECK="${3:-}"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"


# Help and usage
expect 0 - --help
for c in sample flatten info surfaces demo render analyze; do expect 0 - "$c" --help; done
expect 2 "no command" 
expect 2 "unknown command 'frobnicate'" frobnicate
expect 2 "unknown option --bogus" sample cone --bogus --out "$TMP/x.obj"
expect 2 "--out FILE is required" sample cone
expect 2 "unknown surface 'teapot'" sample teapot --out "$TMP/x.obj"
expect 2 "--grid" sample cone --grid 1x5 --out "$TMP/x.obj"
expect 2 "--grid" sample cone --grid abc --out "$TMP/x.obj"
expect 2 "--param" sample cone --param half_angle --out "$TMP/x.obj"
expect 2 "not a finite number" sample cone --param half_angle=nan --out "$TMP/x.obj"
expect 2 "needs a value" sample cone --out
expect 2 "unknown method" flatten cone --method nonsense --out "$TMP/x.obj"
expect 2 "--grid applies to built-in surfaces only" flatten "$TMP/none.obj" --grid 4x4 --out "$TMP/x.obj"

# Runtime and input errors (exit 1) name the file or parameter
expect 1 "unknown parameter 'radius'" sample cone --param radius=3 --out "$TMP/x.obj"
expect 1 "half_angle" sample cone --param half_angle=95 --out "$TMP/x.obj"
expect 1 "$TMP/missing.obj" info "$TMP/missing.obj"
expect 1 "$TMP/missing.obj" flatten "$TMP/missing.obj" --out "$TMP/x.obj"
printf '' >"$TMP/empty.off"
expect 1 "$TMP/empty.off" info "$TMP/empty.off"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n' >"$TMP/badindex.obj"
expect 1 "$TMP/badindex.obj" info "$TMP/badindex.obj"
printf 'v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n' >"$TMP/nan.obj"
expect 1 "$TMP/nan.obj" info "$TMP/nan.obj"
printf 'this is not a glb' >"$TMP/bad.glb"
expect 1 "$TMP/bad.glb" info "$TMP/bad.glb"
expect 2 "the extension .xyz is not written here" sample cone --out "$TMP/x.xyz"
expect 1 "$TMP/nodir/x.obj" sample cone --out "$TMP/nodir/x.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$TMP/nouv.obj"
expect 1 "texture coordinates" flatten "$TMP/nouv.obj" --method catmull --out "$TMP/x.obj"

# Successful runs write what they say
for s in cylinder cone hemisphere sphere torus landscape shoe-last; do
  expect 0 - sample "$s" --grid 9x7 --out "$TMP/$s.obj"
  [ -s "$TMP/$s.obj" ] || { echo "FAIL: sample $s wrote nothing"; fails=$((fails + 1)); }
done
expect 0 - sample sphere --grid 9x7 --out "$TMP/sphere.glb"
expect 0 - sample torus --out "$TMP/torus.gltf"
expect 0 - sample cone --param half_angle=45 --param height=50 --out "$TMP/cone.off"
expect 0 - info "$TMP/sphere.glb"
grep -q "Euler" "$TMP/out" || { echo "FAIL: info prints no Euler characteristic"; fails=$((fails + 1)); }
expect 0 - flatten cone --method catmull --grid 17x9 --out "$TMP/flat.obj" --report "$TMP/flat.json"
grep -q '^vt ' "$TMP/flat.obj" || { echo "FAIL: flatten wrote no vt"; fails=$((fails + 1)); }
for key in '"method"' '"vertices"' '"triangles"' '"pieces"' '"time_ms"' '"distortion"' '"homogeneity"'; do
  grep -q "$key" "$TMP/flat.json" || { echo "FAIL: report lacks $key"; fails=$((fails + 1)); }
done
expect 0 - flatten "$TMP/flat.obj" --method catmull --out "$TMP/flat2.obj"
expect 0 - surfaces
expect 0 - demo --out "$TMP/demo"
[ -s "$TMP/demo/shoe-last_catmull.json" ] || { echo "FAIL: demo wrote no reports"; fails=$((fails + 1)); }

# Piecewise methods, curves and thresholds
expect 0 - flatten hemisphere --method geodesic --curve u=16 --threshold 1 --out "$TMP/g.obj" --report "$TMP/g.json"
grep -q '"pieces": 1' "$TMP/g.json" || { echo "FAIL: one curve, no limit: not one piece"; fails=$((fails + 1)); }
expect 0 - flatten sphere --method revolution --curve v=16:0-40 --curve auto --threshold-left 0.02 --threshold-right 0.04 --out "$TMP/s.obj"
expect 0 - flatten hemisphere --method relax --update gauss-seidel --out "$TMP/r.obj"
expect 0 - flatten hemisphere --method relax --relaxation energy --auto-rule least-kg --out "$TMP/r.obj"
expect 0 - flatten shoe-last --method geodesic --cut last-regions --out "$TMP/l.obj" --report "$TMP/l.json"
grep -q '"pieces": 3' "$TMP/l.json" || { echo "FAIL: last regions are not three pieces"; fails=$((fails + 1)); }
# Fig. 14 as the paper does it: a method per region (the sole geodesic, the sides relaxed)
expect 0 - flatten shoe-last --cut last-regions --region-methods geodesic,relax,relax --out "$TMP/l.obj" --report "$TMP/l.json"
grep -q '"method": "geodesic,relax,relax"' "$TMP/l.json" || { echo "FAIL: region methods not in the report"; fails=$((fails + 1)); }
expect 2 "needs --cut last-regions" flatten shoe-last --region-methods geodesic,relax,relax --out "$TMP/x.obj"
expect 2 "instead of --method" flatten shoe-last --cut last-regions --method relax --region-methods geodesic,relax,relax --out "$TMP/x.obj"
expect 2 "method lscm grows no pieces" flatten shoe-last --cut last-regions --region-methods geodesic,lscm,relax --out "$TMP/x.obj"
expect 2 "three method names" flatten shoe-last --cut last-regions --region-methods geodesic,relax --out "$TMP/x.obj"
expect 2 "--curve" flatten cone --method geodesic --curve x=3 --out "$TMP/x.obj"
expect 2 "--curve" flatten cone --method geodesic --curve u=3:9 --out "$TMP/x.obj"
expect 1 "curve u=999" flatten cone --method geodesic --curve u=999 --out "$TMP/x.obj"
expect 2 "--threshold" flatten cone --method geodesic --threshold -1 --out "$TMP/x.obj"
expect 2 "not a finite number" flatten cone --method geodesic --threshold abc --out "$TMP/x.obj"
expect 2 "--auto-rule" flatten cone --method geodesic --auto-rule best --out "$TMP/x.obj"
expect 2 "--update" flatten cone --method relax --update fast --out "$TMP/x.obj"
expect 2 "shoe-last only" flatten cone --method geodesic --cut last-regions --out "$TMP/x.obj"
# Options come from the method registry: one the chosen method does not read is an error naming both
expect 2 "--relaxation: not an option of method geodesic" flatten cone --method geodesic --relaxation energy --out "$TMP/x.obj"
expect 2 "--curve: method lscm grows no pieces" flatten cone --method lscm --curve u=999 --out "$TMP/x.obj"
expect 2 "--threshold-left: not an option of method arap" flatten cone --method arap --threshold 0.1 --out "$TMP/x.obj"
expect 2 "--max-iterations: '-1' is not an integer in [0, 1000000]" flatten cone --method relax --max-iterations -1 --out "$TMP/x.obj"
expect 2 "--omega: '0' is not a number in (0, 1]" flatten cone --method relax --update damped --omega 0 --out "$TMP/x.obj"
expect 2 "--max-iterations: '2.5' is not an integer" flatten cone --method arap --max-iterations 2.5 --out "$TMP/x.obj"
expect 2 "--energy-tolerance: not an option of method catmull (it takes none)" flatten cone --energy-tolerance 1 --out "$TMP/x.obj"
# ARAP's options reach the solver: no iteration leaves the lscm start
expect 0 - flatten hemisphere --method arap --max-iterations 0 --out "$TMP/a0.obj" --report "$TMP/a0.json"
grep -q '"iterations": 0' "$TMP/a0.json" || { echo "FAIL: arap --max-iterations 0 did iterate"; fails=$((fails + 1)); }
expect 0 - flatten hemisphere --method relax --relaxation energy --max-iterations 3 --energy-tolerance 0 --divergence-factor inf --out "$TMP/r3.obj" --report "$TMP/r3.json"
grep -q '"iterations": 3' "$TMP/r3.json" || { echo "FAIL: relax --max-iterations 3 not honoured"; fails=$((fails + 1)); }
expect 1 "revolution: needs a surface of revolution's isoparametric grid" flatten "$TMP/flat.obj" --method revolution --out "$TMP/x.obj"
expect 0 - flatten "$TMP/flat.obj" --method geodesic --out "$TMP/x.obj" --strict

# Offscreen rendering
expect 0 - render cone --method geodesic --grid 17x9 --size 160x90 --out "$TMP/cone.png"
expect 0 - render hemisphere --method relax --view heat:conformal --size 160x90 --out "$TMP/heat.png"
expect 0 - render shoe-last --cut last-regions --view pattern --texture stripes:5 --size 160x90 --out "$TMP/pat.png"
expect 0 - render hemisphere --method revolution --view heat:cr --size 160x90 --out "$TMP/cr.png"
expect 2 "piecewise grid method" render hemisphere --method catmull --view heat:cr --size 64x64 --out "$TMP/x.png"
expect 0 - render sphere --view heat:gauss --camera 30,20,400 --size 160x90 --out "$TMP/k.png"
for f in cone heat pat k; do
  head -c 8 "$TMP/$f.png" | od -An -c | grep -q "P   N   G" || { echo "FAIL: $f.png is not a PNG"; fails=$((fails + 1)); }
done
expect 2 "--view" render cone --view sideways --out "$TMP/x.png"
expect 2 "unknown field" render cone --view heat:beauty --size 64x64 --out "$TMP/x.png"
expect 2 "--size" render cone --size 8x8 --out "$TMP/x.png"
expect 2 "--camera" render cone --camera 1,2 --out "$TMP/x.png"
expect 1 "$TMP/no-such-texture.png" render cone --texture "$TMP/no-such-texture.png" --size 64x64 --out "$TMP/x.png"
expect 2 "needs Catmull" render "$TMP/flat.obj" --view split --size 64x64 --out "$TMP/x.png"

# Per-piece figures in the report, field export, and analyze
expect 0 - flatten hemisphere --method relax --grid 17x17 --threshold 0.02 --out "$TMP/hr.obj" --report "$TMP/hr.json" \
  --face-fields "$TMP/hr.faces.csv" --vertex-fields "$TMP/hr.vertices.csv"
for key in '"piece_details"' '"initial_curve"' '"curve_metric"' '"C(C_i.)"' '"per_curve"' '"dispersion_mm2"' '"curve_dispersion_mm2"'; do
  grep -q "$key" "$TMP/hr.json" || { echo "FAIL: report lacks $key"; fails=$((fails + 1)); }
done
head -1 "$TMP/hr.faces.csv" | grep -q '^face,conformal,area,isometric,dp,dq,' || { echo "FAIL: face fields header"; fails=$((fails + 1)); }
head -1 "$TMP/hr.vertices.csv" | grep -q '^vertex,gauss,mean,k1,k2,point_class$' || { echo "FAIL: vertex fields header"; fails=$((fails + 1)); }
faces=$(grep -c . "$TMP/hr.faces.csv")
tris=$(grep -c '^f ' "$TMP/hr.obj")
[ "$faces" = $((tris + 1)) ] || { echo "FAIL: face fields have $faces lines for $tris triangles"; fails=$((fails + 1)); }
expect 0 - analyze "$TMP/hr.obj" --scale physical
grep -q '^all ' "$TMP/out" || { echo "FAIL: analyze prints no 'all' row"; fails=$((fails + 1)); }
# analyze measures what flatten reported, with the same code: the conformal mean agrees to 1e-9.
expect 0 - analyze "$TMP/hr.obj" --scale physical --json --face-fields "$TMP/an.faces.csv"
python3 - "$TMP/hr.json" "$TMP/out" <<'PY' || { echo "FAIL: analyze disagrees with the flatten report"; fails=$((fails + 1)); }
import json, sys
r, a = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
assert a["charts"] == r["pieces"], (a["charts"], r["pieces"])
for k in ("homogeneity", "aspect_ratio"):
    assert abs(a["distortion"][k] - r["distortion"][k]) < 1e-9, k
assert abs(a["distortion"]["conformal"]["mean"] - r["distortion"]["conformal"]["mean"]) < 1e-9
PY
[ -s "$TMP/an.faces.csv" ] || { echo "FAIL: analyze wrote no face fields"; fails=$((fails + 1)); }
expect 1 "$TMP/badindex.obj" analyze "$TMP/badindex.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n' >"$TMP/novt.obj"
expect 1 "$TMP/novt.obj: has no texture coordinates" analyze "$TMP/novt.obj"
# Another tool's UV atlas (assimp-testmodels, installed by setup.sh): mirrored and degenerate charts
# are counted, charts without a measurable triangle print "-".
SPIDER=/usr/share/assimp/models/OBJ/spider.obj
if [ -f "$SPIDER" ]; then
  expect 0 - analyze "$SPIDER" --charts 200
  grep -q '^all  *1368 ' "$TMP/out" || { echo "FAIL: spider: no 'all' row of 1368 triangles"; fails=$((fails + 1)); }
  grep -q '149 chart(s)' "$TMP/out" || { echo "FAIL: spider: not 149 charts"; fails=$((fails + 1)); }
  grep -qE '^[0-9]+ +1 +- ' "$TMP/out" || { echo "FAIL: spider: degenerate chart not shown as -"; fails=$((fails + 1)); }
fi
expect 1 "$TMP/nan.obj" analyze "$TMP/nan.obj"
expect 1 "$TMP/missing.obj" analyze "$TMP/missing.obj"
expect 2 "--scale" analyze "$TMP/hr.obj" --scale huge
expect 2 "--charts" analyze "$TMP/hr.obj" --charts -3
expect 2 "expected one mesh file" analyze
expect 1 "$TMP/no-dir/f.csv" flatten cone --out "$TMP/x.obj" --face-fields "$TMP/no-dir/f.csv"
expect 0 - render sphere --view heat:point_class --size 160x90 --out "$TMP/pc.png"
expect 0 - render "$TMP/flat.obj" --view heat:gauss --size 64x64 --out "$TMP/x.png"
expect 0 - analyze "$TMP/hr.obj" --vertex-fields "$TMP/an.vertices.csv"
head -1 "$TMP/an.vertices.csv" | grep -q '^vertex,gauss,mean,k1,k2,point_class$' || { echo "FAIL: analyze vertex fields"; fails=$((fails + 1)); }

# LSCM on meshes: a disc flattens; a tube and a closed surface get automatic pieces (clean:
# --strict passes), and with --pieces one are refused naming the file and the reason; rendered without a square size, a 10 mm hemisphere still shows its checker (about 12
# squares across the surface, not a fixed 10 mm that would leave it blank).
expect 0 - sample hemisphere --param radius=5 --grid 17x17 --out "$TMP/small.obj"
expect 0 - flatten "$TMP/small.obj" --method lscm --out "$TMP/small_lscm.obj" --report "$TMP/small_lscm.json"
grep -q '"method": *"lscm"' "$TMP/small_lscm.json" || { echo "FAIL: lscm report"; fails=$((fails + 1)); }
expect 0 - sample cylinder --grid 17x5 --out "$TMP/tube.obj"
expect 1 "$TMP/tube.obj: lscm: piece 0 is not a topological disc" flatten "$TMP/tube.obj" --method lscm --pieces one --out "$TMP/x.obj"
expect 0 - flatten "$TMP/tube.obj" --method lscm --strict --out "$TMP/x.obj"
expect 0 - sample sphere --grid 17x9 --out "$TMP/ball.obj"
expect 1 "is closed" flatten "$TMP/ball.obj" --method lscm --pieces one --out "$TMP/x.obj"
expect 0 - flatten "$TMP/ball.obj" --method lscm --strict --out "$TMP/x.obj" --report "$TMP/ball.json"
grep -q '"seam_length_mm": [1-9]' "$TMP/ball.json" || { echo "FAIL: automatic pieces of a closed mesh report their seam"; fails=$((fails + 1)); }
expect 2 "--pieces: 'some' is not one of auto|one" flatten "$TMP/ball.obj" --method lscm --pieces some --out "$TMP/x.obj"
expect 0 - flatten sphere --method lscm --grid 17x9 --out "$TMP/x.obj"
expect 0 - flatten "$TMP/small.obj" --method arap --out "$TMP/small_arap.obj" --report "$TMP/small_arap.json"
grep -q '"converged": *true' "$TMP/small_arap.json" || { echo "FAIL: arap report"; fails=$((fails + 1)); }
expect 1 "$TMP/tube.obj: arap: lscm: piece 0 is not a topological disc" flatten "$TMP/tube.obj" --method arap --pieces one --out "$TMP/x.obj"
expect 0 - flatten "$TMP/tube.obj" --method arap --strict --out "$TMP/x.obj"
expect 0 - render "$TMP/small.obj" --method lscm --view pattern --size 320x180 --out "$TMP/small_pattern.png"
expect 0 - render "$TMP/small.obj" --method lscm --view flat --size 320x180 --out "$TMP/small_flat.png"
if [ -n "$PNG_CHECK" ]; then
  for png in small_pattern small_flat; do
    if "$PNG_CHECK" "$TMP/$png.png" 8 --region 80,30,160,120 --textured-halves >"$TMP/out" 2>&1; then
      passes=$((passes + 1))
    else
      echo "FAIL: $png.png shows no checker: $(cat "$TMP/out")"
      fails=$((fails + 1))
    fi
  done
fi

finish
