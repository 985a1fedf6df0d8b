#include "render/mesh_buffers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <span>
#include <string>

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
    : mesh_{mesh.V, mesh.F, MatrixX2d(0, 2), MatrixX3i(0, 3)} {
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  require(nv > 0 && nf > 0, "empty mesh (" + idx(nv) + " vertices, " + idx(nf) + " faces)");
  const MatrixX3d& V = mesh_.V;
  const MatrixX3i& F = mesh_.F;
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
  if (mesh.has_uv()) {
    mesh_.UV = mesh.UV;
    mesh_.FUV = mesh.FUV;
    const int nuv = static_cast<int>(mesh_.UV.rows());
    for (int t = 0; t < nuv; ++t) require(mesh_.UV.row(t).allFinite(), "UV " + idx(t) + " is not finite");
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        require(mesh_.FUV(f, k) >= 0 && mesh_.FUV(f, k) < nuv,
                "FUV(" + idx(f) + ", " + idx(k) + ") = " + idx(mesh_.FUV(f, k)) + " outside 0.." + idx(nuv - 1));
      }
    }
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
  } else if (has_uv()) {
    piece = uv_charts(mesh_).chart;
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

  // Adjacency: vertex -> faces and UV index -> corners.
  vf_start_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++vf_start_[F(f, k) + 1];
  for (int v = 0; v < nv; ++v) vf_start_[v + 1] += vf_start_[v];
  vf_faces_.resize(static_cast<std::size_t>(3) * nf);
  {
    std::vector<int> fill(vf_start_.begin(), vf_start_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) vf_faces_[fill[F(f, k)]++] = f;
  }
  if (has_uv()) {
    const int nuv = static_cast<int>(mesh_.UV.rows());
    uvc_start_.assign(static_cast<std::size_t>(nuv) + 1, 0);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) ++uvc_start_[mesh_.FUV(f, k) + 1];
    for (int t = 0; t < nuv; ++t) uvc_start_[t + 1] += uvc_start_[t];
    uvc_corners_.resize(static_cast<std::size_t>(3) * nf);
    std::vector<int> fill(uvc_start_.begin(), uvc_start_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) uvc_corners_[fill[mesh_.FUV(f, k)]++] = 3 * f + k;
  }
  uv_boundary_ = unfurl::uv_outline(mesh_);

  // Per-corner attribute arrays.
  const std::size_t nc = static_cast<std::size_t>(3) * nf;
  positions_.resize(3 * nc);
  normals_.resize(3 * nc);
  uvs_.assign(2 * nc, 0.0f);  // UV = 0 at every corner of a mesh without UVs
  vertex_scalars_.assign(nc, 0.0f);
  face_scalars_.assign(nc, 0.0f);
  std::vector<int> pieces(nc);
  const MatrixX3d normals = fields.vertex_normal.rows() > 0 ? fields.vertex_normal : area_weighted_normals(mesh_);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = static_cast<std::size_t>(3) * f + k;
      const int v = F(f, k);
      for (int d = 0; d < 3; ++d) {
        positions_[3 * c + d] = static_cast<float>(V(v, d));
        normals_[3 * c + d] = static_cast<float>(normals(v, d));
      }
      if (has_uv()) {
        uvs_[2 * c] = static_cast<float>(mesh_.UV(mesh_.FUV(f, k), 0));
        uvs_[2 * c + 1] = static_cast<float>(mesh_.UV(mesh_.FUV(f, k), 1));
      }
      if (has_vertex_scalar()) vertex_scalars_[c] = static_cast<float>(vertex_scalar_[v]);
      if (has_face_scalar()) face_scalars_[c] = static_cast<float>(face_scalar_[f]);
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
  upload_float(kPosition, positions_, 3);
  upload_float(kNormal, normals_, 3);
  upload_float(kUv, uvs_, 2);
  upload_float(kVertexScalar, vertex_scalars_, 1);
  upload_float(kFaceScalar, face_scalars_, 1);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kPiece].get());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(pieces.size() * sizeof(int)), pieces.data(), GL_STATIC_DRAW);
  bytes_uploaded_ += pieces.size() * sizeof(int);
  glEnableVertexAttribArray(kPiece);
  glVertexAttribIPointer(kPiece, 1, GL_INT, sizeof(int), nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  check_gl_error("MeshBuffers");

  compute_bounds();
  rebuild_uv_outline();
}

void MeshBuffers::compute_bounds() {
  bounds_.setEmpty();
  for (Eigen::Index v = 0; v < mesh_.V.rows(); ++v) bounds_.extend(Eigen::Vector3d(mesh_.V.row(v).transpose()));
  compute_uv_bounds();
}

void MeshBuffers::compute_uv_bounds() {
  uv_bounds_.setEmpty();
  if (!has_uv()) {
    uv_bounds_.extend(Eigen::Vector2d::Zero());
    return;
  }
  for (Eigen::Index t = 0; t < mesh_.UV.rows(); ++t) uv_bounds_.extend(Eigen::Vector2d(mesh_.UV.row(t).transpose()));
}

void MeshBuffers::rebuild_uv_outline() {
  std::vector<Segment3> segments;
  segments.reserve(static_cast<std::size_t>(uv_boundary_.rows()));
  for (Eigen::Index e = 0; e < uv_boundary_.rows(); ++e) {
    const int a = uv_boundary_(e, 0), b = uv_boundary_(e, 1);
    segments.push_back(
        {Eigen::Vector3d(mesh_.UV(a, 0), mesh_.UV(a, 1), 0.0), Eigen::Vector3d(mesh_.UV(b, 0), mesh_.UV(b, 1), 0.0)});
  }
  uv_outline_.emplace(segments);
}

