#!/usr/bin/env bash
# Real X input to the viewer's curve tool (xdotool, inside xvfb-run), on a mesh file: five clicks on
# the surface, Backspace (removes the fifth point), C (closes the curve) and Ctrl+Q. The scripted
# flags only turn the tool on and make the viewer print its curves at the end.
# usage: viewer_curve_input.sh VIEWER MESH OUT_DIR      exit 0 when all of it holds, else 1 with one line
set -euo pipefail
name=viewer_curve_input
log=$3/viewer_curve_input.log
source "$(dirname "$0")/xdotool_viewer.sh"
start_viewer "$1" "$2" --method lscm --curve-tool --view flat --size 1000x600 --hide-panels --frames 1000000
wait_for '^result: lscm' 1
viewer_window
for p in "380 300" "520 290" "600 350" "470 370" "430 340"; do
  xdotool mousemove --window "$win" $p
  sleep 0.5
  xdotool click 1
  # The release is seen a frame after the press; the cursor must still be there then (a loaded
  # software renderer takes up to a second a frame).
  sleep 1.5
done
xdotool key BackSpace
sleep 1.5
xdotool key c
sleep 1.5
quit_viewer
line=$(grep '^curve 0 ' "$log") || fail "no curve was drawn"
case "$line" in *"closed, 4 picks, jagged"*"smoothed"*) ;; *) fail "expected a closed curve of 4 picks: $line" ;; esac
grep -q '^curve 1 ' "$log" && fail "more than one curve: $(grep '^curve 1 ' "$log")"
echo "viewer_curve_input: $line"
