#!/usr/bin/env bash
# Command-line conventions of `unfurl` (issue 12, item 5): --version, help CMD, did-you-mean,
# `-` for standard output, output extensions, the memory estimate, the progress bar on a terminal,
# write errors, outputs committed together and kept distinct, decimal numbers only, errors naming
# the input. Each check fails on the behaviour before the item.
# usage: conventions_test.sh <path-to-unfurl> <scratch-dir>
set -u
UNFURL="$1"
TMP="$2"
rm -rf "$TMP" && mkdir -p "$TMP"
source "$(dirname "$0")/test_lib.sh"


# --version and help CMD
expect 0 - --version
grep -qE '^unfurl [0-9]+\.[0-9]+\.[0-9]+$' "$TMP/out" && pass || fail "--version printed: $(cat "$TMP/out")"
"$UNFURL" flatten --help >"$TMP/flatten_help"
expect 0 - help flatten
cmp -s "$TMP/out" "$TMP/flatten_help" && pass || fail "help flatten differs from flatten --help"
expect 2 "unknown command 'flaten' (did you mean flatten?" help flaten
expect 2 "help: expected one command" help flatten sample

# did-you-mean: commands, surfaces, methods, fields, flags
expect 2 "unknown command 'rendr' (did you mean render?" rendr cone
expect 2 "unknown surface or mesh file 'con' (did you mean cone?)" flatten con --out "$TMP/x.obj"
expect 2 "unknown surface 'hemisfere' (did you mean hemisphere?)" sample hemisfere --out "$TMP/x.obj"
expect 2 "unknown method 'geodesc' (did you mean geodesic?" flatten cone --method geodesc --out "$TMP/x.obj"
expect 2 "unknown field 'conformall' (did you mean conformal?" render cone --view heat:conformall --out "$TMP/x.png"
expect 2 "unknown view 'splt' (did you mean split?" render cone --view splt --out "$TMP/x.png"
expect 2 "unknown option --ouf (did you mean --out?)" sample cone --ouf "$TMP/x.obj"
expect 2 "unknown option --threshhold (did you mean --threshold?)" flatten cone --threshhold 1 --out "$TMP/x.obj"
[ ! -e "$TMP/x.obj" ] && pass || fail "a refused run wrote x.obj"

# `-` is standard output for a single file, and messages then go to stderr
expect 0 - sample cone --grid 5x4 --out -
grep -q '^v ' "$TMP/out" && ! grep -q '^sampled' "$TMP/out" && pass || fail "sample --out - did not write OBJ alone on stdout"
grep -q '^sampled cone' "$TMP/err" && pass || fail "sample --out -: no message on stderr"
[ ! -e ./- ] && [ ! -e "$TMP/-" ] && pass || fail "--out - wrote a file named -"
expect 0 - flatten cone --grid 6x5 --out "$TMP/f.obj" --report -
python3 -c 'import json,sys; assert json.load(open(sys.argv[1]))["method"] == "catmull"' "$TMP/out" && pass ||
  fail "flatten --report - is not the JSON report"
expect 0 - render cone --grid 9x5 --size 32x32 --out -
head -c 8 "$TMP/out" | od -An -c | grep -q "P   N   G" && pass || fail "render --out - is not a PNG"
expect 2 "every output needs its own file" flatten cone --out - --report -

# An output extension the writer does not produce is refused before any work
expect 2 "--out: '$TMP/x.jpg': the extension .jpg is not written here (expected .png" render cone --out "$TMP/x.jpg"
expect 2 "expected .json" flatten cone --out "$TMP/y.obj" --report "$TMP/y.txt"
expect 2 "expected .csv" flatten cone --out "$TMP/y.obj" --face-fields "$TMP/y.json"
expect 2 "expected .obj, .off, .gltf or .glb" sample cone --out "$TMP/y.png"
[ ! -e "$TMP/x.jpg" ] && [ ! -e "$TMP/y.obj" ] && pass || fail "a refused extension still wrote files"

# --out a.obj --report a.obj (however spelt) is refused
expect 2 "every output needs its own file" flatten cone --out "$TMP/a.obj" --report "$TMP/a.obj"
expect 2 "every output needs its own file" flatten cone --out "$TMP/a.obj" --face-fields "$TMP/b.csv" --vertex-fields "$TMP/./b.csv"

# Numbers are decimal: 0x10 is not 16, nan is not a number
expect 2 "--param radius: '0x10' is not a finite number" sample hemisphere --param radius=0x10 --out "$TMP/x.obj"
expect 2 "'0x1' is not a finite number" flatten cone --method relax --omega 0x1 --update damped --out "$TMP/x.obj"
expect 2 "--grid" sample cone --grid 0x10 --out "$TMP/x.obj"

