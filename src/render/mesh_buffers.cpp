#include "render/mesh_buffers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/analysis/field_range.h"
#include "core/error.h"
#include "core/mesh/uv_charts.h"
#include "core/mesh/uv_outline.h"
#include "render/gl_context.h"

namespace unfurl::render {

namespace {

std::string idx(int i) { return std::to_string(i); }

void require(bool ok, const std::string& reason) {
  if (!ok) throw InvalidInput(error_message("MeshBuffers", reason));
}

void require_range(const char* what, int first, long long count, long long size) {
  require(first >= 0 && count >= 0 && first + count <= size, std::string(what) + " range [" + idx(first) + ", " +
                                                                 std::to_string(first + count) + ") outside 0.." +
                                                                 std::to_string(size));
}

const VertexNormalsOptions kShadingNormals{NormalWeighting::area, Eigen::Vector3d(0.0, 0.0, 1.0)};

std::optional<ScalarRange> finite_range(const Eigen::VectorXd& x) {
  std::optional<ScalarRange> r;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double v = x[i];
    if (!std::isfinite(v)) continue;
    if (!r) {
      r = ScalarRange{v, v};
    } else {
      r->min = std::min(r->min, v);
      r->max = std::max(r->max, v);
    }
  }
  return r;
}

}  // namespace

MatrixX3d area_weighted_normals(const TriMesh& mesh) { return vertex_normals(mesh, kShadingNormals); }

