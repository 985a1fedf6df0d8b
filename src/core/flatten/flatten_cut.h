#pragma once
/// A piecewise flattening along drawn curves: the mesh cut along surface curves
/// (curves/cut_along_curves.h) and each piece flattened by any mesh method of the registry, so the
/// result's seams lie exactly on the curves (Bennis et al. 1991, section 5: the regions an expert
/// draws on the surface, flattened one by one; Lawonn 2014, section 3.2, for the curves).
#include <string>
#include <vector>

#include "core/curves/cut_along_curves.h"
#include "core/flatten/flattening.h"
#include "core/flatten/registry.h"

namespace unfurl {

/// How the seams on the curves appear in a flattening of the cut.
struct CutSeams {
  int edges = 0;         ///< seam edges of the cut (an edge on two curves counts once)
  int open = 0;          ///< of them, those the flattening opens (the sides have different flat points)
  double length_mm = 0;  ///< their 3D length
};

/// Flattens the pieces of `cut` with `method` and `opts` (flatten_mesh on cut.mesh: one chart per
/// piece, or more inside a piece where --pieces auto splits it), then gives the charts back to the
/// refined mesh: the result's mesh is cut.refined (the input with the curves' vertices), with split
/// texture coordinates along the seams. A note says how many pieces the curves made. With
/// opts.seams.match the seams (on the curves and between automatic pieces) are matched on the refined
/// mesh (charts/match_seams.h). Throws as flatten_mesh does.
Flattening flatten_cut(const CutResult& cut, const std::string& method, const FlattenOptions& opts = {});

/// The seams of `cut` in `f` (a flattening of it, flatten_cut): every one is open unless the method
/// joined two sides, which would be a fault.
CutSeams cut_seams(const CutResult& cut, const Flattening& f);

}  // namespace unfurl
