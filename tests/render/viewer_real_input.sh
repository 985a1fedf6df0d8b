#!/usr/bin/env bash
# Real X input to unfurl-viewer (xdotool, inside xvfb-run): hovering and one quick click (shorter
# than a frame) pick the isoparametric under the cursor, a left drag orbits the camera, and a Ctrl+Q
# tap closes the window. The scripted flags are not used for any of it: --frames only makes the
# viewer print its "result:" and "final:" lines.
# usage: viewer_real_input.sh VIEWER OUT_DIR      exit 0 when all of it holds, else 1 with one line
set -euo pipefail
name=viewer_real_input
log=$2/viewer_real_input.log
source "$(dirname "$0")/xdotool_viewer.sh"
start_viewer "$1" --surface sphere --no-auto --size 1000x600 --hide-panels --frames 1000000
wait_for '^result: geodesic: 0 pieces' 1
viewer_window
xdotool mousemove --window "$win" 750 300
sleep 1
xdotool click 1  # press and release at once: shorter than any frame
wait_for '^result: geodesic: 1 pieces' 1
xdotool mousemove --window "$win" 600 400 mousedown 1
for x in 625 650 675 700 725 750 775 800; do
  sleep 0.1
  xdotool mousemove --window "$win" "$x" 400
done
sleep 0.3
xdotool mouseup 1
sleep 0.5
quit_viewer
final=$(grep '^final:' "$log") || fail "no final line"
case "$final" in *"geodesic: 1 pieces"*) ;; *) fail "the click picked no piece: $final" ;; esac
yaw=$(sed -n 's/.*camera yaw \([-0-9.]*\).*/\1/p' <<<"$final")
# The framing yaw is -0.9; the 200-pixel drag turns it by 200 * 0.008 = 1.6 rad, whatever the frame
# rate: the drag runs from the press's position to the release's (the button events' own positions).
awk -v y="$yaw" 'BEGIN { exit !(y < -2.45 && y > -2.55) }' || fail "the drag did not orbit the camera by its length (yaw $yaw, want -2.5)"
echo "viewer_real_input: picked, orbited to yaw $yaw, closed by Ctrl+Q"
