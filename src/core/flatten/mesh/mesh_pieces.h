#pragma once
/// The piece driver of the first seed on triangle meshes (Bennis et al. 1991, section 2.1 step I in
/// mesh form; docs/bennis_on_meshes.md): a piece grown around each explicit initial curve, in order,
/// then around automatic curves on the faces still free until every face is covered; the pieces laid
/// out without overlap (layout_charts) and assembled (assemble_flattening). Every piece is a
/// flip-free topological disc without self-overlap by construction (mesh_growth.h), so closed meshes,
/// meshes with holes and several components are covered too.
///
/// Automatic initial curve: the longest shortest edge path of the free region (a double sweep: the
/// vertex farthest from a free face's corner, then the vertex farthest from that one). A shortest path
/// is a discrete geodesic, k_g = 0, so it develops onto a straight line without error (section 3.1),
/// the choice of least geodesic curvature; the longest one lets the piece reach along the whole
/// region, as the grid driver's largest-piece rule prefers. An automatic piece is kept only under its
/// thresholds: where that curve grows nothing or only a ring above them (over_threshold: a region of a
/// few faces whose diameter of two edges closes their fan badly), the region is grown from the curve's
/// first edge alone, else from a side of its first free face, else that face is laid out alone. A piece
/// around a curve the user gave may stay above its threshold, and reports it.
#include <functional>
#include <string>
#include <vector>

#include "core/flatten/flattening.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/mesh/free_region_sweep.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/mesh_piece.h"

namespace unfurl {

/// A mesh piece method: develops one piece around a vertex path within the free faces.
using MeshDevelopFn = std::function<MeshPiece(const MeshGraph&, const std::vector<int>& curve,
                                              const std::vector<unsigned char>& free_face, const GrowOptions&)>;

/// The automatic initial curve of the free faces (see above); empty when no face is free.
std::vector<int> automatic_mesh_curve(const MeshGraph& g, const std::vector<unsigned char>& free_face);

/// The same curve from free face f0 (the first free face), the sweeps on `sweep`'s buffers: what the
/// driver calls once per piece, at the cost of the free region reached rather than #V.
std::vector<int> automatic_mesh_curve(const MeshGraph& g, const std::vector<unsigned char>& free_face, int f0,
                                      FreeRegionSweep& sweep);

/// Pieces covering every face: opts.mesh_curves first (with opts.curve_grow when given), then, when
/// opts.auto_cover, automatic curves. Throws InvalidInput for a curve that does not resolve on the mesh
/// (resolve_mesh_curve), touches no free face, for grid curves (opts.curves) or a curve_grow of another
/// length; Cancelled by opts.progress.
std::vector<MeshPiece> flatten_mesh_pieces(const MeshGraph& g, const MeshDevelopFn& develop,
                                           const PiecesOptions& opts = {});

/// The Flattening of mesh pieces: one chart each (V = the piece's vertices, F its faces, UV = P,
/// curve_error = the Cr of each face's ring, figures from the piece), laid out and assembled over the
/// mesh's vertices. Chart ids from the mesh, the faces, `method`, `options_id` and the curve.
Flattening mesh_pieces_flattening(const TriMesh& mesh, const std::vector<MeshPiece>& pieces, const std::string& method,
                                  std::uint64_t options_id = 0);

}  // namespace unfurl
