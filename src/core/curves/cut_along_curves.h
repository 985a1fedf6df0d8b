#pragma once
/// Cutting a triangle mesh along surface curves (Lawonn 2014, section 3.2: the curves' points lie on
/// edges, at vertices or inside faces, each segment inside one triangle; the cut is what the curves
/// are drawn for). Two steps:
///
/// 1. Refinement: every curve point becomes a vertex (a point on an edge splits the edge and its
///    faces, a point inside a face splits the face in three) and every curve segment is traced from
///    its first to its last point inside its triangle, splitting each edge it crosses (another
///    curve's seam included: crossing curves meet at a shared vertex), so that each segment becomes a
///    chain of mesh edges. A curve through a vertex or along an edge uses them as they are.
/// 2. Splitting: the mesh is split along those seam edges. Faces joined across a non-seam edge are one
///    piece (an edge with three or more faces joins them all); a vertex gets one copy per fan of
///    faces joined around it by non-seam edges. So a closed curve separates, and an open curve that
///    ends inside the surface cuts a slit (its end vertex is not split).
///
/// Sliver rule: a curve point or a crossing closer than `snap` x h to an existing vertex of the
/// edge or triangle it falls in is that vertex (a segment passing that close to a vertex goes through
/// it), and a curve point inside a face closer than snap x h to an edge is put on the edge (h: the
/// longest edge of the input face the point lies in, or the edge's length for a point on an edge). So
/// no new vertex is within snap x h of an input vertex, and a curve moves by at most snap x h;
/// `snapped` counts the moves.
///
/// Refused (InvalidInput, one line naming the curve and point): curves that do not lie on the mesh
/// (check_surface_curves), and a curve point or segment inside a face of zero area.
#include <compare>
#include <string>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Options of cut_along_curves.
struct CutOptions {
  /// The sliver threshold above, a share of the local edge length, in [0, 0.25].
  double snap = 0.01;
};

/// One curve segment: segment `segment` of curve `curve` joins its points segment and segment + 1
/// (the last segment of a closed curve joins its last point to its first).
struct CurveSegmentRef {
  int curve = 0;
  int segment = 0;
  friend bool operator==(const CurveSegmentRef&, const CurveSegmentRef&) = default;
  friend auto operator<=>(const CurveSegmentRef&, const CurveSegmentRef&) = default;
};

/// A seam edge of the refined mesh (v0 < v1, rows of CutResult::refined.V) on one curve segment. An
/// edge on two curves (curves running along one edge) appears once per segment.
struct SeamEdge {
  int v0 = 0, v1 = 0;
  CurveSegmentRef on;
};

/// One piece of the cut: its faces (rows of refined.F and mesh.F, ascending) and the curve segments
/// whose seam edges bound it (sorted, each once).
struct CutPiece {
  std::vector<int> faces;
  std::vector<CurveSegmentRef> bounds;
};

/// What cut_along_curves returns.
struct CutResult {
  /// The input refined so that every curve segment is a chain of edges: its first #V rows are the
  /// input's vertices, in order; faces are the input's faces subdivided (each keeps the orientation
  /// of the face it lies in), with new vertices after. The input's texture coordinates are not kept.
  TriMesh refined;
  /// #refined.V: where each refined vertex lies on the input mesh (a vertex, an edge point (v0, v1,
  /// t) or a face point): the map back to the input, for export.
  std::vector<SurfacePoint> origin;
  /// The refined mesh split along the seams: the same faces (rows of refined.F), a vertex copied once
  /// per side of a seam. Its first #refined.V rows are refined's vertices, the copies after them.
  TriMesh mesh;
  /// #mesh.V: the refined vertex each vertex of `mesh` is a copy of.
  std::vector<int> refined_vertex;
  std::vector<SeamEdge> seams;  ///< every seam edge, sorted by (v0, v1, curve, segment)
  std::vector<CutPiece> pieces; ///< in the order of their smallest face
  /// #F: the piece of each face.
  std::vector<int> piece_of_face;
  /// Per curve, per point: the refined vertex it became (after snapping).
  std::vector<std::vector<int>> curve_vertices;
  int snapped = 0;  ///< curve points or crossings moved onto an existing vertex or edge by the sliver rule
};

/// Cuts `mesh` along the curves of `set` (see above). `where` (the curves file) starts every message.
/// Throws InvalidInput as check_surface_curves does, for a snap outside [0, 0.25], for a point or
/// segment in a face of zero area, and (SolverError) when a segment cannot be traced for rounding.
CutResult cut_along_curves(const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where,
                           const CutOptions& opts = {});

}  // namespace unfurl
