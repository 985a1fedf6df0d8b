# Sourced by the real-input scripts (viewer_*_input.sh): starts unfurl-viewer in the background with
# its output in a log, and gives them one way to fail, wait for a log line, find the window and quit.
# Before sourcing, set `name` (the script's name in messages) and `log` (the viewer's output file).

# start_viewer VIEWER ARGS...: runs it, its pid in $pid.
start_viewer() {
  "$@" >"$log" 2>&1 &
  pid=$!
}

# fail WHY: one line with the end of the viewer's output, the viewer killed, exit 1.
fail() {
  echo "$name: $1 (viewer output: $(tr '\n' '|' <"$log" | tail -c 600))"
  kill "$pid" 2>/dev/null || true
  exit 1
}

# wait_for PATTERN N: waits (up to 120 s) until the log has at least N lines matching PATTERN.
wait_for() {
  for ((i = 0; i < 1200; ++i)); do
    [ "$(grep -c -- "$1" "$log" || true)" -ge "$2" ] && return 0
    kill -0 "$pid" 2>/dev/null || fail "the viewer exited before '$1' x$2"
    sleep 0.1
  done
  fail "timed out waiting for '$1' x$2"
}

# viewer_window: the window's id in $win.
viewer_window() {
  win=$(xdotool search --sync --onlyvisible --name 'Unfurl viewer' | head -1)
  [ -n "$win" ] || fail "no window named 'Unfurl viewer'"
}

# quit_viewer: a Ctrl+Q tap; the viewer must close within 60 s and exit 0.
quit_viewer() {
  xdotool key ctrl+q
  for ((i = 0; i < 600; ++i)); do
    kill -0 "$pid" 2>/dev/null || break
    sleep 0.1
  done
  kill -0 "$pid" 2>/dev/null && fail "Ctrl+Q did not close the window"
  wait "$pid" || fail "the viewer exited with $?"
}
