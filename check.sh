#!/usr/bin/env bash
# Formats our sources, builds, and runs the whole test suite: run before every commit.
set -euo pipefail
cd "$(dirname "$0")"
git ls-files 'src/*.cpp' 'src/*.h' 'tests/*.cpp' 'tests/*.h' 'bench/*.cpp' | xargs -r clang-format -i
cmake -S . -B build >/dev/null
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2
