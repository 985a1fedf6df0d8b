#include "core/flatten/mesh/mesh_relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/energy/local_global.h"

namespace unfurl {

namespace {

// Local rows of the piece's vertices and the edges of its faces per local vertex.
struct PieceAdjacency {
  std::unordered_map<int, int> local;
  std::vector<std::vector<int>> nbr;
};

PieceAdjacency piece_adjacency(const MeshGraph& g, const MeshPiece& piece) {
  PieceAdjacency a;
  for (size_t i = 0; i < piece.vertices.size(); ++i) a.local[piece.vertices[i]] = static_cast<int>(i);
  a.nbr.resize(piece.vertices.size());
  for (int f : piece.faces)
    for (int k = 0; k < 3; ++k) {
      const int u = a.local.at(g.mesh->F(f, k)), w = a.local.at(g.mesh->F(f, (k + 1) % 3));
      a.nbr[static_cast<size_t>(u)].push_back(w);
      a.nbr[static_cast<size_t>(w)].push_back(u);
    }
  for (auto& l : a.nbr) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  return a;
}

LocalGlobalTerms mesh_terms(const MeshGraph& g, const MeshPiece& piece, const PieceAdjacency& adj) {
  LocalGlobalTerms s;
  const TriMesh& m = *g.mesh;
  const double tol = 1e-12 * g.mean_edge;
  s.group_start.assign(piece.vertices.size() + 1, 0);
  for (size_t i = 0; i < piece.vertices.size(); ++i) {
    const int vi = piece.vertices[i];
    const Eigen::Vector3d Mi = m.V.row(vi).transpose(), n = g.N.row(vi).transpose();
    Eigen::Vector3d t1 = Eigen::Vector3d::Zero();
    for (int k : adj.nbr[i]) {
      const Eigen::Vector3d d = m.V.row(piece.vertices[static_cast<size_t>(k)]).transpose() - Mi;
      const Eigen::Vector3d t = d - d.dot(n) * n;
      if (t.norm() > tol) {
        t1 = t.normalized();
        break;
      }
    }
    if (t1.isZero()) t1 = n.unitOrthogonal();
    const Eigen::Vector3d t2 = n.cross(t1);
    for (int k : adj.nbr[i]) {
      const Eigen::Vector3d d = m.V.row(piece.vertices[static_cast<size_t>(k)]).transpose() - Mi;
      const double chord = d.norm();
      const Eigen::Vector3d t = d - d.dot(n) * n;
      const double lt = t.norm();
      Eigen::Vector2d e = Eigen::Vector2d::Zero();
      if (chord > tol) {
        if (!(lt > tol)) continue;
        e = (chord / lt) * Eigen::Vector2d(t.dot(t1), t.dot(t2));
      }
      s.a.push_back(k);
      s.b.push_back(static_cast<int>(i));
      s.e.push_back(e);
      const double l = chord > tol ? chord : g.mean_edge;
      s.w.push_back(1.0 / (l * l));
    }
    s.group_start[i + 1] = s.num_terms();
  }
  return s;
}

}  // namespace

double mesh_relax_energy(const MeshGraph& g, const MeshPiece& piece) {
  return local_global_energy(mesh_terms(g, piece, piece_adjacency(g, piece)), piece.P);
}

MeshPiece relax_mesh_piece(const MeshGraph& g, const MeshPiece& piece, const RelaxOptions& opts) {
  if (opts.relaxation == RelaxOptions::Relaxation::Centroid)
    throw InvalidInput(error_message("--relaxation centroid",
                                     "the centroid rule (Bennis 4.2) is a grid stencil with no mesh form; on a mesh "
                                     "relax uses --relaxation energy"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("energy_tolerance", "must be >= 0"));
  if (opts.max_iterations < 0) throw InvalidInput(error_message("max_iterations", "must be >= 0"));
  MeshPiece out = piece;
  out.iterations = 0;
  out.converged = true;
  const int n = static_cast<int>(piece.vertices.size());
  if (opts.max_iterations == 0 || n < 3 || piece.faces.empty()) return out;
  const PieceAdjacency adj = piece_adjacency(g, piece);
  LocalGlobalTerms terms = mesh_terms(g, piece, adj);
  const double floor = static_cast<double>(terms.num_terms()) * 1e-18;
  std::vector<bool> free(static_cast<size_t>(n), true);
  int pin = 0;
  const int mid = piece.curve[piece.curve.size() / 2];
  if (auto it = adj.local.find(mid); it != adj.local.end()) pin = it->second;
  free[static_cast<size_t>(pin)] = false;
  const LocalGlobalSolver solver(std::move(terms), n, free);
  if (!solver.factored()) {
    out.converged = false;
    out.notes.push_back("energy relaxation: the Laplacian could not be factored (piece not connected)");
    return out;
  }
  LocalGlobalOptions lg;
  lg.max_iterations = opts.max_iterations;
  lg.energy_tolerance = opts.energy_tolerance;
  lg.energy_floor = floor;
  lg.before_iterate = [&](int) { check_cancel(opts.progress, "relax energy"); };
  const LocalGlobalResult lr = solver.solve(piece.P, lg);
  if (lr.stop == LocalGlobalResult::Stop::NonFinite || lr.stop == LocalGlobalResult::Stop::SolveFailed) {
    out.converged = false;
    out.diverged = true;
    out.notes.push_back("energy relaxation: non-finite at iteration " + std::to_string(lr.iterations + 1) +
                        "; the development is kept");
    return out;
  }
  // Keep the relaxed points only if the piece stays flip-free and free of self-overlap.
  TriMesh cm;
  cm.V.resize(n, 3);
  for (int i = 0; i < n; ++i) cm.V.row(i) = g.mesh->V.row(piece.vertices[static_cast<size_t>(i)]);
  cm.F.resize(static_cast<Eigen::Index>(piece.faces.size()), 3);
  for (size_t k = 0; k < piece.faces.size(); ++k)
    for (int j = 0; j < 3; ++j) cm.F(static_cast<Eigen::Index>(k), j) = adj.local.at(g.mesh->F(piece.faces[k], j));
  cm.UV = lr.U;
  cm.FUV = cm.F;
  const Flattening check = single_chart_flattening("relax", cm, true);
  long long bad = 0;
  for (const Problem& p : check_flattening(check))
    if (p.kind == Problem::Kind::Flipped || p.kind == Problem::Kind::Degenerate ||
        p.kind == Problem::Kind::SelfOverlap || p.kind == Problem::Kind::NonFinite)
      bad += std::max(1LL, p.count);
  if (bad > 0) {
    out.notes.push_back("energy relaxation folded the piece (" + std::to_string(bad) +
                        " flipped, degenerate or overlapping); the development is kept");
    out.iterations = lr.iterations;
    return out;
  }
  out.P = lr.U;
  out.iterations = lr.iterations;
  out.converged = lr.converged();
  if (lr.stop == LocalGlobalResult::Stop::MaxIterations)
    out.notes.push_back("energy relaxation: max iterations reached (" + std::to_string(lr.iterations) + ")");
  return out;
}

}  // namespace unfurl
