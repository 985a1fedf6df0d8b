#pragma once
/// The result of a mesh method that gives one flat point per vertex (LSCM, ARAP) as charts.
#include <cstdint>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl {

/// The identity of a triangle mesh for chart ids (charts/identity.h): its V and F.
std::uint64_t mesh_identity(const TriMesh& mesh);

/// One chart per piece k in [0, num_pieces): the faces f with piece[f] == k in order, its vertices
/// those of its faces in ascending order (source_vertex), own UVs = their rows of `uv` (#V x 2, the
/// method's frame), FUV = F; figures.method, iterations and converged as given. The charts are laid
/// out by layout_charts and assembled over mesh.V (one UV per vertex, FUV = F). faces_id from the
/// mesh and the chart's faces; id adds the method and `options_id`. Throws InvalidInput when piece
/// has not one entry in [0, num_pieces) per face or uv not one row per vertex.
Flattening vertex_uv_flattening(const std::string& method, const TriMesh& mesh, const MatrixX2d& uv,
                                const Eigen::VectorXi& piece, int num_pieces, std::uint64_t options_id = 0,
                                int iterations = 0, bool converged = true, std::vector<std::string> notes = {});

}  // namespace unfurl
