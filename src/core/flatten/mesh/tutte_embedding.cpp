#include "core/flatten/mesh/tutte_embedding.h"

#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/mesh/topology.h"

namespace unfurl {

namespace {

const char* const kWhere = "tutte_embedding";

[[noreturn]] void refuse(const std::string& reason) { throw InvalidInput(error_message(kWhere, reason)); }

// The disc's one boundary loop, after checking that it is one edge-manifold topological disc.
std::vector<int> disc_boundary(const TriMesh& m) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  if (nf == 0) refuse("the mesh has no face");
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = m.F(f, k);
      if (v < 0 || v >= nv) refuse("face " + std::to_string(f) + " has vertex " + std::to_string(v) + " outside 0.." +
                                   std::to_string(nv - 1));
      if (v == m.F(f, (k + 1) % 3)) refuse("face " + std::to_string(f) + " repeats vertex " + std::to_string(v));
      if (!m.V.row(v).allFinite()) refuse("vertex " + std::to_string(v) + " is not finite");
    }
  }
  const EdgeTopology topo = edge_topology(m);
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (topo.valence(e) > 2) {
      refuse("edge " + std::to_string(topo.E(e, 0)) + "-" + std::to_string(topo.E(e, 1)) + " is on " +
             std::to_string(topo.valence(e)) + " faces (not a manifold)");
    }
  }
  const int pieces = connected_components(m, topo).count;
  if (pieces != 1) refuse("the mesh has " + std::to_string(pieces) + " components, not one disc");
  const std::vector<std::vector<int>> loops = boundary_loops(m, topo);
  if (loops.empty()) refuse("the mesh is closed (no boundary): cut it into a disc first");
  if (loops.size() != 1) {
    refuse("the mesh has " + std::to_string(loops.size()) +
           " boundary loops (holes or a pinched vertex), not a topological disc: cut it first");
  }
  std::vector<bool> used(static_cast<size_t>(nv), false);
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(m.F(f, k))] = true;
  const long long chi = std::count(used.begin(), used.end(), true) - topo.num_edges() + nf;
  if (chi != 1) {
    refuse("Euler characteristic " + std::to_string(chi) + ", not 1: the mesh is not a topological disc, cut it first");
  }
  const std::vector<int>& loop = loops.front();
  if (loop.size() < 3) refuse("the boundary loop has " + std::to_string(loop.size()) + " vertices");
  return loop;
}

// Directed weights w_ij summed over the faces (mean value: Floater 2003, eq. 5.1), as triplets of the
// Laplacian rows L(i, i) = sum_j w_ij, L(i, j) = -w_ij.
std::vector<Eigen::Triplet<double>> laplacian_triplets(const TriMesh& m, TutteWeights weights) {
  const int nf = m.num_faces();
  double mean_len = 0;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) mean_len += (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm();
  mean_len /= 3.0 * nf;
  const double fallback = mean_len > 0 ? 0.5 / mean_len : 0.5;
  const std::vector<bool> keep = faces_with_area(triangle_areas(m));
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<size_t>(12 * nf));
  auto add = [&](int i, int j, double w) {
    t.emplace_back(i, i, w);
    t.emplace_back(i, j, -w);
  };
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int i = m.F(f, k), j = m.F(f, (k + 1) % 3), l = m.F(f, (k + 2) % 3);
      if (weights == TutteWeights::uniform) {
        add(i, j, 0.5);  // each interior edge has two faces: w_ij = 1
        add(j, i, 0.5);
        continue;
      }
      // Corner i: tan(alpha_i / 2) / |x_i - x_j| toward j and / |x_i - x_l| toward l.
      const Eigen::Vector3d p = m.V.row(j) - m.V.row(i), q = m.V.row(l) - m.V.row(i);
      const double np = p.norm(), nq = q.norm();
      const double half_tan = p.cross(q).norm() / (np * nq + p.dot(q));
      const double wj = half_tan / np, wl = half_tan / nq;
      const bool ok = keep[static_cast<size_t>(f)] && std::isfinite(wj) && std::isfinite(wl) && wj > 0 && wl > 0;
      add(i, j, ok ? wj : fallback);
      add(i, l, ok ? wl : fallback);
    }
  }
  return t;
}

