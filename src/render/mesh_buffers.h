#pragma once
/// A TriMesh on the GPU, uploaded once: one GL vertex per face corner (3 #F, unindexed), so that
/// per-corner UVs, per-face scalars and the barycentric wireframe need no extra machinery. Attributes:
/// 0 position, 1 smooth normal (area weighted over the 3D vertex), 2 uv, 3 per-vertex scalar,
/// 4 per-face scalar, 5 piece id (int). Ranges of vertices, UVs and scalars can be updated later.
#include <glad/gl.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "core/geometry/vertex_normals.h"
#include "core/mesh/topology.h"
#include "core/mesh/tri_mesh.h"
#include "render/gl_name.h"
#include "render/line_buffers.h"

namespace unfurl::render {

/// Optional fields drawn with a mesh.
struct MeshFields {
  Eigen::VectorXd vertex_scalar;  ///< #V values (empty: none). NaN is drawn in the NaN colour.
  Eigen::VectorXd face_scalar;    ///< #F values (empty: none). NaN is drawn in the NaN colour.
  Eigen::VectorXi piece;          ///< #F piece ids >= 0 (empty: uv_charts(mesh), or all 0 without UVs)
  /// #V x 3 smooth normals to shade with (empty: area_weighted_normals(mesh)). A piece cut from a
  /// larger mesh passes the whole mesh's normals, so that its seams shade like the whole.
  MatrixX3d vertex_normal;
};

/// Smooth vertex normals as MeshBuffers shades with them: core vertex_normals with area weights (each
/// face adds (b - a) x (c - a), twice its area times its unit normal) and (0, 0, 1) where that sum
/// vanishes. Throws InvalidInput for a face index out of range or a non-finite vertex.
MatrixX3d area_weighted_normals(const TriMesh& mesh);

/// Smallest and largest finite value of a scalar field.
struct ScalarRange {
  double min = 0.0;
  double max = 0.0;
};

/// GPU buffers of one mesh. Needs a current context; move-only. Keeps no copy of the mesh: only its
/// counts, bounds, the adjacency that maps UV rows and vertices to the GL corners they feed, the
/// outline's UV pairs, the scalar fields and their weights, and CPU mirrors of the two per-corner
/// attributes that range updates rewrite (UVs and vertex scalars).
class MeshBuffers {
 public:
  /// Uploads `mesh` and `fields`. Throws InvalidInput (naming the element) for an empty mesh, face
  /// indices outside V or UV, non-finite positions or UVs, fields of the wrong length or negative
  /// piece ids. A mesh without UVs gets UV = 0 at every corner.
  explicit MeshBuffers(const TriMesh& mesh, const MeshFields& fields = {});
  // Eigen's fixed-size copies (the bounds) are not declared noexcept; none of the members throws on a move.
  MeshBuffers(MeshBuffers&&) noexcept = default;
  MeshBuffers& operator=(MeshBuffers&&) noexcept = default;

  /// New texture coordinates: `UV` holds every UV row as it now is (#UV x 2, the uploaded FUV still
  /// indexing it); rows [first_uv, first_uv + count) (count < 0: to the end) are the ones that changed
  /// and only their corners are uploaded. The UV bounds and the pattern outline are recomputed from
  /// `UV`. Throws InvalidInput if the mesh has no UVs, UV has not #UV rows, the range leaves
  /// 0..#UV-1 or a value in it is not finite.
  void update_uv(const MatrixX2d& UV, int first_uv = 0, int count = -1);
  /// Replaces per-vertex scalars [first_vertex, first_vertex + values.size()) (creating the field,
  /// zero elsewhere, if the mesh had none). Throws InvalidInput if the range leaves 0..#V-1.
  void update_vertex_scalar(int first_vertex, const Eigen::VectorXd& values);
  /// Replaces per-face scalars [first_face, first_face + values.size()) (creating the field if
  /// needed). Throws InvalidInput if the range leaves 0..#F-1.
  void update_face_scalar(int first_face, const Eigen::VectorXd& values);

  /// Issues the triangle draw call (the mesh program must be in use).
  void draw() const;

  int num_vertices() const { return num_vertices_; }
  int num_faces() const { return num_faces_; }
  int num_gl_vertices() const { return 3 * num_faces(); }
  int num_pieces() const { return num_pieces_; }
  bool has_uv() const { return num_uv_ > 0; }
  bool has_vertex_scalar() const { return vertex_scalar_.size() > 0; }
  bool has_face_scalar() const { return face_scalar_.size() > 0; }
  /// The scalar fields as last uploaded (empty if absent).
  const Eigen::VectorXd& vertex_scalar() const { return vertex_scalar_; }
  const Eigen::VectorXd& face_scalar() const { return face_scalar_; }
  /// The share of the surface of each vertex or face (core field_weights of the uploaded mesh):
  /// what a heat map's robust range weighs its values by.
  const Eigen::VectorXd& vertex_weights() const { return vertex_weights_; }
  const Eigen::VectorXd& face_weights() const { return face_weights_; }
  /// Bytes sent to GL buffers by the constructor and every update so far (vertex attributes only,
  /// not the outline): what a caller can check to see that an update touched only its range.
  std::size_t bytes_uploaded() const { return bytes_uploaded_; }
  /// Bounds of the 3D positions and of the UVs (the UV box is the point 0 without UVs).
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  const Eigen::AlignedBox2d& uv_bounds() const { return uv_bounds_; }
  /// Finite range of the scalar fields (nullopt if absent or all NaN).
  std::optional<ScalarRange> vertex_scalar_range() const;
  std::optional<ScalarRange> face_scalar_range() const;
  /// The outline of the flat pattern (core uv_outline: piece boundaries and cuts) as segments at
  /// (u, v, 0). Empty without UVs.
  const LineBuffers& uv_outline() const { return *uv_outline_; }

 private:
  enum Attribute { kPosition, kNormal, kUv, kVertexScalar, kFaceScalar, kPiece, kAttributeCount };

  void set_uv_bounds_and_outline(const MatrixX2d& UV);
  void upload_span(Attribute a, const float* data, int components, int first_corner, int last_corner);

  int num_vertices_ = 0;
  int num_faces_ = 0;
  int num_uv_ = 0;
  int num_pieces_ = 0;
  Eigen::VectorXd vertex_scalar_;
  Eigen::VectorXd face_scalar_;
  Eigen::VectorXd vertex_weights_;
  Eigen::VectorXd face_weights_;
  // Vertex -> corners (3 f + k) at it, compressed rows.
  std::vector<int> vc_start_;
  std::vector<int> vc_corners_;
  // UV index -> corners using it, compressed rows.
  std::vector<int> uvc_start_;
  std::vector<int> uvc_corners_;
  // uv_outline(mesh): pairs of UV indices.
  MatrixX2i uv_boundary_;
  // CPU mirrors of the per-corner attributes that range updates rewrite in spans.
  std::vector<float> uvs_;
  std::vector<float> vertex_scalars_;

  std::size_t bytes_uploaded_ = 0;
  Eigen::AlignedBox3d bounds_;
  Eigen::AlignedBox2d uv_bounds_;
  std::optional<LineBuffers> uv_outline_;
  GlVertexArray vao_;
  std::array<GlBuffer, kAttributeCount> vbo_;
};

}  // namespace unfurl::render