# Memory: a grid inside the documented range that cannot fit is refused with the estimate, at once
UNFURL_MEMORY_AVAILABLE=8000000000 expect 1 "sample: cone on a 20000x20000 grid: needs about 160.0 GB, more than the 8.0 GB available" \
  sample cone --grid 20000x20000 --out "$TMP/huge.obj"
UNFURL_MEMORY_AVAILABLE=1000000000 expect 1 "with arap: needs about" flatten hemisphere --method arap --grid 1000x1000 --out "$TMP/huge.obj"
expect 1 "more than the" sample cone --grid 20000x20000 --out "$TMP/huge.obj"  # 160 GB: more than this machine has
[ ! -e "$TMP/huge.obj" ] && pass || fail "a refused run wrote huge.obj"

# Write errors on every output, standard output included, are errors
if [ -w /dev/full ]; then
  expect 1 "/dev/full: write error (No space left on device)" render cone --grid 9x5 --size 32x32 --out /dev/full
  "$UNFURL" sample cone --grid 5x4 --out - >/dev/full 2>"$TMP/err"
  [ $? = 1 ] && grep -q "standard output: write error" "$TMP/err" && pass || fail "sample --out - >/dev/full: $(cat "$TMP/err")"
  "$UNFURL" surfaces >/dev/full 2>"$TMP/err"
  [ $? = 1 ] && grep -q "standard output: write error" "$TMP/err" && pass || fail "surfaces >/dev/full: $(cat "$TMP/err")"
  "$UNFURL" --help >/dev/full 2>/dev/null && fail "--help >/dev/full exits 0" || pass
fi

# A failed run leaves no truncated file and replaces no good one; no temporaries stay behind
printf 'good\n' >"$TMP/existing.obj"
expect 1 "/proc/x.json" flatten cone --grid 6x5 --out "$TMP/existing.obj" --report /proc/x.json
[ "$(cat "$TMP/existing.obj")" = good ] && pass || fail "a failed run replaced existing.obj"
mkdir -p "$TMP/ro" && printf 'good\n' >"$TMP/ro/keep.obj"
expect 1 "$TMP/no-dir/f.csv" flatten cone --grid 6x5 --out "$TMP/ro/keep.obj" --face-fields "$TMP/no-dir/f.csv"
[ "$(cat "$TMP/ro/keep.obj")" = good ] && pass || fail "a failed run replaced keep.obj"
expect 0 - flatten cone --grid 6x5 --out "$TMP/ro/keep.obj" --report "$TMP/ro/keep.json"
grep -q '^vt ' "$TMP/ro/keep.obj" && [ -s "$TMP/ro/keep.json" ] && pass || fail "a good run did not replace keep.obj"
[ -z "$(ls -A "$TMP/ro" | grep -v '^keep\.\(obj\|json\)$')" ] && pass || fail "temporaries left: $(ls -A "$TMP/ro")"

# Errors name the input: an empty mesh refused by lscm says which file
printf 'v 0 0 0\nv 1 0 0\n' >"$TMP/empty.obj"
expect 1 "$TMP/empty.obj: lscm: empty mesh" flatten "$TMP/empty.obj" --method lscm --out "$TMP/x.obj"

# Progress: a bar on a terminal's stderr for work over a second, none with --quiet or off a terminal
if command -v script >/dev/null; then
  run="$UNFURL flatten hemisphere --method arap --grid 400x400 --out $TMP/p.obj"  # well over the bar's one-second delay (220x220 took about 1 s once ARAP got faster)
  script -qec "$run" /dev/null >"$TMP/tty" 2>&1
  grep -qE 'flatten arap \[[#-]+\] +[0-9]+%' "$TMP/tty" && pass || fail "no progress bar on a terminal: $(tr '\r' '\n' <"$TMP/tty" | tail -3)"
  grep -qE '\[#+-*\] +[1-9][0-9]*%' "$TMP/tty" && pass || fail "the bar stayed at 0% during arap"
  script -qec "$run --quiet" /dev/null >"$TMP/tty" 2>&1
  ! grep -q 'flatten arap \[' "$TMP/tty" && pass || fail "--quiet still drew a bar"
  $run 2>"$TMP/err" >/dev/null
  [ ! -s "$TMP/err" ] && pass || fail "a bar on stderr that is not a terminal: $(cat "$TMP/err")"
fi

finish
