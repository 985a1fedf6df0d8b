#!/usr/bin/env bash
# Regenerates the table "Seams that match (issue 15)" of bench/README.md: unfurl_seam_bench on one
# core (taskset -c 0), CPU time per flattening without and with --match-seams, in the same run.
# With a second build directory (another checkout's Release build, e.g. the commit before a change),
# its unfurl_seam_bench runs right after, in the same session, and the table gets its "on" time too.
# usage: bench/run_seam_bench.sh [build-dir [baseline-build-dir]]   (Release builds)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
cmake --build "$BUILD" -j2 --target unfurl_seam_bench >/dev/null
OUT="$BUILD/bench/seam_bench"
mkdir -p "$OUT"
taskset -c 0 "$BUILD/bench/unfurl_seam_bench" --benchmark_format=json --benchmark_min_time=0.5 >"$OUT/bench.json"
BASE_JSON=""
if [ $# -ge 2 ]; then
  BASE_JSON="$OUT/baseline.json"
  taskset -c 0 "$2/bench/unfurl_seam_bench" --benchmark_format=json --benchmark_min_time=0.5 >"$BASE_JSON"
fi
python3 - "$OUT/bench.json" bench/README.md "$BASE_JSON" "$(git -C "${2:-.}" log -1 --format=%h 2>/dev/null || true)" <<'PY'
import datetime, json, re, sys
data = json.load(open(sys.argv[1]))
rows = {b["name"]: b for b in data["benchmarks"]}
base = {b["name"]: b for b in json.load(open(sys.argv[3]))["benchmarks"]} if sys.argv[3] else None
ms = lambda b: b["cpu_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
out = ["<!-- seams:begin -->",
       f"Measured {datetime.date.today()} on one core of this machine (load average {', '.join(f'{x:.1f}' for x in data['context'].get('load_avg', []))}),",
       "Release, CPU time per flattening; the ratio is the time with `--match-seams on` over the time without, both in this run.",
       "",
       *([f"The baseline columns are the build of commit {sys.argv[4]}, run right after in the same session.", ""] if base else []),
       "| flattening | points | pieces | off ms | on ms | on / off |" + (" baseline on ms | baseline on / off | on, baseline / now |" if base else ""),
       "|---|---:|---:|---:|---:|---:|" + ("---:|---:|---:|" if base else "")]
for label, off, on in [("shoe last, last regions, relax (default grid)", "BM_ShoeLastRegions/0", "BM_ShoeLastRegions/1"),
                       ("sphere 33x33, geodesic, automatic pieces", "BM_SpherePieces/0/33", "BM_SpherePieces/1/33"),
                       ("sphere 129x129, geodesic, automatic pieces", "BM_SpherePieces/0/129", "BM_SpherePieces/1/129")]:
    a, b = rows[off], rows[on]
    pieces = str(int(a["pieces"])) if "pieces" in a else "3"
    row = f"| {label} | {int(a['points'])} | {pieces} | {ms(a):.1f} | {ms(b):.1f} | {ms(b) / ms(a):.1f} |"
    if base:
        c, d = base[off], base[on]
        row += f" {ms(d):.1f} | {ms(d) / ms(c):.1f} | {ms(d) / ms(b):.2f} |"
    out.append(row)
out.append("<!-- seams:end -->")
text = open(sys.argv[2]).read()
block = "\n".join(out)
if "<!-- seams:begin -->" in text:
    text = re.sub(r"<!-- seams:begin -->.*?<!-- seams:end -->", lambda m: block, text, flags=re.S)
else:
    text += ("\n## Seams that match (issue 15)\n\n`bench/run_seam_bench.sh` (build/bench/unfurl_seam_bench, "
             "`bench/bench_match_seams.cpp`): the cost of `--match-seams on` (docs/match_seams.md).\n\n" + block + "\n")
open(sys.argv[2], "w").write(text)
PY
echo "updated bench/README.md (seams)"
