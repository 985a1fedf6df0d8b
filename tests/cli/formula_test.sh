#!/usr/bin/env bash
# Surfaces from formulas on the command line (issue 16): --surface 'x=..;y=..;z=..' --domain, a
# .surface file, --param; sample, flatten and render take them; faults are one line naming the
# statement and the column (exit 2 typed inline, 1 in a file), singular domains are refused with
# where, and the Moebius band is flattened cut open with a note.
# usage: formula_test.sh <path-to-unfurl> <scratch-dir> <source-dir>
set -u
UNFURL="$1"
TMP="$2"
SRC="$3"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

CONE='H=100; a=30*pi/180; x=v*sin(a)*cos(u); y=v*sin(a)*sin(u); z=H-v*cos(a)'
# The built-in cone and the same cone as formulas: the same mesh, vertex for vertex.
expect 0 - sample cone --grid 17x9 --out "$TMP/builtin.obj"
expect 0 - sample --surface "$CONE" --domain '0:2*pi, 0.1*H/cos(a):H/cos(a)' --grid 17x9 --out "$TMP/formula.obj"
python3 - "$TMP/builtin.obj" "$TMP/formula.obj" <<'PY' && pass || fail "the formula cone's samples differ from the built-in's"
import sys
def verts(p):
    return [tuple(float(x) for x in l.split()[1:4]) for l in open(p) if l.startswith("v ")]
a, b = verts(sys.argv[1]), verts(sys.argv[2])
assert len(a) == len(b) == 16 * 9, (len(a), len(b))
assert max(abs(p - q) for u, w in zip(a, b) for p, q in zip(u, w)) < 1e-9
PY
# --param overrides a default; the positional argument takes formulas too.
expect 0 - sample "$CONE; domain = 0:pi, 10:20" --param H=50 --grid 3x2 --out "$TMP/h50.obj"
grep -q "^v .* 41\.339" "$TMP/h50.obj" && pass || fail "--param H=50 did not reach z = H - v cos(a): $(grep '^v' "$TMP/h50.obj" | head -2)"

# A gallery file through flatten (with its report) and render.
expect 0 - flatten "$SRC/docs/gallery/tangent_developable.surface" --method geodesic --out "$TMP/t.obj" --report "$TMP/t.json"
python3 -c "
import json, sys
r = json.load(open(sys.argv[1]))
assert r['input'] == 'tangent-developable' and r['pieces'] == 1 and not r['problems'], r['input']
assert r['distortion']['edge_length_error']['mean'] < 1e-4, r['distortion']['edge_length_error']
" "$TMP/t.json" && pass || fail "the tangent developable did not develop in one piece without error"
expect 0 - render "$SRC/docs/gallery/pseudosphere.surface" --view heat:gauss --size 160x100 --out "$TMP/p.png"
[ -s "$TMP/p.png" ] && pass || fail "render wrote no picture of the pseudosphere"

# The Moebius band: flattened as the strip cut open, with a note saying so.
expect 0 "unfurl: note: moebius: non-orientable: its ends u=0 and u=6.28319 meet with v reversed" \
  flatten "$SRC/docs/gallery/moebius.surface" --grid 49x9 --method geodesic --out "$TMP/m.obj"
[ "$(grep -c '^v ' "$TMP/m.obj")" = 441 ] && pass || fail "the Moebius band was welded across its cut"

# Faults: one line, the statement and the column.
expect 2 "unfurl: --surface: x=cos(u: column 8: expected ')' (to close the '(' at column 6)" \
  sample --surface 'x=cos(u;y=v;z=0' --domain 0:1,0:1 --out "$TMP/x.obj"
expect 2 "--surface: z = sn(u): column 5: unknown function 'sn' (did you mean sin?)" \
  flatten 'x = u; y = v; z = sn(u)' --domain 0:1,0:1 --out "$TMP/x.obj"
expect 2 "--surface: z = u*w: column 7: unknown name 'w' (did you mean u?)" \
  sample 'x = u; y = v; z = u*w' --domain 0:1,0:1 --out "$TMP/x.obj"
expect 2 "--domain: 0:1,1:1: column 5: the v range 1:1 is empty" sample 'x=u;y=v;z=0' --domain 0:1,1:1 --out "$TMP/x.obj"
expect 2 "formula: no domain: give --domain U0:U1,V0:V1" sample 'x=u;y=v;z=0' --out "$TMP/x.obj"
expect 2 "--domain applies to formula surfaces only, not to cone" sample cone --domain 0:1,0:1 --out "$TMP/x.obj"
expect 2 "give the surface once" flatten cone --surface 'x=u;y=v;z=0' --out "$TMP/x.obj"
expect 2 "--units applies to mesh files only: the formula surface" flatten 'x=u;y=v;z=0' --domain 0:1,0:1 --units m --out "$TMP/x.obj"
expect 2 "formula: unknown parameter 'b' (parameters: a)" sample 'a=1; x=u; y=v; z=a' --domain 0:1,0:1 --param b=2 --out "$TMP/x.obj"
printf 'x = u\ny = v\nz = u^\ndomain = 0:1, 0:1\n' >"$TMP/bad.surface"
expect 1 "$TMP/bad.surface:3: z = u^: column 7: expected a number, a name or '('" sample "$TMP/bad.surface" --out "$TMP/x.obj"
expect 1 "$TMP/none.surface: cannot open the surface file" sample "$TMP/none.surface" --out "$TMP/x.obj"
# A singular domain: refused with the first singular sample, before anything is written.
expect 1 "formula: singular at u=0, v=0 (sample 0, 0): x_u = 0, so the normal x_u x x_v vanishes; choose a domain without it" \
  flatten 'x=v*cos(u); y=v*sin(u); z=v' --domain '0:2*pi, 0:1' --out "$TMP/x.obj"
expect 1 "singular at u=0, v=0 (sample 0, 0): x_u is not finite" sample 'x=u; y=v; z=sqrt(u)' --domain 0:1,0:1 --out "$TMP/x.obj"
[ ! -e "$TMP/x.obj" ] && pass || fail "a refused run wrote its output"
finish
