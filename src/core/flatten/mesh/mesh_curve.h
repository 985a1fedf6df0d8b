#pragma once
/// The initial curve of a piece on a triangle mesh (the role the initial isoparametric plays in
/// Bennis et al. 1991, section 2.1) and its one text form, shared by the command line and the reports:
///   v:I,J,K,...          a path of vertices (0-based rows of the mesh), consecutive vertices joined by
///                        a shortest edge path when they are not neighbours; a last vertex equal to the
///                        first closes the curve;
///   p:x,y,z/x,y,z/...    3D points (mm), each snapped to the nearest mesh vertex, joined likewise.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/charts/chart_curve.h"
#include "core/flatten/mesh/mesh_graph.h"

namespace unfurl {

struct MeshCurve {
  enum class Kind { Vertices, Points };
  Kind kind = Kind::Vertices;
  std::vector<int> vertices;            ///< Vertices: the picked vertices
  std::vector<Eigen::Vector3d> points;  ///< Points: the picked points, mm
};

/// True when `text` has a mesh curve's prefix ("v:" or "p:").
bool is_mesh_curve_text(const std::string& text);

/// The curve as text ("v:12,40,77" or "p:1,2,3/4,5,6"), the inverse of parse_mesh_curve.
std::string describe_mesh_curve(const MeshCurve& c);

/// Parses the forms above: at least two vertices or points, vertex indices 0..2^31-1, finite
/// coordinates. Throws InvalidInput naming the text and the expected form.
MeshCurve parse_mesh_curve(const std::string& text);

/// The vertex path of `c` on the mesh of g: the picked vertices (points snapped to their nearest
/// vertex) joined by shortest edge paths, a repeated consecutive vertex dropped. Throws InvalidInput
/// naming the curve when a vertex is outside the mesh, two picks are in different components, the path
/// has fewer than two vertices, or it passes a vertex twice (other than a closed curve's end).
std::vector<int> resolve_mesh_curve(const MeshGraph& g, const MeshCurve& c);

}  // namespace unfurl
