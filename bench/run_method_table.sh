#!/usr/bin/env bash
# Regenerates the table "Every mesh method at 10k, 100k and 1M faces (issue 13)" of bench/README.md:
# `unfurl flatten` of the opened hemisphere meshes (unfurl sample hemisphere, 72 x 72, 225 x 225,
# 708 x 708 samples: 9940, 99904 and 998284 triangles) by every mesh method, one piece
# (--pieces one) and automatic pieces (--pieces auto), each run once under /usr/bin/time -v on one
# core (taskset -c 0, OMP_NUM_THREADS=1): CPU time (user + sys) and peak memory (maximum resident set).
# The first seed's mesh methods (geodesic, relax) have automatic pieces only (pieces grown around
# initial curves, mesh_pieces.h; no --pieces option): their case is METHOD:auto, run with defaults.
# usage: bench/run_method_table.sh [build-dir] [--1m | --sizes "72 225 708"] [--cases "lscm:one arap:auto ..."]
#                                  [--baseline OTHER-BUILD-DIR] [--limit SECONDS] [--core N]
#        --1m adds the 1M-face cases (minutes); --sizes and --cases run a subset (results of earlier
#        runs stay in the output folder and in the table); --baseline runs the same cases with
#        another build's unfurl in the same run (e.g. the main branch), for ratios measured under the
#        same load; --limit (default 300) gives up a case after that many seconds (the table says so);
#        --core (default 0) is the core every run is pinned to (taskset -c N).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD="${1:-build}"
shift || true
SIZES="72 225"
CASES=""
for m in lscm arap flipfree lae; do for p in one auto; do CASES="$CASES $m:$p"; done; done
CASES="$CASES geodesic:auto relax:auto"
BASE=""
LIMIT=300
CORE=0
while [[ $# -gt 0 ]]; do
  case "$1" in
    --1m) SIZES="72 225 708" ;;
    --sizes) SIZES="$2"; shift ;;
    --cases) CASES="$2"; shift ;;
    --baseline) BASE="$2"; shift ;;
    --limit) LIMIT="$2"; shift ;;
    --core) CORE="$2"; shift ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
  shift
done
export OMP_NUM_THREADS=1
OUT="$BUILD/bench/method_table"
mkdir -p "$OUT"
uptime >"$OUT/load_start.txt"
echo "$CORE" >"$OUT/core.txt"
for n in $SIZES; do
  [[ -f "$OUT/hemi_$n.off" ]] || "$BUILD/unfurl" sample hemisphere --grid "${n}x${n}" --out "$OUT/hemi_$n.off" >/dev/null
done
run() {  # tag unfurl-binary n method pieces
  local tag=$1 bin=$2 n=$3 m=$4 p=$5
  local stem="$OUT/${tag}_${m}_${p}_$n"
  local pieces=(--pieces "$p")
  case "$m" in
    geodesic | relax)
      if [[ "$p" != auto ]]; then echo "$m has automatic pieces only (case $m:auto)" >&2; exit 2; fi
      pieces=() ;;
  esac
  timeout "$LIMIT" /usr/bin/time -v taskset -c "$CORE" "$bin" flatten "$OUT/hemi_$n.off" --method "$m" "${pieces[@]}" \
    --quiet --out "$stem.obj" --report "$stem.json" >/dev/null 2>"$stem.time" || echo "exit $?" >>"$stem.time"
  rm -f "$stem.obj"
}
for n in $SIZES; do
  for c in $CASES; do
    run new "$BUILD/unfurl" "$n" "${c%%:*}" "${c##*:}"
    if [[ -n "$BASE" ]]; then run base "$BASE/unfurl" "$n" "${c%%:*}" "${c##*:}"; fi
  done
done
uptime >"$OUT/load_end.txt"
python3 bench/format_method_table.py "$OUT" "72 225 708" bench/README.md
echo "updated bench/README.md (every mesh method)"
