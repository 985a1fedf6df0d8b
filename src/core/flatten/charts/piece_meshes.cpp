#include "core/flatten/charts/piece_meshes.h"

#include <algorithm>
#include <string>

#include "core/error.h"

namespace unfurl {

std::vector<PieceMesh> split_pieces(const Flattening& flat) {
  const TriMesh m = assembled_mesh(flat);
  const int nf = m.num_faces(), nv = m.num_vertices();
  const int np = flat.num_pieces;
  const bool uv = m.has_uv();
  const int nuv = static_cast<int>(m.UV.rows());
  if (flat.piece.size() != nf) {
    throw InvalidInput(error_message("split_pieces", "piece has " + std::to_string(flat.piece.size()) + " ids for " +
                                                         std::to_string(nf) + " faces"));
  }
  std::vector<PieceMesh> out(static_cast<size_t>(std::max(np, 0)));
  for (int k = 0; k < np; ++k) out[static_cast<size_t>(k)].piece = k;
  for (int f = 0; f < nf; ++f) {
    const int k = flat.piece[f];
    if (k < 0 || k >= np) {
      throw InvalidInput(error_message("split_pieces", "face " + std::to_string(f) + " has piece id " +
                                                           std::to_string(k) + " outside 0.." +
                                                           std::to_string(np - 1)));
    }
    for (int c = 0; c < 3; ++c) {
      if (m.F(f, c) < 0 || m.F(f, c) >= nv || (uv && (m.FUV(f, c) < 0 || m.FUV(f, c) >= nuv))) {
        throw InvalidInput(
            error_message("split_pieces", "face " + std::to_string(f) + " has an index outside the mesh"));
      }
    }
    out[static_cast<size_t>(k)].faces.push_back(f);
  }
  // Local numbers in ascending global order: each piece's rows sorted, then numbered through one
  // shared map; a piece writes the entries of all its rows before it reads any, so the map needs no
  // reset and the cost is that of the piece, not of the whole mesh.
  std::vector<int> v_local(static_cast<size_t>(nv), -1), uv_local(static_cast<size_t>(nuv), -1);
  for (PieceMesh& p : out) {
    for (int f : p.faces) {
      for (int c = 0; c < 3; ++c) {
        p.vertices.push_back(m.F(f, c));
        if (uv) p.uvs.push_back(m.FUV(f, c));
      }
    }
    for (std::vector<int>* rows : {&p.vertices, &p.uvs}) {
      std::sort(rows->begin(), rows->end());
      rows->erase(std::unique(rows->begin(), rows->end()), rows->end());
    }
    for (size_t i = 0; i < p.vertices.size(); ++i) v_local[static_cast<size_t>(p.vertices[i])] = static_cast<int>(i);
    for (size_t i = 0; i < p.uvs.size(); ++i) uv_local[static_cast<size_t>(p.uvs[i])] = static_cast<int>(i);
    const int pf = static_cast<int>(p.faces.size());
    p.mesh.V.resize(static_cast<Eigen::Index>(p.vertices.size()), 3);
    for (size_t i = 0; i < p.vertices.size(); ++i) p.mesh.V.row(static_cast<Eigen::Index>(i)) = m.V.row(p.vertices[i]);
    p.mesh.F.resize(pf, 3);
    if (uv) {
      p.mesh.UV.resize(static_cast<Eigen::Index>(p.uvs.size()), 2);
      for (size_t i = 0; i < p.uvs.size(); ++i) p.mesh.UV.row(static_cast<Eigen::Index>(i)) = m.UV.row(p.uvs[i]);
      p.mesh.FUV.resize(pf, 3);
    }
    for (int lf = 0; lf < pf; ++lf) {
      const int f = p.faces[static_cast<size_t>(lf)];
      for (int c = 0; c < 3; ++c) {
        p.mesh.F(lf, c) = v_local[static_cast<size_t>(m.F(f, c))];
        if (uv) p.mesh.FUV(lf, c) = uv_local[static_cast<size_t>(m.FUV(f, c))];
      }
    }
  }
  return out;
}

bool same_triangles(const PieceMesh& a, const PieceMesh& b) {
  return a.vertices == b.vertices && a.mesh.F.rows() == b.mesh.F.rows() && a.mesh.F == b.mesh.F &&
         a.mesh.FUV.rows() == b.mesh.FUV.rows() && a.mesh.FUV == b.mesh.FUV && a.mesh.V == b.mesh.V &&
         a.mesh.UV.rows() == b.mesh.UV.rows();
}

bool translated_copy(const PieceMesh& a, const PieceMesh& b, double tol, Eigen::Vector2d& t) {
  if (!same_triangles(a, b)) return false;
  if (a.mesh.UV.rows() == 0) {
    t.setZero();
    return true;
  }
  const Eigen::Vector2d shift = (b.mesh.UV.row(0) - a.mesh.UV.row(0)).transpose();
  for (Eigen::Index r = 0; r < a.mesh.UV.rows(); ++r) {
    const Eigen::Vector2d d = (b.mesh.UV.row(r) - a.mesh.UV.row(r)).transpose() - shift;
    if (!(d.cwiseAbs().maxCoeff() <= tol)) return false;
  }
  t = shift;
  return true;
}

}  // namespace unfurl
