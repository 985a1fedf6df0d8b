#!/usr/bin/env bash
# Builds the libFuzzer targets of the mesh readers with clang (build-fuzz/) and runs each for SECONDS
# (default 60) on a copy of its seed corpus fuzz/corpus/<format>/. Exits nonzero when any target finds a
# crash, leak, timeout or out-of-memory; the input that did it is left in build-fuzz/findings/<format>/.
# usage: fuzz/run.sh [SECONDS] [FORMAT...]   (FORMAT: obj off gltf glb stl ply; default all six)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
shift || true
formats=("$@")
[ ${#formats[@]} -gt 0 ] || formats=(obj off gltf glb stl ply)

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
cmake -S . -B build-fuzz -DUNFURL_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ "${launcher[@]}" >/dev/null
cmake --build build-fuzz -j2 --target "${formats[@]/#/fuzz_}"

status=0
for f in "${formats[@]}"; do
  dict=fuzz/$f.dict
  [ "$f" = glb ] && dict=fuzz/gltf.dict
  work=build-fuzz/findings/$f
  rm -rf "$work" && mkdir -p "$work/corpus" "$work/cwd"
  cp fuzz/corpus/"$f"/* "$work/corpus/"
  echo "== fuzz_$f for ${seconds}s"
  # Run from an empty folder: the glTF targets look up external buffers next to the (virtual) input.
  if (cd "$work/cwd" && ../../../fuzz/fuzz_"$f" -max_total_time="$seconds" -max_len=65536 -timeout=10 \
      -rss_limit_mb=2048 -malloc_limit_mb=1024 -dict=../../../../"$dict" -artifact_prefix=../ -print_final_stats=1 \
      ../corpus >../log.txt 2>&1); then
    grep -E "^Done [0-9]+ runs" "$work/log.txt" | tail -n 1
  else
    status=1
    echo "fuzz_$f FAILED; last lines of $work/log.txt:" >&2
    tail -n 30 "$work/log.txt" >&2
    ls "$work"/crash-* "$work"/leak-* "$work"/timeout-* "$work"/oom-* 2>/dev/null >&2 || true
  fi
done
exit $status