MeshBuffers::MeshBuffers(const TriMesh& mesh, const MeshFields& fields)
    : num_vertices_(mesh.num_vertices()), num_faces_(mesh.num_faces()) {
  const int nv = num_vertices_;
  const int nf = num_faces_;
  require(nv > 0 && nf > 0, "empty mesh (" + idx(nv) + " vertices, " + idx(nf) + " faces)");
  const MatrixX3d& V = mesh.V;
  const MatrixX3i& F = mesh.F;
  for (int v = 0; v < nv; ++v) require(V.row(v).allFinite(), "vertex " + idx(v) + " is not finite");
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      require(F(f, k) >= 0 && F(f, k) < nv,
              "F(" + idx(f) + ", " + idx(k) + ") = " + idx(F(f, k)) + " outside 0.." + idx(nv - 1));
    }
  }
  if (mesh.UV.rows() > 0 && !mesh.has_uv()) {
    require(false, "FUV has " + std::to_string(mesh.FUV.rows()) + " rows, F has " + idx(nf));
  }
  const bool uv = mesh.has_uv();
  if (uv) {
    const int nuv = static_cast<int>(mesh.UV.rows());
    for (int t = 0; t < nuv; ++t) require(mesh.UV.row(t).allFinite(), "UV " + idx(t) + " is not finite");
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        require(mesh.FUV(f, k) >= 0 && mesh.FUV(f, k) < nuv,
                "FUV(" + idx(f) + ", " + idx(k) + ") = " + idx(mesh.FUV(f, k)) + " outside 0.." + idx(nuv - 1));
      }
    }
    num_uv_ = nuv;
  }
  if (fields.vertex_scalar.size() > 0) {
    require(fields.vertex_scalar.size() == nv, "vertex_scalar has " + std::to_string(fields.vertex_scalar.size()) +
                                                   " values for " + idx(nv) + " vertices");
    vertex_scalar_ = fields.vertex_scalar;
  }
  if (fields.face_scalar.size() > 0) {
    require(fields.face_scalar.size() == nf,
            "face_scalar has " + std::to_string(fields.face_scalar.size()) + " values for " + idx(nf) + " faces");
    face_scalar_ = fields.face_scalar;
  }
  Eigen::VectorXi piece;
  if (fields.piece.size() > 0) {
    require(fields.piece.size() == nf,
            "piece has " + std::to_string(fields.piece.size()) + " values for " + idx(nf) + " faces");
    require(fields.piece.minCoeff() >= 0, "negative piece id");
    piece = fields.piece;
  } else if (uv) {
    piece = uv_charts(mesh).chart;
  } else {
    piece = Eigen::VectorXi::Zero(nf);
  }
  num_pieces_ = piece.maxCoeff() + 1;
  if (fields.vertex_normal.rows() > 0) {
    require(fields.vertex_normal.rows() == nv,
            "vertex_normal has " + std::to_string(fields.vertex_normal.rows()) + " rows for " + idx(nv) + " vertices");
    for (int v = 0; v < nv; ++v)
      require(fields.vertex_normal.row(v).allFinite(), "vertex_normal " + idx(v) + " is not finite");
  }
  vertex_weights_ = field_weights(mesh, FieldLocation::vertex);
  face_weights_ = field_weights(mesh, FieldLocation::face);

  // Adjacency: vertex -> corners and UV index -> corners.
  auto corners_of = [nf](const MatrixX3i& index, int n, std::vector<int>& start, std::vector<int>& corners) {
    start.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) ++start[index(f, k) + 1];
    for (int i = 0; i < n; ++i) start[i + 1] += start[i];
    corners.resize(static_cast<std::size_t>(3) * nf);
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) corners[fill[index(f, k)]++] = 3 * f + k;
  };
  corners_of(F, nv, vc_start_, vc_corners_);
  if (uv) corners_of(mesh.FUV, num_uv_, uvc_start_, uvc_corners_);
  if (uv) uv_boundary_ = unfurl::uv_outline(mesh);

  // Per-corner attribute arrays.
  const std::size_t nc = static_cast<std::size_t>(3) * nf;
  std::vector<float> positions(3 * nc), normals(3 * nc), face_scalars(nc, 0.0f);
  uvs_.assign(2 * nc, 0.0f);  // UV = 0 at every corner of a mesh without UVs
  vertex_scalars_.assign(nc, 0.0f);
  std::vector<int> pieces(nc);
  const MatrixX3d N = fields.vertex_normal.rows() > 0 ? fields.vertex_normal : area_weighted_normals(mesh);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = static_cast<std::size_t>(3) * f + k;
      const int v = F(f, k);
      for (int d = 0; d < 3; ++d) {
        positions[3 * c + d] = static_cast<float>(V(v, d));
        normals[3 * c + d] = static_cast<float>(N(v, d));
      }
      if (uv) {
        uvs_[2 * c] = static_cast<float>(mesh.UV(mesh.FUV(f, k), 0));
        uvs_[2 * c + 1] = static_cast<float>(mesh.UV(mesh.FUV(f, k), 1));
      }
      if (has_vertex_scalar()) vertex_scalars_[c] = static_cast<float>(vertex_scalar_[v]);
      if (has_face_scalar()) face_scalars[c] = static_cast<float>(face_scalar_[f]);
      pieces[c] = piece[f];
    }
  }

  vao_ = GlVertexArray::create();
  for (GlBuffer& b : vbo_) b = GlBuffer::create();
  glBindVertexArray(vao_.get());
  auto upload_float = [&](Attribute a, const std::vector<float>& data, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[a].get());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
    bytes_uploaded_ += data.size() * sizeof(float);
    glEnableVertexAttribArray(a);
    glVertexAttribPointer(a, components, GL_FLOAT, GL_FALSE, components * static_cast<GLsizei>(sizeof(float)), nullptr);
  };
  upload_float(kPosition, positions, 3);
  upload_float(kNormal, normals, 3);
  upload_float(kUv, uvs_, 2);
  upload_float(kVertexScalar, vertex_scalars_, 1);
  upload_float(kFaceScalar, face_scalars, 1);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kPiece].get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pieces.size() * sizeof(int)), pieces.data(), GL_STATIC_DRAW);
  bytes_uploaded_ += pieces.size() * sizeof(int);
  glEnableVertexAttribArray(kPiece);
  glVertexAttribIPointer(kPiece, 1, GL_INT, sizeof(int), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl_error("MeshBuffers");

  bounds_.setEmpty();
  for (Eigen::Index v = 0; v < V.rows(); ++v) bounds_.extend(Eigen::Vector3d(V.row(v).transpose()));
  set_uv_bounds_and_outline(uv ? mesh.UV : MatrixX2d(0, 2));
}

void MeshBuffers::set_uv_bounds_and_outline(const MatrixX2d& UV) {
  uv_bounds_.setEmpty();
  if (!has_uv()) uv_bounds_.extend(Eigen::Vector2d::Zero());
  for (Eigen::Index t = 0; t < UV.rows(); ++t) uv_bounds_.extend(Eigen::Vector2d(UV.row(t).transpose()));
  std::vector<Segment3> segments;
  segments.reserve(static_cast<std::size_t>(uv_boundary_.rows()));
  for (Eigen::Index e = 0; e < uv_boundary_.rows(); ++e) {
    const int a = uv_boundary_(e, 0), b = uv_boundary_(e, 1);
    segments.push_back({Eigen::Vector3d(UV(a, 0), UV(a, 1), 0.0), Eigen::Vector3d(UV(b, 0), UV(b, 1), 0.0)});
  }
  uv_outline_.emplace(segments);
}

