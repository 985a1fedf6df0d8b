#include "render/mesh_buffers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/gl_context.h"
#include "render/uv_islands.h"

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

MatrixX3d area_weighted_normals(const TriMesh& mesh) {
  const Eigen::Index nv = mesh.V.rows();
  MatrixX3d n = MatrixX3d::Zero(nv, 3);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int ia = mesh.F(f, 0), ib = mesh.F(f, 1), ic = mesh.F(f, 2);
    if (ia < 0 || ib < 0 || ic < 0 || ia >= nv || ib >= nv || ic >= nv) {
      throw InvalidInput(error_message("area_weighted_normals", "face " + std::to_string(f) + " leaves 0.." +
                                                                    std::to_string(nv - 1)));
    }
    const Eigen::Vector3d a = mesh.V.row(ia), b = mesh.V.row(ib), c = mesh.V.row(ic);
    const Eigen::RowVector3d w = (b - a).cross(c - a).transpose();
    n.row(ia) += w;
    n.row(ib) += w;
    n.row(ic) += w;
  }
  for (Eigen::Index v = 0; v < nv; ++v) {
    const double len = n.row(v).norm();
    if (len > 0.0) {
      n.row(v) /= len;
    } else {
      n.row(v) = Eigen::RowVector3d(0.0, 0.0, 1.0);
    }
  }
  return n;
}

MeshBuffers::MeshBuffers(const TriMesh& mesh, const MeshFields& fields)
    : V_(mesh.V), F_(mesh.F), has_uv_(mesh.has_uv()) {
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  require(nv > 0 && nf > 0, "empty mesh (" + idx(nv) + " vertices, " + idx(nf) + " faces)");
  for (int v = 0; v < nv; ++v) require(V_.row(v).allFinite(), "vertex " + idx(v) + " is not finite");
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      require(F_(f, k) >= 0 && F_(f, k) < nv,
              "F(" + idx(f) + ", " + idx(k) + ") = " + idx(F_(f, k)) + " outside 0.." + idx(nv - 1));
    }
  }
  if (mesh.UV.rows() > 0 && !has_uv_) {
    require(false, "FUV has " + std::to_string(mesh.FUV.rows()) + " rows, F has " + idx(nf));
  }
  if (has_uv_) {
    UV_ = mesh.UV;
    FUV_ = mesh.FUV;
    const int nuv = static_cast<int>(UV_.rows());
    for (int t = 0; t < nuv; ++t) require(UV_.row(t).allFinite(), "UV " + idx(t) + " is not finite");
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        require(FUV_(f, k) >= 0 && FUV_(f, k) < nuv,
                "FUV(" + idx(f) + ", " + idx(k) + ") = " + idx(FUV_(f, k)) + " outside 0.." + idx(nuv - 1));
      }
    }
  } else {
    UV_ = MatrixX2d::Zero(1, 2);
    FUV_ = MatrixX3i::Zero(nf, 3);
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
  } else {
    piece = uv_islands(mesh);
  }
  num_pieces_ = piece.maxCoeff() + 1;
  if (fields.vertex_normal.rows() > 0) {
    require(fields.vertex_normal.rows() == nv, "vertex_normal has " + std::to_string(fields.vertex_normal.rows()) +
                                                   " rows for " + idx(nv) + " vertices");
    for (int v = 0; v < nv; ++v)
      require(fields.vertex_normal.row(v).allFinite(), "vertex_normal " + idx(v) + " is not finite");
  }

  // Adjacency: vertex -> faces and UV index -> corners.
  vf_start_.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++vf_start_[F_(f, k) + 1];
  for (int v = 0; v < nv; ++v) vf_start_[v + 1] += vf_start_[v];
  vf_faces_.resize(static_cast<std::size_t>(3) * nf);
  {
    std::vector<int> fill(vf_start_.begin(), vf_start_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) vf_faces_[fill[F_(f, k)]++] = f;
  }
  const int nuv = static_cast<int>(UV_.rows());
  uvc_start_.assign(static_cast<std::size_t>(nuv) + 1, 0);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) ++uvc_start_[FUV_(f, k) + 1];
  for (int t = 0; t < nuv; ++t) uvc_start_[t + 1] += uvc_start_[t];
  uvc_corners_.resize(static_cast<std::size_t>(3) * nf);
  {
    std::vector<int> fill(uvc_start_.begin(), uvc_start_.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k) uvc_corners_[fill[FUV_(f, k)]++] = 3 * f + k;
  }
  if (has_uv_) {
    // An undirected UV edge used by exactly one face is on the outline of the pattern.
    std::map<std::pair<int, int>, int> count;
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = FUV_(f, k), b = FUV_(f, (k + 1) % 3);
        ++count[{std::min(a, b), std::max(a, b)}];
      }
    }
    for (const auto& [edge, n] : count) {
      if (n == 1) uv_boundary_.push_back({edge.first, edge.second});
    }
  }

  // Per-corner attribute arrays.
  const std::size_t nc = static_cast<std::size_t>(3) * nf;
  positions_.resize(3 * nc);
  normals_.resize(3 * nc);
  uvs_.resize(2 * nc);
  vertex_scalars_.assign(nc, 0.0f);
  face_scalars_.assign(nc, 0.0f);
  std::vector<int> pieces(nc);
  const MatrixX3d vertex_normals = fields.vertex_normal.rows() > 0 ? fields.vertex_normal : area_weighted_normals(mesh);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const std::size_t c = static_cast<std::size_t>(3) * f + k;
      const int v = F_(f, k);
      for (int d = 0; d < 3; ++d) {
        positions_[3 * c + d] = static_cast<float>(V_(v, d));
        normals_[3 * c + d] = static_cast<float>(vertex_normals(v, d));
      }
      uvs_[2 * c] = static_cast<float>(UV_(FUV_(f, k), 0));
      uvs_[2 * c + 1] = static_cast<float>(UV_(FUV_(f, k), 1));
      if (has_vertex_scalar()) vertex_scalars_[c] = static_cast<float>(vertex_scalar_[v]);
      if (has_face_scalar()) face_scalars_[c] = static_cast<float>(face_scalar_[f]);
      pieces[c] = piece[f];
    }
  }

  glGenVertexArrays(1, &vao_);
  glGenBuffers(kAttributeCount, vbo_);
  glBindVertexArray(vao_);
  auto upload_float = [&](Attribute a, const std::vector<float>& data, int components) {
    glBindBuffer(GL_ARRAY_BUFFER, vbo_[a]);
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
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[kPiece]);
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