void MeshBuffers::upload_span(Attribute a, const std::vector<float>& mirror, int components, int first_corner,
                              int last_corner) {
  if (last_corner < first_corner) return;
  const std::size_t offset = static_cast<std::size_t>(first_corner) * components;
  const std::size_t count = static_cast<std::size_t>(last_corner - first_corner + 1) * components;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[a].get());
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset * sizeof(float)),
                  static_cast<GLsizeiptr>(count * sizeof(float)), mirror.data() + offset);
  bytes_uploaded_ += count * sizeof(float);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::update_positions(int first_vertex, const MatrixX3d& positions) {
  require_range("update_positions: vertex", first_vertex, positions.rows(), mesh_.V.rows());
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    require(positions.row(i).allFinite(),
            "update_positions: vertex " + idx(first_vertex + static_cast<int>(i)) + " is not finite");
  }
  if (positions.rows() == 0) return;
  const int last_vertex = first_vertex + static_cast<int>(positions.rows());
  mesh_.V.middleRows(first_vertex, positions.rows()) = positions;

  // Normals change at every vertex of a face that touches a moved vertex.
  std::vector<int> touched;
  for (int v = first_vertex; v < last_vertex; ++v) {
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) touched.push_back(mesh_.F(f, k));
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());

  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (int v : touched) {
    const std::span<const int> faces(vf_faces_.data() + vf_start_[v], vf_faces_.data() + vf_start_[v + 1]);
    const Eigen::Vector3d n = vertex_normal(mesh_, v, faces, kShadingNormals);
    const bool moved = v >= first_vertex && v < last_vertex;
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) {
        if (mesh_.F(f, k) != v) continue;
        const int c = 3 * f + k;
        for (int d = 0; d < 3; ++d) {
          normals_[3 * c + d] = static_cast<float>(n[d]);
          if (moved) positions_[3 * c + d] = static_cast<float>(mesh_.V(v, d));
        }
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
    }
  }
  upload_span(kPosition, positions_, 3, lo, hi);
  upload_span(kNormal, normals_, 3, lo, hi);
  compute_bounds();
  check_gl_error("MeshBuffers::update_positions");
}

void MeshBuffers::update_uv(int first_uv, const MatrixX2d& uv) {
  require(has_uv(), "update_uv: the mesh has no UVs");
  require_range("update_uv: UV", first_uv, uv.rows(), mesh_.UV.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i) {
    require(uv.row(i).allFinite(), "update_uv: UV " + idx(first_uv + static_cast<int>(i)) + " is not finite");
  }
  if (uv.rows() == 0) return;
  mesh_.UV.middleRows(first_uv, uv.rows()) = uv;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  const int last_uv = first_uv + static_cast<int>(uv.rows());
  for (int t = first_uv; t < last_uv; ++t) {
    for (int i = uvc_start_[t]; i < uvc_start_[t + 1]; ++i) {
      const int c = uvc_corners_[i];
      uvs_[2 * c] = static_cast<float>(mesh_.UV(t, 0));
      uvs_[2 * c + 1] = static_cast<float>(mesh_.UV(t, 1));
      lo = std::min(lo, c);
      hi = std::max(hi, c);
    }
  }
  upload_span(kUv, uvs_, 2, lo, hi);
  compute_uv_bounds();  // 3D positions did not move
  rebuild_uv_outline();
  check_gl_error("MeshBuffers::update_uv");
}

void MeshBuffers::update_vertex_scalar(int first_vertex, const Eigen::VectorXd& values) {
  require_range("update_vertex_scalar: vertex", first_vertex, values.size(), mesh_.V.rows());
  if (!has_vertex_scalar()) vertex_scalar_ = Eigen::VectorXd::Zero(mesh_.V.rows());
  if (values.size() == 0) return;
  vertex_scalar_.segment(first_vertex, values.size()) = values;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  const int last_vertex = first_vertex + static_cast<int>(values.size());
  for (int v = first_vertex; v < last_vertex; ++v) {
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) {
        if (mesh_.F(f, k) != v) continue;
        const int c = 3 * f + k;
        vertex_scalars_[c] = static_cast<float>(vertex_scalar_[v]);
        lo = std::min(lo, c);
        hi = std::max(hi, c);
      }
    }
  }
  upload_span(kVertexScalar, vertex_scalars_, 1, lo, hi);
  check_gl_error("MeshBuffers::update_vertex_scalar");
}

void MeshBuffers::update_face_scalar(int first_face, const Eigen::VectorXd& values) {
  require_range("update_face_scalar: face", first_face, values.size(), mesh_.F.rows());
  if (!has_face_scalar()) face_scalar_ = Eigen::VectorXd::Zero(mesh_.F.rows());
  if (values.size() == 0) return;
  face_scalar_.segment(first_face, values.size()) = values;
  const int last_face = first_face + static_cast<int>(values.size());
  for (int f = first_face; f < last_face; ++f) {
    for (int k = 0; k < 3; ++k) face_scalars_[3 * f + k] = static_cast<float>(face_scalar_[f]);
  }
  upload_span(kFaceScalar, face_scalars_, 1, 3 * first_face, 3 * last_face - 1);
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
