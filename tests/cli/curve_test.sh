#!/usr/bin/env bash
# `unfurl curve` (issue 14, parts 2, 3 and 6): draw a curve from picked points, smooth it within a
# deviation bound, and the one-line errors (a curves file of another mesh, a missing bound, a flag of
# the other action).
# usage: curve_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# A 20 x 20 mm plane in 1 mm quads split along seeded diagonals, interior vertices jittered in x, y.
python3 - "$TMP/plane.obj" "$TMP/small.obj" <<'PY'
import random, sys
random.seed(3)
n = 20
with open(sys.argv[1], "w") as f:
    for i in range(n + 1):
        for j in range(n + 1):
            inner = 0 < i < n and 0 < j < n
            dx = random.uniform(-0.3, 0.3) if inner else 0
            dy = random.uniform(-0.3, 0.3) if inner else 0
            f.write(f"v {j + dx:.9f} {i + dy:.9f} 0\n")
    for i in range(n):
        for j in range(n):
            a = i * (n + 1) + j + 1
            b, c, d = a + 1, a + n + 2, a + n + 1
            if random.random() < 0.5:
                f.write(f"f {a} {b} {c}\nf {a} {c} {d}\n")
            else:
                f.write(f"f {a} {b} {d}\nf {b} {c} {d}\n")
