# Shared by the command-line test scripts (sourced after UNFURL and TMP are set): the pass/fail
# counters, `expect` for one run of unfurl, `require_cad_files` for the CAD scripts, and `finish` for
# the summary and exit status.
fails=0
passes=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
pass() { passes=$((passes + 1)); }

# expect <code> <stderr-substring or -> <args...>: unfurl exits with <code>, its stderr holds the
# substring, and an error (code != 0) is exactly one line. stdout and stderr stay in $TMP/out, $TMP/err.
expect() {
  local want="$1" needle="$2"
  shift 2
  "$UNFURL" "$@" >"$TMP/out" 2>"$TMP/err"
  local got=$?
  local lines
  lines=$(wc -l <"$TMP/err")
  if [ "$got" != "$want" ]; then
    fail "unfurl $* -> exit $got, want $want; stderr: $(cat "$TMP/err")"
  elif [ "$needle" != "-" ] && ! grep -qF -- "$needle" "$TMP/err"; then
    fail "unfurl $* -> stderr lacks '$needle': $(cat "$TMP/err")"
  elif [ "$want" != 0 ] && [ "$lines" != 1 ]; then
    fail "unfurl $* -> error is not one line: $(cat "$TMP/err")"
  else
    pass
  fi
}

# require_cad_files <dir>: exits with a failure unless <dir> holds the CAD models unfurl_cad_fixtures
# writes (tests/core/cad/write_cad_fixtures.cpp; the CTest fixture cli_cad_files).
require_cad_files() {
  local f
  for f in cylinder.step cone.step half_cylinder.step patch.step cylinder.igs split_cylinder.step box.step; do
    [ -s "$1/$f" ] || { echo "FAIL: $1/$f is missing (written by unfurl_cad_fixtures, the test cli_cad_files)"; exit 1; }
  done
}

# finish: prints the counts; the script's exit status is 0 only without a failure.
finish() {
  echo "$passes passed, $fails failed"
  [ "$fails" = 0 ]
}