void MeshBuffers::upload_span(Attribute a, const float* data, int components, int first_corner, int last_corner) {
  if (last_corner < first_corner) return;
  const std::size_t offset = static_cast<std::size_t>(first_corner) * components;
  const std::size_t count = static_cast<std::size_t>(last_corner - first_corner + 1) * components;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[a].get());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset * sizeof(float)),
                  static_cast<GLsizeiptr>(count * sizeof(float)), data);
  bytes_uploaded_ += count * sizeof(float);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::update_uv(const MatrixX2d& UV, int first_uv, int count) {
  require(has_uv(), "update_uv: the mesh has no UVs");
  require(UV.rows() == num_uv_, "update_uv: " + std::to_string(UV.rows()) + " UV rows for " + idx(num_uv_));
  if (count < 0) count = num_uv_ - first_uv;
  require_range("update_uv: UV", first_uv, count, num_uv_);
  const int last_uv = first_uv + count;
  for (int t = first_uv; t < last_uv; ++t) require(UV.row(t).allFinite(), "update_uv: UV " + idx(t) + " is not finite");
  if (count == 0) return;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (int t = first_uv; t < last_uv; ++t) {
    for (int i = uvc_start_[t]; i < uvc_start_[t + 1]; ++i) {
      const int c = uvc_corners_[i];
      uvs_[2 * c] = static_cast<float>(UV(t, 0));
      uvs_[2 * c + 1] = static_cast<float>(UV(t, 1));
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }
  if (hi >= lo) upload_span(kUv, uvs_.data() + 2 * static_cast<std::size_t>(lo), 2, lo, hi);
  set_uv_bounds_and_outline(UV);
  check_gl_error("MeshBuffers::update_uv");
}

void MeshBuffers::update_vertex_scalar(int first_vertex, const Eigen::VectorXd& values) {
  require_range("update_vertex_scalar: vertex", first_vertex, values.size(), num_vertices_);
  if (!has_vertex_scalar()) vertex_scalar_ = Eigen::VectorXd::Zero(num_vertices_);
  if (values.size() == 0) return;
  vertex_scalar_.segment(first_vertex, values.size()) = values;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  const int last_vertex = first_vertex + static_cast<int>(values.size());
  for (int v = first_vertex; v < last_vertex; ++v) {
    for (int i = vc_start_[v]; i < vc_start_[v + 1]; ++i) {
      const int c = vc_corners_[i];
      vertex_scalars_[c] = static_cast<float>(vertex_scalar_[v]);
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }
  if (hi >= lo) upload_span(kVertexScalar, vertex_scalars_.data() + lo, 1, lo, hi);
  check_gl_error("MeshBuffers::update_vertex_scalar");
}

void MeshBuffers::update_face_scalar(int first_face, const Eigen::VectorXd& values) {
  require_range("update_face_scalar: face", first_face, values.size(), num_faces_);
  if (!has_face_scalar()) face_scalar_ = Eigen::VectorXd::Zero(num_faces_);
  if (values.size() == 0) return;
  face_scalar_.segment(first_face, values.size()) = values;
  const int last_face = first_face + static_cast<int>(values.size());
  std::vector<float> corners(static_cast<std::size_t>(3) * (last_face - first_face));
  for (int f = first_face; f < last_face; ++f)
    for (int k = 0; k < 3; ++k)
      corners[static_cast<std::size_t>(3) * (f - first_face) + k] = static_cast<float>(face_scalar_[f]);
  upload_span(kFaceScalar, corners.data(), 1, 3 * first_face, 3 * last_face - 1);
  check_gl_error("MeshBuffers::update_face_scalar");
}

std::optional<ScalarRange> MeshBuffers::vertex_scalar_range() const { return finite_range(vertex_scalar_); }

std::optional<ScalarRange> MeshBuffers::face_scalar_range() const { return finite_range(face_scalar_); }

void MeshBuffers::draw() const {
  glBindVertexArray(vao_.get());
  glDrawArrays(GL_TRIANGLES, 0, num_gl_vertices());
  glBindVertexArray(0);
}

}  // namespace unfurl::render