MeshBuffers::MeshBuffers(MeshBuffers&& other) noexcept { *this = std::move(other); }

MeshBuffers& MeshBuffers::operator=(MeshBuffers&& other) noexcept {
  if (this == &other) return *this;
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_[0]) glDeleteBuffers(kAttributeCount, vbo_);
  V_ = std::move(other.V_);
  F_ = std::move(other.F_);
  UV_ = std::move(other.UV_);
  FUV_ = std::move(other.FUV_);
  has_uv_ = other.has_uv_;
  vertex_scalar_ = std::move(other.vertex_scalar_);
  face_scalar_ = std::move(other.face_scalar_);
  num_pieces_ = other.num_pieces_;
  vf_start_ = std::move(other.vf_start_);
  vf_faces_ = std::move(other.vf_faces_);
  uvc_start_ = std::move(other.uvc_start_);
  uvc_corners_ = std::move(other.uvc_corners_);
  uv_boundary_ = std::move(other.uv_boundary_);
  positions_ = std::move(other.positions_);
  normals_ = std::move(other.normals_);
  uvs_ = std::move(other.uvs_);
  vertex_scalars_ = std::move(other.vertex_scalars_);
  face_scalars_ = std::move(other.face_scalars_);
  bytes_uploaded_ = other.bytes_uploaded_;
  bounds_ = other.bounds_;
  uv_bounds_ = other.uv_bounds_;
  uv_outline_ = std::move(other.uv_outline_);
  other.uv_outline_.reset();
  vao_ = std::exchange(other.vao_, 0);
  for (int a = 0; a < kAttributeCount; ++a) vbo_[a] = std::exchange(other.vbo_[a], 0);
  return *this;
}

MeshBuffers::~MeshBuffers() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_[0]) glDeleteBuffers(kAttributeCount, vbo_);
}

Eigen::Vector3d MeshBuffers::vertex_normal(int v) const {
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
    const int f = vf_faces_[i];
    const Eigen::Vector3d a = V_.row(F_(f, 0)), b = V_.row(F_(f, 1)), c = V_.row(F_(f, 2));
    n += (b - a).cross(c - a);  // twice the area times the unit normal
  }
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d(0.0, 0.0, 1.0);
}

void MeshBuffers::compute_bounds() {
  bounds_.setEmpty();
  for (Eigen::Index v = 0; v < V_.rows(); ++v) bounds_.extend(Eigen::Vector3d(V_.row(v).transpose()));
  compute_uv_bounds();
}

void MeshBuffers::compute_uv_bounds() {
  uv_bounds_.setEmpty();
  if (!has_uv_) {
    uv_bounds_.extend(Eigen::Vector2d::Zero());
    return;
  }
  for (Eigen::Index t = 0; t < UV_.rows(); ++t) uv_bounds_.extend(Eigen::Vector2d(UV_.row(t).transpose()));
}

