#!/usr/bin/env bash
# Regenerates the section "Table 1 of the second seed" of bench/README.md (issue 4): the homogeneity
# indices and aspect ratio of Azariadis and Sapidis 2005 for every flattening method on the landscape
# and the shoe last, printed by bench/table1.cpp, between <!-- table1:begin --> and <!-- table1:end -->.
# usage: bench/run_table1.sh [build-dir]   (default build)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_table1 >/dev/null
TABLE=$(mktemp)
"$BUILD/bench/unfurl_table1" >"$TABLE"
python3 - "$TABLE" bench/README.md <<'PY'
import sys
table, readme = open(sys.argv[1]).read(), sys.argv[2]
text = open(readme).read()
begin, end = "<!-- table1:begin -->", "<!-- table1:end -->"
block = begin + "\n" + table.rstrip() + "\n" + end
if begin in text:
    text = text[: text.index(begin)] + block + text[text.index(end) + len(end):]
else:
    text = text.rstrip() + "\n\n## Table 1 of the second seed (issue 4)\n\n" + block + "\n"
open(readme, "w").write(text)
PY
rm -f "$TABLE"
echo "updated bench/README.md (table1)"
