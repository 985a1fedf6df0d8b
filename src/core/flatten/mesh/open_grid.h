#pragma once
/// Mesh methods on a sampled surface: the grid's triangles (triangulate_grid) on its samples without
/// welding across periodic seams, so they open into the boundary and the grid is one topological
/// disc; a row collapsed onto a pole stays one vertex (its fan would fold if opened);
/// and the way back, the result expressed on the welded vertices of grid_to_mesh with one UV per grid
/// sample (seams split the UVs, as for every grid method).
#include "core/flatten/flattening.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {

/// V = the grid samples (#nu*nv), F = triangulate_grid(g) with every run of coincident grid
/// neighbours (a pole) through its first sample; no UVs.
TriMesh open_grid_mesh(const SampledGrid& g);

/// `open` (a flattening of open_grid_mesh(g)) on the welded mesh: each chart's source vertices
/// through the weld (grid_weld_map), reassembled over the welded V (seams split the UVs).
Flattening weld_grid_flattening(const SampledGrid& g, Flattening open);

}  // namespace unfurl
