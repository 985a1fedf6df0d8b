#!/usr/bin/env bash
# The first seed's methods on every mesh of libcgal-demo's data (issue 13): for each mesh, the
# pieces, flipped triangles, overlaps (between pieces and within one), the other problems, the mean
# edge-length error and conformal distortion, and the time; or the one-line refusal. A Markdown table
# on stdout. usage: bench/run_bennis_mesh_corpus.sh [build-dir] [method] [mesh-dir] [timeout-s]
set -u
BUILD="${1:-build}"
METHOD="${2:-geodesic}"
DIR="${3:-$BUILD/cgal_data/data/meshes}"
LIMIT="${4:-120}"
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
echo "| mesh | V | F | pieces | flipped | overlaps | other problems | edge error mean | conformal mean | time ms |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for f in "$DIR"/*.off; do
  name=$(basename "$f")
  timeout "$LIMIT" "$BUILD/unfurl" flatten "$f" --method "$METHOD" --out "$TMP/o.obj" --report "$TMP/r.json" --quiet \
    >/dev/null 2>"$TMP/err"
  rc=$?
  if [ "$rc" = 124 ]; then echo "| $name | | | timeout ${LIMIT}s | | | | | | |"; continue; fi
  if [ "$rc" != 0 ]; then echo "| $name | refused: $(tail -1 "$TMP/err" | cut -c1-160) | | | | | | | | |"; continue; fi
  python3 - "$name" "$TMP/r.json" <<'PY'
import collections, json, sys
name, path = sys.argv[1], sys.argv[2]
r = json.load(open(path))
count = collections.Counter()
for p in r["problems"]:
    count[p["kind"]] += p.get("count", 1) if p["kind"] in ("flipped", "overlap", "self_overlap") else 1
d = r["distortion"]
other = ", ".join(f"{k} {v}" for k, v in sorted(count.items()) if k not in ("flipped", "overlap", "self_overlap"))
print(f"| {name} | {r['vertices']} | {r['triangles']} | {r['pieces']} | {count['flipped']} | "
      f"{count['overlap'] + count['self_overlap']} | {other} | {d['edge_length_error']['mean']:.4f} | "
      f"{d['conformal']['mean']:.4f} | {r['time_ms']:.0f} |")
PY
done