void MeshBuffers::rebuild_uv_outline() {
  std::vector<Segment3> segments;
  segments.reserve(uv_boundary_.size());
  for (const auto& [a, b] : uv_boundary_) {
    segments.push_back({Eigen::Vector3d(UV_(a, 0), UV_(a, 1), 0.0), Eigen::Vector3d(UV_(b, 0), UV_(b, 1), 0.0)});
  }
  uv_outline_.emplace(segments);
}

void MeshBuffers::upload_span(Attribute a, const std::vector<float>& mirror, int components, int first_corner,
                              int last_corner) {
  if (last_corner < first_corner) return;
  const std::size_t offset = static_cast<std::size_t>(first_corner) * components;
  const std::size_t count = static_cast<std::size_t>(last_corner - first_corner + 1) * components;
  glBindBuffer(GL_ARRAY_BUFFER, vbo_[a]);
  glBufferSubData(GL_ARRAY_BUFFER, static_cast<GLintptr>(offset * sizeof(float)),
                  static_cast<GLsizeiptr>(count * sizeof(float)), mirror.data() + offset);
  bytes_uploaded_ += count * sizeof(float);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MeshBuffers::update_positions(int first_vertex, const MatrixX3d& positions) {
  require_range("update_positions: vertex", first_vertex, positions.rows(), V_.rows());
  for (Eigen::Index i = 0; i < positions.rows(); ++i) {
    require(positions.row(i).allFinite(),
            "update_positions: vertex " + idx(first_vertex + static_cast<int>(i)) + " is not finite");
  }
  if (positions.rows() == 0) return;
  const int last_vertex = first_vertex + static_cast<int>(positions.rows());
  V_.middleRows(first_vertex, positions.rows()) = positions;

  // Normals change at every vertex of a face that touches a moved vertex.
  std::vector<int> touched;
  for (int v = first_vertex; v < last_vertex; ++v) {
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) touched.push_back(F_(f, k));
    }
  }
  std::sort(touched.begin(), touched.end());
  touched.erase(std::unique(touched.begin(), touched.end()), touched.end());

  int lo = std::numeric_limits<int>::max(), hi = -1;
  for (int v : touched) {
    const Eigen::Vector3d n = vertex_normal(v);
    const bool moved = v >= first_vertex && v < last_vertex;
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) {
        if (F_(f, k) != v) continue;
        const int c = 3 * f + k;
        for (int d = 0; d < 3; ++d) {
          normals_[3 * c + d] = static_cast<float>(n[d]);
          if (moved) positions_[3 * c + d] = static_cast<float>(V_(v, d));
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
  require(has_uv_, "update_uv: the mesh has no UVs");
  require_range("update_uv: UV", first_uv, uv.rows(), UV_.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i) {
    require(uv.row(i).allFinite(), "update_uv: UV " + idx(first_uv + static_cast<int>(i)) + " is not finite");
  }
  if (uv.rows() == 0) return;
  UV_.middleRows(first_uv, uv.rows()) = uv;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  const int last_uv = first_uv + static_cast<int>(uv.rows());
  for (int t = first_uv; t < last_uv; ++t) {
    for (int i = uvc_start_[t]; i < uvc_start_[t + 1]; ++i) {
      const int c = uvc_corners_[i];
      uvs_[2 * c] = static_cast<float>(UV_(t, 0));
      uvs_[2 * c + 1] = static_cast<float>(UV_(t, 1));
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
  require_range("update_vertex_scalar: vertex", first_vertex, values.size(), V_.rows());
  if (!has_vertex_scalar()) vertex_scalar_ = Eigen::VectorXd::Zero(V_.rows());
  if (values.size() == 0) return;
  vertex_scalar_.segment(first_vertex, values.size()) = values;
  int lo = std::numeric_limits<int>::max(), hi = -1;
  const int last_vertex = first_vertex + static_cast<int>(values.size());
  for (int v = first_vertex; v < last_vertex; ++v) {
    for (int i = vf_start_[v]; i < vf_start_[v + 1]; ++i) {
      const int f = vf_faces_[i];
      for (int k = 0; k < 3; ++k) {
        if (F_(f, k) != v) continue;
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
  require_range("update_face_scalar: face", first_face, values.size(), F_.rows());
  if (!has_face_scalar()) face_scalar_ = Eigen::VectorXd::Zero(F_.rows());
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
  glBindVertexArray(vao_);
  glDrawArrays(GL_TRIANGLES, 0, num_gl_vertices());
  glBindVertexArray(0);
}

}  // namespace unfurl::render
