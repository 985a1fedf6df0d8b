#!/usr/bin/env bash
# Regenerates the section "LSCM against CGAL" of bench/README.md: builds bench/cgal_compare.cpp against
# CGAL 5.5 (libcgal-dev, installed by setup.sh through libcgal-demo) in its own build folder and runs it
# on the disc meshes of libcgal-demo's data.tar.gz.
# usage: bench/run_cgal_compare.sh [build-dir]   (default build-cgal; the first build takes minutes)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build-cgal}"
cmake -S . -B "$BUILD" -DUNFURL_BUILD_CGAL_COMPARE=ON -DUNFURL_BUILD_VIEWER=OFF >/dev/null
cmake --build "$BUILD" -j2 --target unfurl_cgal_compare >/dev/null
DATA="$BUILD/cgal_data"
if [ ! -f "$DATA/data/meshes/nefertiti.off" ]; then
  mkdir -p "$DATA"
  tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$DATA" data/meshes/nefertiti.off data/meshes/mushroom.off \
    data/meshes/three_peaks.off
fi
TABLE=$(mktemp)
trap 'rm -f "$TABLE"' EXIT
"$BUILD/bench/unfurl_cgal_compare" "$DATA"/data/meshes/{nefertiti,mushroom,three_peaks}.off >"$TABLE"
python3 - "$TABLE" bench/README.md <<'PY'
import sys
table, readme = open(sys.argv[1]).read(), sys.argv[2]
text = open(readme).read()
begin, end = "<!-- cgal:begin -->", "<!-- cgal:end -->"
block = begin + "\n" + table.rstrip() + "\n" + end
text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
open(readme, "w").write(text)
PY
echo "updated bench/README.md (LSCM against CGAL)"
