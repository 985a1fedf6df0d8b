#pragma once
/// From charts to the Flattening every consumer reads (flattening.h): one function, so every method
/// builds its result the same way.
#include <string>
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

/// The Flattening of placed `charts` over a source with vertices `source_V` (#V x 3, mm), whose
/// whole mesh is assembled_mesh (flattening.h). piece = chart index, curve_error as
/// the charts' (empty unless every chart has one), num_pieces, iterations (max) and converged (all)
/// from the charts' figures; notes = `notes` (the method's own; each chart keeps its own).
/// Throws InvalidInput when a chart's source_vertex leaves
/// source_V or has not one entry per chart vertex.
Flattening assemble_flattening(std::string method, const MatrixX3d& source_V, std::vector<Chart> charts,
                               bool uv_scale_is_physical, std::vector<std::string> notes = {});

/// Sets each chart's figures.distortion (Azariadis and Sapidis 2005 indices of its triangles) from the
/// unmirrored mesh: summarize_pieces, area-normalised by one factor when !uv_scale_is_physical. An
/// analysis step of its own, for the callers that show or report per-piece figures (its cost is a
/// pass over every triangle).
void measure_charts(Flattening& f);

/// Every note of a flattening for a report: each chart's as "piece k: ...", in chart order, then the
/// method's.
std::vector<std::string> all_notes(const Flattening& f);

/// One chart holding `mesh` as it is (its own UVs, identity placement, source_vertex = identity):
/// catmull on a mesh with texture coordinates, or a projection shown in place of a result.
Flattening single_chart_flattening(const std::string& method, const TriMesh& mesh, bool uv_scale_is_physical,
                                   std::vector<std::string> notes = {});

}  // namespace unfurl
