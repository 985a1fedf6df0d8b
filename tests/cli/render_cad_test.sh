#!/usr/bin/env bash
# `unfurl render` of a CAD file (STEP written by unfurl_cad_fixtures), checked in the PNGs: the flat
# view draws the cylinder solid's three faces (checker texture, the trim and seam lines in red) and
# the pattern view its three pieces (the lateral rectangle and the two discs clipped to their trims).
# usage: render_cad_test.sh <path-to-unfurl> <scratch-dir> <path-to-unfurl_png_check> <cad-files-dir>
# (<cad-files-dir>: what unfurl_cad_fixtures wrote, the CTest fixture cli_cad_files; only read here)
set -u
UNFURL="$1"
TMP="$2"
CHECK="$3"
CAD="$4"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"
require_cad_files "$CAD"

# render_and_check <name> "<render args>" <png_check args...>
render_and_check() {
  local name="$1" args="$2"
  shift 2
  # shellcheck disable=SC2086
  if ! "$UNFURL" render $args --out "$TMP/$name.png" >"$TMP/out" 2>"$TMP/err"; then
    fail "unfurl render $args: $(cat "$TMP/err")"
    return
  fi
  if "$CHECK" "$TMP/$name.png" "$@" >"$TMP/check" 2>&1; then pass; else fail "$name (unfurl render $args) -> unfurl_png_check $*: $(cat "$TMP/check")"; fi
}

# The solid from above: a textured surface (many shades of the checker) with its red outlines.
render_and_check flat "$CAD/cylinder.step --method geodesic --grid 33x17 --view flat --camera 30,40,200 --size 320x180" \
  200 --min-content 0.05 --colour DB1F1A 0.003
# Its pattern: three separate pieces, the lateral rectangle and the two discs.
render_and_check pattern "$CAD/cylinder.step --method arap --grid 33x17 --view pattern --size 480x270" \
  --pieces 3 --min-content 0.1
# The half cylinder with its top: two pieces.
render_and_check half "$CAD/half_cylinder.step --method arap --grid 33x17 --view pattern --size 320x180" \
  --pieces 2 --min-content 0.1
# No Catmull view for a CAD model of several faces: one line saying why.
expect 2 "--view split needs Catmull's parameter coordinates" render "$CAD/half_cylinder.step" --view split \
  --out "$TMP/split.png"
finish
