#!/bin/sh
# Table "ARAP's one-factor start" of bench/README.md: arap_solve from the LSCM map, from the one-factor
# start and by the default rule (ArapStart, src/core/flatten/mesh/arap.h) on the opened hemisphere
# at 10k and 100k triangles and on the 30 discs of the "Flip-free discs" table, one pinned core.
# Prints the table and the load average before and after. Usage: [CORE=n] bench/run_arap_starts.sh [build dir]
set -e
BUILD=${1:-build}
cmake --build "$BUILD" -j2 --target unfurl_arap_starts >/dev/null
D="$BUILD/cgal_data/data/meshes"
uptime
set --
for m in blob.off corner_tris_with_hole.off corner_with_hole.off corner_with_sharp_edge.off cube-ouvert.off cylinder.off cylinder_locally_refined.off degtri_sliding.off fold.off hedra_open.off in.off lion-head.off mannequin-devil.off mesh_with_border.off mesh_with_colors.off mushroom.off nefertiti.off negative.off open_cube.off patch-01.off patch-13.off patch-20.off patch-21.off patch-23.off patch-30.off plane.off poly2x^2+y^2-0.062500.off quad.off three_peaks.off triangle.off; do set -- "$@" "$D/$m"; done
OMP_NUM_THREADS=1 taskset -c ${CORE:-0} "$BUILD/bench/unfurl_arap_starts" 72 225 "$@"
uptime
