#!/usr/bin/env bash
# What `unfurl render` draws, view by view, checked in the PNG (not only that a PNG was written):
# the split view has a textured surface in both halves, heat maps show many colours of their map
# (not one colour washed out by outliers) with a legend bar, the pattern view has its pieces.
# usage: render_content_test.sh <path-to-unfurl> <scratch-dir> <path-to-unfurl_png_check>
set -u
UNFURL="$1"
TMP="$2"
CHECK="$3"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# render_and_check <name> "<render args>" <png_check args...>: renders to $TMP/<name>.png, then checks it.
render_and_check() {
  local name="$1" args="$2"
  shift 2
  # shellcheck disable=SC2086
  if ! "$UNFURL" render $args --out "$TMP/$name.png" >"$TMP/out" 2>"$TMP/err"; then
    echo "FAIL: unfurl render $args: $(cat "$TMP/err")"
    fails=$((fails + 1))
    return
  fi
  if "$CHECK" "$TMP/$name.png" "$@" >"$TMP/check" 2>&1; then
    passes=$((passes + 1))
  else
    echo "FAIL: $name (unfurl render $args) -> unfurl_png_check $*:"
    cat "$TMP/check"
    fails=$((fails + 1))
  fi
}

# Split: Catmull's checker on the left, the flattening's on the right, each half drawn.
render_and_check split "cone --method geodesic --grid 33x17 --size 320x180" \
  --textured-halves --halves 0.15
# Catmull and flat views: a textured surface over a good part of the picture.
render_and_check catmull "hemisphere --method relax --view catmull --size 240x180" --min-content 0.12
render_and_check flat "hemisphere --method relax --view flat --size 240x180" --min-content 0.12
# Pattern: the shoe last's three pieces (sole, interior, exterior) as separate shapes.
render_and_check pattern "shoe-last --cut last-regions --method relax --view pattern --size 480x270" \
  --pieces 3 --min-content 0.1
# Heat maps: the colours of the field's map over most of its range, and the legend bar. The shoe
# last's Gaussian curvature and Catmull's conformal distortion have outliers (sharp edges, poles)
# that a min..max range lets wash out the rest into one colour.
render_and_check gauss "shoe-last --method catmull --view heat:gauss --size 480x270" \
  --legend diverging --heat-bins diverging 5
render_and_check conformal "sphere --method catmull --view heat:conformal --size 480x270" \
  --legend viridis --heat-bins viridis 5
render_and_check area "hemisphere --method geodesic --view heat:area --size 480x270" \
  --legend diverging --heat-bins diverging 3
# The heat map on the flat pieces (--view pattern --heat), with its legend.
render_and_check pattern_heat "shoe-last --cut last-regions --method relax --view pattern --heat conformal --size 480x270" \
  --legend viridis --heat-bins viridis 4 --pieces 3
# A range chosen by hand: everything above 1.05 in the top colour.
render_and_check range "sphere --method catmull --view heat:conformal --range 1:1.05 --size 480x270" \
  --legend viridis
# point_class of the torus: elliptic outside, hyperbolic inside (discrete legend, no bar).
render_and_check classes "torus --view heat:point_class --size 480x270" --heat-bins diverging 2

# Usage errors of the heat options.
expect_usage() {
  local needle="$1"
  shift
  "$UNFURL" render "$@" --out "$TMP/x.png" >"$TMP/out" 2>"$TMP/err"
  local got=$?
  if [ "$got" != 2 ] || ! grep -qF -- "$needle" "$TMP/err"; then
    echo "FAIL: unfurl render $* -> exit $got, want 2 with '$needle': $(cat "$TMP/err")"
    fails=$((fails + 1))
  else
    passes=$((passes + 1))
  fi
}
expect_usage "--range" cone --view heat:conformal --range 2:1
expect_usage "--range" cone --view heat:conformal --range 1
expect_usage "--range needs a heat map" cone --view split --range 0:1
expect_usage "--heat colours the heat or pattern view" cone --view split --heat conformal
expect_usage "contradicts" cone --view heat:area --heat conformal

finish
