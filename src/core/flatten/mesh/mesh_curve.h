#pragma once
/// The initial curve of a piece on a triangle mesh (the role the initial isoparametric plays in
/// Bennis et al. 1991, section 2.1) and its one text form, shared by the command line and the reports:
///   v:I,J,K,...          a path of vertices (0-based rows of the mesh), consecutive vertices joined by
///                        a shortest edge path when they are not neighbours; a last vertex equal to the
///                        first closes the curve;
///   p:x,y,z/x,y,z/...    3D points (mm), each snapped to the nearest mesh vertex, joined likewise;
///   FILE:K               curve K (0-based) of a curves file (io/surface_curves_json.h) drawn on this
///                        mesh: its points, at their places on the mesh, taken as p: takes points.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/flatten/charts/chart_curve.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct MeshCurve {
  enum class Kind { Vertices, Points, File };
  Kind kind = Kind::Vertices;
  std::vector<int> vertices;            ///< Vertices: the picked vertices
  std::vector<Eigen::Vector3d> points;  ///< Points: the picked points, mm; File: set by load_file_curve
  std::string file;                     ///< File: the curves file
  int index = 0;                        ///< File: the curve's index in it
  bool closed = false;                  ///< File: the file's curve is closed (set by load_file_curve)
};

/// True when `text` has a mesh curve's form: the prefix "v:" or "p:", or FILE:K (a name other than
/// v or p, a colon and digits; a text starting "u=" or "v=" is an isoparametric curve, never a file).
bool is_mesh_curve_text(const std::string& text);

/// The curve as text ("v:12,40,77", "p:1,2,3/4,5,6" or "seams.json:2"), the inverse of parse_mesh_curve.
std::string describe_mesh_curve(const MeshCurve& c);

/// Parses the forms above: at least two vertices or points, vertex indices 0..2^31-1, finite
/// coordinates; FILE:K is parsed without reading the file (load_file_curve reads it). Throws
/// InvalidInput naming the text and the expected form.
MeshCurve parse_mesh_curve(const std::string& text);

/// Reads the curve of a File curve from its file, drawn on `mesh`: sets `points` to the 3D places of
/// its points (mm) and `closed`. Throws IoError / InvalidInput naming the file: unreadable or bad
/// JSON, no curve K, curves drawn on a mesh of another vertex count, a curve off the mesh
/// (check_surface_curves).
void load_file_curve(MeshCurve& c, const TriMesh& mesh);

/// The vertex path of `c` on the mesh of g: the picked vertices (points, a file curve's included,
/// snapped to their nearest vertex) joined by shortest edge paths, a repeated consecutive vertex
/// dropped; a closed file curve ends on its first vertex. A File curve must be loaded
/// (load_file_curve) first. Throws InvalidInput
/// naming the curve when a vertex is outside the mesh, two picks are in different components, the path
/// has fewer than two vertices, or it passes a vertex twice (other than a closed curve's end).
std::vector<int> resolve_mesh_curve(const MeshGraph& g, const MeshCurve& c);

}  // namespace unfurl
