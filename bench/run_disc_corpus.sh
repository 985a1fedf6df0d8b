#!/bin/sh
# Flip-free discs table of bench/README.md: lscm, arap and flipfree on every topological disc of
# libcgal-demo's meshes (extracted by the test build under build/cgal_data). Usage: bench/run_disc_corpus.sh [build dir]
set -e
BUILD=${1:-build}
cmake --build "$BUILD" -j2 --target unfurl_disc_corpus
"$BUILD/bench/unfurl_disc_corpus" "$BUILD/cgal_data/data/meshes"
