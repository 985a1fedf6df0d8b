#!/usr/bin/env bash
# Honest results on the command line (issue 12, item 1): a result with a problem says so, one
# warning line per problem on stderr naming the input and the piece, a `problems` list in the report,
# exit code 3 under --strict (0 without it, the outputs written either way); an empty result is an
# error (exit 1) and writes nothing; the README's showcase command runs clean.
# usage: problems_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"

# run <want-exit> <args...>: runs unfurl, keeps stdout/stderr in $TMP/out, $TMP/err
run() {
  local want="$1"
  shift
  "$UNFURL" "$@" >"$TMP/out" 2>"$TMP/err"
  local got=$?
  [ "$got" = "$want" ] && pass || fail "unfurl $* -> exit $got, want $want; stderr: $(cat "$TMP/err")"
}
report_problems() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(len(r['problems']))" "$1"; }
report_kinds() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(' '.join(sorted({p['kind'] for p in r['problems']})))" "$1"; }

# The README's showcase: the default (energy) relaxation of the shoe last's three regions is clean.
run 0 flatten shoe-last --method relax --cut last-regions --out "$TMP/last.obj" --report "$TMP/last.json" --strict
[ ! -s "$TMP/err" ] && pass || fail "showcase printed warnings: $(cat "$TMP/err")"
[ "$(report_problems "$TMP/last.json")" = 0 ] && pass || fail "showcase report lists problems"
grep -q "no problem found" "$TMP/out" && pass || fail "summary does not say the result passed: $(cat "$TMP/out")"

# The paper's centroid rule on the same pieces diverges: warnings per piece, problems in the report,
# exit 0 without --strict, 3 with it, the mesh written in both cases.
run 0 flatten shoe-last --method relax --relaxation centroid --cut last-regions --out "$TMP/c.obj" --report "$TMP/c.json"
grep -q "^unfurl: warning: shoe-last: piece 0: .*diverged" "$TMP/err" && pass || fail "no divergence warning: $(cat "$TMP/err")"
grep -q "flipped triangle" "$TMP/err" && pass || fail "no flipped-triangle warning: $(cat "$TMP/err")"
[ "$(grep -c '^unfurl: warning: ' "$TMP/err")" = "$(report_problems "$TMP/c.json")" ] && pass ||
  fail "one warning line per reported problem"
case "$(report_kinds "$TMP/c.json")" in *diverged*flipped*) pass ;; *) fail "report kinds: $(report_kinds "$TMP/c.json")" ;; esac
rm -f "$TMP/c.obj"
run 3 flatten shoe-last --method relax --relaxation centroid --cut last-regions --out "$TMP/c.obj" --strict
[ -s "$TMP/c.obj" ] && pass || fail "--strict did not write the output"

# A grid too coarse to develop: degenerate triangles and a threshold the piece could not meet; the
# summary does not print a distortion outside its range (a conformal mean of 0).
run 3 flatten cone --method relax --grid 3x3 --out "$TMP/coarse.obj" --report "$TMP/coarse.json" --strict
grep -q "degenerate triangle" "$TMP/err" && pass || fail "no degenerate warning: $(cat "$TMP/err")"
grep -q "conformal distortion mean 0[,;]" "$TMP/out" && fail "summary prints conformal mean 0: $(cat "$TMP/out")" || pass
python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['distortion']['conformal']['mean']; sys.exit(0 if c is None or c >= 1 else 1)" \
  "$TMP/coarse.json" && pass || fail "report conformal mean outside [1, inf)"

# mesh methods: arap on the torus cut open folds (a flipped triangle) and says so
run 3 flatten torus --method arap --out "$TMP/t.obj" --strict
grep -q "piece 0: .*flipped" "$TMP/err" && pass || fail "torus arap: $(cat "$TMP/err")"

# render takes --strict too
run 3 render shoe-last --method relax --relaxation centroid --cut last-regions --view pattern --size 64x64 \
  --out "$TMP/c.png" --strict

# An empty result is an error naming the input, and nothing is written.
rm -f "$TMP/empty.obj"
run 1 flatten cone --method geodesic --grid 2x2 --out "$TMP/empty.obj"
grep -q "cone: .*empty result" "$TMP/err" && pass || fail "empty result message: $(cat "$TMP/err")"
[ ! -e "$TMP/empty.obj" ] && pass || fail "an empty result wrote a file"

# --strict is documented
"$UNFURL" flatten --help | grep -q -- "--strict" && pass || fail "flatten --help lacks --strict"

finish