with open(sys.argv[2], "w") as f:
    f.write("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
PY

# Draw: the open ends stay where picked (projected onto the plane), the middle runs over vertices.
expect 0 - curve draw "$TMP/plane.obj" --points p:2.2,3.1,0.4/17.6,15.3,-0.2 --name cut --out "$TMP/c.json"
grep -q "^drew an open curve of [0-9]* points on" "$TMP/out" && pass || fail "draw message: $(cat "$TMP/out")"
python3 - "$TMP/c.json" <<'PY' && pass || fail "drawn curve file"
import json, sys
s = json.load(open(sys.argv[1]))
assert s["format"] == "unfurl-curves" and s["vertex_count"] == 441, s
c = s["curves"][0]
assert c["name"] == "cut" and not c["closed"]
p = c["points"]
assert "face" in p[0] or "edge" in p[0] or "vertex" in p[0]
assert all("vertex" in q for q in p[1:-1]), "middle points are vertices"
PY

# Smooth: every point within the bound of the initial polyline, the turning lower; the figures printed.
expect 0 - curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 0.5 --out "$TMP/s.json"
grep -qE "^curve 0 \(cut\): [0-9]+ sweeps \((converged|iteration limit)\), points [0-9]+ -> [0-9]+, turning" "$TMP/out" && pass ||
  fail "smooth figures: $(cat "$TMP/out")"
python3 - "$TMP/plane.obj" "$TMP/c.json" "$TMP/s.json" <<'PY' && pass || fail "smoothed curve off the bound or not smoother"
import json, math, sys
V = [tuple(map(float, l.split()[1:4])) for l in open(sys.argv[1]) if l.startswith("v ")]
F = [tuple(int(x) - 1 for x in l.split()[1:4]) for l in open(sys.argv[1]) if l.startswith("f ")]
def pos(q):
    if "vertex" in q: return V[q["vertex"]]
    if "edge" in q:
        a, b = q["edge"]; t = q["t"]
        return tuple((1 - t) * V[a][k] + t * V[b][k] for k in range(3))
    f = F[q["face"]]; w = q["bary"]
    return tuple(sum(w[i] * V[f[i]][k] for i in range(3)) for k in range(3))
def seg(x, a, b):
    ab = [b[k] - a[k] for k in range(3)]; l2 = sum(v * v for v in ab)
    s = 0 if l2 == 0 else max(0, min(1, sum((x[k] - a[k]) * ab[k] for k in range(3)) / l2))
    return math.dist(x, [a[k] + s * ab[k] for k in range(3)])
P0 = [pos(q) for q in json.load(open(sys.argv[2]))["curves"][0]["points"]]
P1 = [pos(q) for q in json.load(open(sys.argv[3]))["curves"][0]["points"]]
dev = max(min(seg(x, P0[i], P0[i + 1]) for i in range(len(P0) - 1)) for x in P1)
assert dev <= 0.5 + 1e-9, dev
assert dev > 0.25, dev  # the bound is what stopped it
length = lambda P: sum(math.dist(P[i], P[i + 1]) for i in range(len(P) - 1))
assert length(P1) < length(P0), (length(P0), length(P1))
assert P1[0] == P0[0] and P1[-1] == P0[-1], "open ends stay"
PY

# A closed curve from vertices.
expect 0 - curve draw "$TMP/plane.obj" --points v:44,60,300,250 --closed --out "$TMP/loop.json"
grep -q "^drew a closed curve" "$TMP/out" && pass || fail "closed draw message: $(cat "$TMP/out")"
expect 0 - curve smooth "$TMP/plane.obj" "$TMP/loop.json" --max-deviation 1 --balance 0.5 --out "$TMP/loop_s.json"

# Isolines: circles of the distance from the centre vertex (heat method), as closed curves of the
# file, which the smoothing and --cuts read; the field names and flags are checked.
expect 0 - curve isolines "$TMP/plane.obj" --field distance --from v:220 --values 3,6 --out "$TMP/iso.json"
grep -q "^wrote 2 curves (2 closed) at 2 levels of distance (heat)" "$TMP/out" && pass || fail "isolines message: $(cat "$TMP/out")"
python3 - "$TMP/iso.json" "$TMP/plane.obj" <<'PY' && pass || fail "isoline circles"
import json, math, sys
V = [tuple(map(float, l.split()[1:4])) for l in open(sys.argv[2]) if l.startswith("v ")]
c = V[220]
for curve, r in zip(json.load(open(sys.argv[1]))["curves"], (3.0, 6.0)):
    assert curve["closed"], curve["name"]
    for p in curve["points"]:
        a, b = (V[k] for k in p["edge"])
        x = [a[i] + p["t"] * (b[i] - a[i]) for i in range(3)]
        d = math.dist(x, c)
        assert abs(d - r) < 0.1 * r, (curve["name"], d)
PY
expect 0 - curve smooth "$TMP/plane.obj" "$TMP/iso.json" --max-deviation 0.3 --out "$TMP/iso_s.json"
expect 0 - flatten "$TMP/plane.obj" --cuts "$TMP/iso.json" --method lscm --out "$TMP/iso_cut.obj"
expect 2 "--field: unknown vertex field 'distanc'" curve isolines "$TMP/plane.obj" --field distanc --from v:1 --levels 2 --out "$TMP/x.json"
expect 2 "curve isolines: --field distance needs --from" curve isolines "$TMP/plane.obj" --field distance --levels 2 --out "$TMP/x.json"
expect 2 "curve isolines: give one of --levels N and --values A,B,..." \
  curve isolines "$TMP/plane.obj" --field gauss --levels 2 --values 1 --out "$TMP/x.json"
expect 2 "--max-deviation: not an option of curve isolines" \
  curve isolines "$TMP/plane.obj" --field gauss --levels 2 --max-deviation 1 --out "$TMP/x.json"

# The modes: --monotone (one sweep per step) and --free (the free iteration, every sweep taken: as
# many sweeps as steps, so no "in N steps"); not both.
expect 0 - curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 0.5 --monotone --out "$TMP/sm.json"
grep -qE "^curve 0 \(cut\): [0-9]+ sweeps \((converged|iteration limit)\), points" "$TMP/out" && pass ||
  fail "monotone figures: $(cat "$TMP/out")"
expect 0 - curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 0.5 --free --out "$TMP/sf.json"
grep -qE "^curve 0 \(cut\): [0-9]+ sweeps \((converged|iteration limit)\), points [0-9]+ -> [0-9]+, .*of 0.5$" "$TMP/out" &&
  pass || fail "free figures: $(cat "$TMP/out")"
expect 2 "--monotone, --free: choose one" \
  curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 0.5 --monotone --free --out "$TMP/x.json"

# Errors: one line each.
expect 1 "$TMP/c.json: drawn on a mesh of 441 vertices, $TMP/small.obj has 3" \
  curve smooth "$TMP/small.obj" "$TMP/c.json" --max-deviation 1 --out "$TMP/x.json"
expect 2 "curve smooth: --max-deviation is required" curve smooth "$TMP/plane.obj" "$TMP/c.json" --out "$TMP/x.json"
expect 2 "--max-deviation: must be a positive number of mm" \
  curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation -1 --out "$TMP/x.json"
expect 2 "--balance: must be in [0, 1)" curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 1 --balance 1 --out "$TMP/x.json"
expect 2 "--points: not an option of curve smooth" \
  curve smooth "$TMP/plane.obj" "$TMP/c.json" --max-deviation 1 --points v:1,2 --out "$TMP/x.json"
expect 2 "--out" curve draw "$TMP/plane.obj" --points v:1,30 --out "$TMP/x.obj"
expect 1 "--points: vertex 999 is outside" curve draw "$TMP/plane.obj" --points v:1,999 --out "$TMP/x.json"
expect 2 "curve: unknown action 'bend'" curve bend "$TMP/plane.obj"
[ ! -e "$TMP/x.json" ] && pass || fail "a failed run left an output"
finish
