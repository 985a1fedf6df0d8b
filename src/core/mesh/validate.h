#pragma once
/// Validation of a TriMesh: what is wrong with it, element by element, and its topology summary.
/// Errors (the mesh cannot be used at all): face or UV indices out of range, FUV of the wrong shape,
/// non-finite coordinates. Problems (the mesh is usable but suspect): degenerate faces, non-manifold
/// edges and vertices, inconsistent orientation, isolated vertices. Topology checks run only when every
/// face index is in range, so an invalid mesh is reported, never dereferenced.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// A list that keeps at most ValidateOptions::max_listed items for printing; count is always exact.
template <class T>
struct CappedList {
  std::vector<T> items;   ///< the first min(count, max_listed) findings, in element order
  std::size_t count = 0;  ///< total number of findings
  bool empty() const { return count == 0; }
};

/// An index out of range: F(face, corner) == value (or FUV(face, corner) for UV indices).
struct IndexProblem {
  int face = 0;
  int corner = 0;
  long long value = 0;
};

/// A coordinate that is NaN or infinite: V(vertex, coordinate) (or UV(vertex, coordinate)).
struct NonFiniteCoordinate {
  int vertex = 0;
  int coordinate = 0;  ///< 0 = x (u), 1 = y (v), 2 = z
  double value = 0;
};

/// Why a face is degenerate.
enum class Degeneracy {
  repeated_index,  ///< two corners carry the same vertex
  zero_area,       ///< area <= degenerate_area_tolerance * (bounding box diagonal)^2
};

/// A degenerate face and its area (in the units of V squared).
struct DegenerateFace {
  int face = 0;
  Degeneracy kind = Degeneracy::zero_area;
  double area = 0;
};

/// An edge a-b (a < b) shared by more than two face sides; faces lists them all in ascending order.
struct NonManifoldEdge {
  int a = 0;
  int b = 0;
  std::vector<int> faces;
};

/// A vertex whose incident faces form more than one fan (faces connected through edges at the vertex).
struct NonManifoldVertex {
  int vertex = 0;
  int fans = 0;
};

/// An interior edge a-b (a < b) that faces face0 < face1 both traverse in the same direction.
struct OrientationConflict {
  int a = 0;
  int b = 0;
  int face0 = 0;
  int face1 = 0;
};

/// Tunables of validate.
struct ValidateOptions {
  /// A face is degenerate when its area <= this * (bounding box diagonal of the finite vertices)^2.
  double degenerate_area_tolerance = 1e-12;
  /// How many findings each list keeps (counts stay exact).
  std::size_t max_listed = 20;
};

/// Everything validate found. Counts are exact; item lists are capped at ValidateOptions::max_listed.
struct ValidationReport {
  int num_vertices = 0;  ///< #V
  int num_faces = 0;     ///< #F
  int num_uvs = 0;       ///< #UV

  // Errors.
  std::string uv_shape_error;                           ///< non-empty when UV/FUV do not match F's shape
  CappedList<IndexProblem> face_index_errors;           ///< F entries outside [0, #V)
  CappedList<IndexProblem> uv_index_errors;             ///< FUV entries outside [0, #UV)
  CappedList<NonFiniteCoordinate> non_finite_vertices;  ///< V entries that are NaN or infinite
  CappedList<NonFiniteCoordinate> non_finite_uvs;       ///< UV entries that are NaN or infinite

  // Problems (filled only when topology_checked).
  bool topology_checked = false;         ///< false when face indices are out of range (topology skipped)
  double degenerate_area_threshold = 0;  ///< absolute area threshold used (tolerance * diagonal^2)
  CappedList<DegenerateFace> degenerate_faces;
  CappedList<NonManifoldEdge> non_manifold_edges;
  CappedList<NonManifoldVertex> non_manifold_vertices;
  CappedList<OrientationConflict> orientation_conflicts;
  CappedList<int> isolated_vertices;  ///< vertices referenced by no face

  // Topology summary (valid only when topology_checked).
  int num_edges = 0;                      ///< unique undirected edges
  int num_boundary_edges = 0;             ///< edges with exactly one face
  CappedList<int> boundary_loop_lengths;  ///< vertices per boundary loop (count = number of loops)
  int num_components = 0;                 ///< face components joined by shared edges
  int euler_characteristic = 0;           ///< #V - #E + #F over all rows of V
  bool closed = false;                    ///< at least one face and no boundary edge
  bool orientable = false;                ///< faces can be oriented consistently across every two-face edge
  /// Sum of the genera of the components, g = (2 * components - (chi - isolated vertices)) / 2; set only
  /// for closed, orientable, edge- and vertex-manifold meshes without repeated-index faces.
  std::optional<int> genus;

  /// True when there is no error (problems allowed).
  bool ok() const;
  /// One line per kind of error, e.g. "2 face indices out of range (first: face 3 corner 1 = 9, 8 vertices)".
  std::vector<std::string> errors() const;
  /// One line per kind of problem, e.g. "1 non-manifold edge (first: edge 0-1 in faces 0, 1, 2)".
  std::vector<std::string> problems() const;
};

/// Checks a mesh and summarises its topology (see ValidationReport). O(#F) after edge_topology; never
/// throws on bad data, which is what it reports.
ValidationReport validate(const TriMesh& mesh, const ValidateOptions& opts = {});

/// Human-readable multi-line report headed by name, as printed by `unfurl info`.
std::string format_report(const ValidationReport& report, const std::string& name);

/// Throws InvalidInput "<where>: face f corner k has vertex index i out of range (n vertices)" for the
/// first bad entry of F. O(#F).
void require_valid_face_indices(const TriMesh& mesh, const std::string& where);

/// Like require_valid_face_indices, and also checks that FUV has one row per face when UV is given (and
/// is empty otherwise) and that its entries index UV. Throws InvalidInput naming the element.
void require_valid_indices(const TriMesh& mesh, const std::string& where);

}  // namespace unfurl