MatrixX2d solve_interior(const TriMesh& m, const std::vector<int>& loop, const MatrixX2d& boundary_uv,
                         TutteWeights weights) {
  const int nv = m.num_vertices();
  std::vector<int> var(static_cast<size_t>(nv), -1);
  std::vector<bool> used(static_cast<size_t>(nv), false), on_loop(static_cast<size_t>(nv), false);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(m.F(f, k))] = true;
  MatrixX2d uv = MatrixX2d::Zero(nv, 2);
  for (size_t b = 0; b < loop.size(); ++b) {
    on_loop[static_cast<size_t>(loop[b])] = true;
    uv.row(loop[b]) = boundary_uv.row(static_cast<Eigen::Index>(b));
  }
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (used[static_cast<size_t>(v)] && !on_loop[static_cast<size_t>(v)]) var[static_cast<size_t>(v)] = n++;
  if (n == 0) return uv;
  std::vector<Eigen::Triplet<double>> inner;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
  for (const Eigen::Triplet<double>& e : laplacian_triplets(m, weights)) {
    const int r = var[static_cast<size_t>(e.row())];
    if (r < 0) continue;
    const int c = var[static_cast<size_t>(e.col())];
    if (c >= 0) {
      inner.emplace_back(r, c, e.value());
    } else {
      rhs.row(r) -= e.value() * uv.row(e.col());
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(inner.begin(), inner.end());
  Eigen::MatrixXd x;
  if (weights == TutteWeights::uniform) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) throw SolverError(error_message(kWhere, "the system could not be factored"));
    x = solver.solve(rhs);
  } else {
    A.makeCompressed();
    Eigen::SparseLU<Eigen::SparseMatrix<double>> solver(A);
    if (solver.info() != Eigen::Success) throw SolverError(error_message(kWhere, "the system could not be factored"));
    x = solver.solve(rhs);
  }
  if (!x.allFinite()) throw SolverError(error_message(kWhere, "the system could not be solved"));
  for (int v = 0; v < nv; ++v) {
    const int i = var[static_cast<size_t>(v)];
    if (i >= 0) uv.row(v) << x(i, 0), x(i, 1);
  }
  return uv;
}

}  // namespace

MatrixX2d tutte_embedding(const TriMesh& disc, const TutteOptions& opts) {
  if (!(opts.radius >= 0) || !std::isfinite(opts.radius)) refuse("radius " + std::to_string(opts.radius) + " is not >= 0");
  const std::vector<int> loop = disc_boundary(disc);
  double radius = opts.radius;
  if (radius == 0) {
    double area = 0;
    for (double a : triangle_areas(disc)) area += a;
    radius = area > 0 ? std::sqrt(area / std::numbers::pi) : 1.0;
  }
  const size_t nb = loop.size();
  std::vector<double> arc(nb + 1, 0.0);
  for (size_t b = 0; b < nb; ++b)
    arc[b + 1] = arc[b] + (disc.V.row(loop[(b + 1) % nb]) - disc.V.row(loop[b])).norm();
  MatrixX2d boundary_uv(static_cast<Eigen::Index>(nb), 2);
  for (size_t b = 0; b < nb; ++b) {
    // Arc length, or equal spacing when the boundary has no length.
    const double s = arc[nb] > 0 ? arc[b] / arc[nb] : static_cast<double>(b) / static_cast<double>(nb);
    const double a = 2 * std::numbers::pi * s;
    boundary_uv.row(static_cast<Eigen::Index>(b)) << radius * std::cos(a), radius * std::sin(a);
  }
  return solve_interior(disc, loop, boundary_uv, opts.weights);
}

MatrixX2d tutte_embedding(const TriMesh& disc, const std::vector<int>& loop, const MatrixX2d& boundary_uv,
                          TutteWeights weights) {
  const std::vector<int> mine = disc_boundary(disc);
  const size_t nb = mine.size();
  if (loop.size() != nb || boundary_uv.rows() != static_cast<Eigen::Index>(nb)) {
    refuse("the boundary loop has " + std::to_string(nb) + " vertices, given " + std::to_string(loop.size()) +
           " vertices and " + std::to_string(boundary_uv.rows()) + " places");
  }
  const auto start = std::find(mine.begin(), mine.end(), loop.front());
  const size_t s = static_cast<size_t>(start - mine.begin());
  for (size_t b = 0; b < nb; ++b) {
    if (start == mine.end() || mine[(s + b) % nb] != loop[b])
      refuse("the given loop is not the disc's boundary loop in its order (surface to the left)");
  }
  if (!boundary_uv.allFinite()) refuse("a boundary place is not finite");
  // Convex and counter-clockwise: every turn is left (or straight) and they add up to one turn.
  double scale = 0, turning = 0;
  for (size_t b = 0; b < nb; ++b)
    scale = std::max(scale, (boundary_uv.row(static_cast<Eigen::Index>(b)) - boundary_uv.row(0)).norm());
  for (size_t b = 0; b < nb; ++b) {
    const Eigen::Vector2d p = boundary_uv.row(static_cast<Eigen::Index>(b));
    const Eigen::Vector2d q = boundary_uv.row(static_cast<Eigen::Index>((b + 1) % nb));
    const Eigen::Vector2d r = boundary_uv.row(static_cast<Eigen::Index>((b + 2) % nb));
    const Eigen::Vector2d e = q - p, g = r - q;
    const double cross = e.x() * g.y() - e.y() * g.x();
    if (e.norm() <= 1e-14 * scale) refuse("boundary places " + std::to_string(b) + " and " + std::to_string((b + 1) % nb) + " coincide");
    if (cross < -1e-12 * scale * scale) refuse("the boundary polygon turns right at place " + std::to_string((b + 1) % nb) + ": not convex and counter-clockwise");
    turning += std::atan2(cross, e.dot(g));
  }
  if (std::abs(turning - 2 * std::numbers::pi) > 1e-6) refuse("the boundary polygon winds more than once: not convex");
  return solve_interior(disc, loop, boundary_uv, weights);
}

}  // namespace unfurl
