#!/usr/bin/env bash
# Every kind of glTF file `unfurl flatten` and `unfurl sample` write, through the Khronos glTF validator
# (validate_gltf.mjs: no error, warning, info or hint): .glb and .gltf, a built-in surface and mesh
# files (OFF, and a glTF read back in metres), one piece and several, the 3d, flat and both layouts,
# the checker and a user's image. Usage: validate_test.sh UNFURL WORKDIR CGAL_DATA. Exit 77 (skip)
# when node, the npm packages or libcgal-demo's meshes are missing (setup.sh installs them).
# CGAL_DATA: where libcgal-demo's data.tar.gz is (or gets) extracted, as tests/support/test_paths.cpp does.
set -euo pipefail
unfurl=$1 work=$2 cgal=$3
meshes=$cgal/data/meshes
if [ ! -f "$meshes/mushroom.off" ]; then
  [ -f /usr/share/doc/libcgal-dev/data.tar.gz ] || { echo "SKIP: libcgal-demo's meshes are not installed (setup.sh)"; exit 77; }
  # Into a folder of its own, then renamed into place (atomic; fails harmlessly once another test
  # process has done it), so the tests reading these files in parallel never see half of them.
  tmp="$cgal/extracting-$$"
  mkdir -p "$tmp" && tar -xzf /usr/share/doc/libcgal-dev/data.tar.gz -C "$tmp" data/meshes
  mv -T "$tmp/data" "$cgal/data" 2>/dev/null || true
  rm -rf "$tmp"
  [ -f "$meshes/mushroom.off" ] || { echo "libcgal-demo's meshes could not be extracted into $cgal" >&2; exit 1; }
fi
here=$(cd "$(dirname "$0")" && pwd)
command -v node >/dev/null || { echo "SKIP: node is not installed (setup.sh)"; exit 77; }
[ -d "$here/node_modules/gltf-validator" ] || { echo "SKIP: npm gltf-validator is not installed in tests/js (setup.sh)"; exit 77; }
rm -rf "$work" && mkdir -p "$work"
f() { "$unfurl" flatten "$@" --quiet >/dev/null; }
f cone --method geodesic --out "$work/cone.glb"                                          # surface, one piece, 3d
f cone --method geodesic --texture checker:5 --gltf-layout flat --out "$work/cone_flat.gltf"
f shoe-last --cut last-regions --method geodesic --gltf-layout both --out "$work/last.gltf"   # three named pieces
f shoe-last --cut last-regions --method geodesic --gltf-layout both --out "$work/last.glb"
f shoe-last --cut last-regions --method geodesic --sheet-width 250 --mirror-pieces --gltf-layout both \
  --out "$work/last_mirrored.glb"                                                       # a piece nested mirrored
"$unfurl" render cone --size 64x64 --quiet --out "$work/tile.png" >/dev/null        # a power-of-two PNG (else the
f hemisphere --method relax --texture "$work/tile.png:25" --out "$work/image.glb"      # validator notes NPOT): a user's image
f "$meshes/mushroom.off" --method lscm --gltf-layout both --out "$work/mushroom.glb"     # a mesh file (OFF), auto pieces
f "$meshes/cube.off" --method lscm --gltf-layout both --out "$work/cube.gltf"          # closed: several pieces
f "$work/cone.glb" --method arap --gltf-layout both --out "$work/cone_again.glb"        # a glTF input, in metres
"$unfurl" sample sphere --grid 17x9 --out "$work/sample.glb" >/dev/null        # unfurl sample: the same writer
"$unfurl" sample torus --out "$work/sample.gltf" >/dev/null
grep -q '"materials"' "$work/sample.gltf" || { echo "FAIL: unfurl sample's glTF has no material"; exit 1; }
node "$here/validate_gltf.mjs" "$work"/*.glb "$work"/*.gltf
