#pragma once
/// Curves on a triangle mesh as Lawonn 2014 (section 3.2) defines them: a sequence of points, each at a
/// vertex, on an edge or inside a face, such that every segment between consecutive points lies inside
/// one triangle, so the whole polyline lies on the surface. Seam lines, cut lines and the initial
/// curves of mesh pieces are curves of this kind. The file form is io/surface_curves_json.h.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// One point of a surface curve: at vertex v0; on the edge v0-v1 at parameter t (the point
/// (1-t) V(v0) + t V(v1), 0 <= t <= 1); or inside face `face` at barycentric coordinates `bary` (of its
/// corners F(face,0..2), each >= 0, summing to 1).
struct SurfacePoint {
  enum class Kind { Vertex, Edge, Face };
  Kind kind = Kind::Vertex;
  int v0 = -1;                               ///< Vertex: the vertex; Edge: the edge's first end
  int v1 = -1;                               ///< Edge: the edge's second end
  double t = 0;                              ///< Edge: parameter from v0 (0) to v1 (1)
  int face = -1;                             ///< Face: the face
  Eigen::Vector3d bary = Eigen::Vector3d(1, 0, 0);  ///< Face: barycentric coordinates

  /// The point at vertex v.
  static SurfacePoint at_vertex(int v);
  /// The point (1-t) V(a) + t V(b) on the edge a-b.
  static SurfacePoint on_edge(int a, int b, double t);
  /// The point sum_k b(k) V(F(f,k)) inside face f.
  static SurfacePoint in_face(int f, const Eigen::Vector3d& b);
};

/// A curve on the surface: open (a polyline from its first to its last point) or closed (the last
/// point joined back to the first; the first point is not repeated at the end).
struct SurfaceCurve {
  std::string name;                  ///< free text; empty means "curve K" in messages
  bool closed = false;
  std::vector<SurfacePoint> points;  ///< at least 2 (open) or 3 (closed)
};

/// The curves drawn on one mesh, with the vertex count of the mesh they were drawn on (a file check:
/// curves given by vertex and edge indices mean nothing on another mesh).
struct SurfaceCurveSet {
  int vertex_count = 0;
  std::vector<SurfaceCurve> curves;
};

/// The 3D position (mm) of p on mesh: V(v0); (1-t) V(v0) + t V(v1); or sum_k bary(k) V(F(face,k)).
/// Does not check p (see check_surface_curves).
Eigen::Vector3d position(const TriMesh& mesh, const SurfacePoint& p);

/// The 3D positions of a curve's points, one row per point (#points x 3), in order.
MatrixX3d positions(const TriMesh& mesh, const SurfaceCurve& curve);

/// Checks that `set` belongs to `mesh` and that each curve lies on it: the vertex count matches; every
/// index is in range; every edge point's v0-v1 is an edge of the mesh with t in [0, 1]; every face
/// point's coordinates are finite, >= -1e-9 and sum to 1 within 1e-9; a curve has at least 2 points (3
/// if closed); and consecutive points (and the last and first of a closed curve) lie in a common face,
/// so the segment joining them is inside one triangle. Throws InvalidInput "<where>: curve K (name)
/// point I: <reason>" on the first fault.
void check_surface_curves(const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where);

}  // namespace unfurl
