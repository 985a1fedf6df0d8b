// The LSCM solve as it was before lscm_solver.h (commit f41de88, src/core/flatten/mesh/lscm.cpp):
// the normal equations A^T A x = A^T b of the least-squares form, 2n real unknowns coupled at every
// edge, factored by Eigen's SimplicialLDLT. Kept verbatim as the baseline of bench_mesh_solvers.cpp.
#include "lscm_normal_equations.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/mesh/disjoint_sets.h"

namespace unfurl {

namespace {

using Complex = std::complex<double>;

// The corners of triangle f in its plane as complex numbers (triangle_frame.h).
std::array<Complex, 3> local_frame(const TriMesh& m, int f) {
  const std::array<Eigen::Vector2d, 3> p = triangle_local_frame(m, f);
  return {Complex(p[0].x(), p[0].y()), Complex(p[1].x(), p[1].y()), Complex(p[2].x(), p[2].y())};
}

void check_mesh(const TriMesh& m) {
  const int nv = m.num_vertices(), nf = m.num_faces();
  if (nv == 0 || nf == 0) {
    throw InvalidInput(
        error_message("lscm", "empty mesh (" + std::to_string(nv) + " vertices, " + std::to_string(nf) + " faces)"));
  }
  for (int v = 0; v < nv; ++v) {
    if (!m.V.row(v).allFinite())
      throw InvalidInput(error_message("lscm", "vertex " + std::to_string(v) + " is not finite"));
  }
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (m.F(f, k) < 0 || m.F(f, k) >= nv) {
        throw InvalidInput(error_message("lscm", "face " + std::to_string(f) + " has vertex " +
                                                     std::to_string(m.F(f, k)) + " outside 0.." +
                                                     std::to_string(nv - 1)));
      }
    }
  }
}

}  // namespace

LscmResult lscm_solve_normal_equations(const TriMesh& mesh) {
  check_mesh(mesh);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  int dropped = 0;
  for (bool k : keep) dropped += !k;

  // Components over the triangles of positive area.
  DisjointSets sets(nv);
  std::vector<bool> used(static_cast<size_t>(nv), false);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) used[static_cast<size_t>(mesh.F(f, k))] = true;
    sets.unite(mesh.F(f, 0), mesh.F(f, 1));
    sets.unite(mesh.F(f, 0), mesh.F(f, 2));
  }
  std::vector<int> comp_of_root(static_cast<size_t>(nv), -1), comp(static_cast<size_t>(nv), -1);
  int nc = 0;
  for (int v = 0; v < nv; ++v) {
    if (!used[static_cast<size_t>(v)]) continue;
    int& c = comp_of_root[static_cast<size_t>(sets.find(v))];
    if (c < 0) c = nc++;
    comp[static_cast<size_t>(v)] = c;
  }
  Eigen::VectorXi piece(nf);
  for (int f = 0; f < nf; ++f) {
    int c = -1;
    for (int k = 0; k < 3 && c < 0; ++k) c = comp[static_cast<size_t>(mesh.F(f, k))];
    if (c < 0) {
      throw InvalidInput(error_message(
          "lscm", "face " + std::to_string(f) + " belongs to no triangle of positive area (a degenerate component)"));
    }
    piece[f] = c;
  }

  // Boundary edges (used by one kept triangle) give each component its boundary vertices.
  std::vector<std::array<int, 2>> edges;
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<int>> boundary(static_cast<size_t>(nc));
  // Euler characteristic V - E + F of each component: 1 for a topological disc.
  std::vector<long long> euler(static_cast<size_t>(nc), 0);
  for (int v = 0; v < nv; ++v)
    if (comp[static_cast<size_t>(v)] >= 0) ++euler[static_cast<size_t>(comp[static_cast<size_t>(v)])];
  for (int f = 0; f < nf; ++f)
    if (keep[static_cast<size_t>(f)]) ++euler[static_cast<size_t>(piece[f])];
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    const size_t c = static_cast<size_t>(comp[static_cast<size_t>(edges[i][0])]);
    --euler[c];
    if (j - i == 1) {
      boundary[c].push_back(edges[i][0]);
      boundary[c].push_back(edges[i][1]);
    }
    i = j;
  }
  // Pins: the two farthest-apart boundary vertices, by a double sweep.
  std::vector<std::array<int, 2>> pins(static_cast<size_t>(nc));
  auto farthest = [&](const std::vector<int>& cand, int from) {
    int best = from;
    double d = -1;
    for (int v : cand) {
      const double e = (mesh.V.row(v) - mesh.V.row(from)).squaredNorm();
      if (e > d) {
        d = e;
        best = v;
      }
    }
    return best;
  };
  for (int c = 0; c < nc; ++c) {
    const std::vector<int>& b = boundary[static_cast<size_t>(c)];
    if (b.empty()) {
      throw InvalidInput(error_message("lscm", "piece " + std::to_string(c) +
                                                   " is closed (no boundary edge): a closed surface cannot be "
                                                   "flattened in one piece, cut it first"));
    }
    if (euler[static_cast<size_t>(c)] != 1) {
      throw InvalidInput(error_message(
          "lscm", "piece " + std::to_string(c) + " is not a topological disc (Euler characteristic " +
                      std::to_string(euler[static_cast<size_t>(c)]) +
                      ", e.g. a tube or a surface with a hole): it would overlap itself in the plane, cut it first"));
    }
    const int p1 = farthest(b, farthest(b, b.front()));
    const int p0 = farthest(b, p1);
    pins[static_cast<size_t>(c)] = {p0, p1};
  }

  // Unknowns: u and v of every used, unpinned vertex.
  std::vector<int> var(static_cast<size_t>(nv), -1);
  std::vector<bool> pinned(static_cast<size_t>(nv), false);
  MatrixX2d uv = MatrixX2d::Zero(nv, 2);
  for (int c = 0; c < nc; ++c) {
    const auto [p0, p1] = pins[static_cast<size_t>(c)];
    pinned[static_cast<size_t>(p0)] = pinned[static_cast<size_t>(p1)] = true;
    uv.row(p1) << (mesh.V.row(p1) - mesh.V.row(p0)).norm(), 0.0;
  }
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (used[static_cast<size_t>(v)] && !pinned[static_cast<size_t>(v)]) var[static_cast<size_t>(v)] = n++;

  // Rows 2t (real part) and 2t+1 (imaginary part) of r_T; columns u (0..n-1) and v (n..2n-1).
  std::vector<Eigen::Triplet<double>> triplets;
  std::vector<double> rhs;  // minus the pinned part of each row
  int row = 0;
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const std::array<Complex, 3> z = local_frame(mesh, f);
    const double s = 1.0 / std::sqrt(2 * area[static_cast<size_t>(f)]);
    double re_pinned = 0, im_pinned = 0;
    for (int k = 0; k < 3; ++k) {
      const Complex w = s * (z[(k + 2) % 3] - z[(k + 1) % 3]);
      const int vtx = mesh.F(f, k);
      const int x = var[static_cast<size_t>(vtx)];
      if (x < 0) {  // pinned: (wr + i wi)(u + i v) = (wr u - wi v) + i (wi u + wr v)
        re_pinned += w.real() * uv(vtx, 0) - w.imag() * uv(vtx, 1);
        im_pinned += w.imag() * uv(vtx, 0) + w.real() * uv(vtx, 1);
        continue;
      }
      triplets.emplace_back(row, x, w.real());
      triplets.emplace_back(row, n + x, -w.imag());
      triplets.emplace_back(row + 1, x, w.imag());
      triplets.emplace_back(row + 1, n + x, w.real());
    }
    rhs.push_back(-re_pinned);
    rhs.push_back(-im_pinned);
    row += 2;
  }
  if (n > 0) {
    Eigen::SparseMatrix<double> A(row, 2 * n);
    A.setFromTriplets(triplets.begin(), triplets.end());
    const Eigen::SparseMatrix<double> N = A.transpose() * A;
    const Eigen::VectorXd b = A.transpose() * Eigen::Map<const Eigen::VectorXd>(rhs.data(), row);
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(N);
    if (solver.info() != Eigen::Success) throw SolverError(error_message("lscm", "the system could not be factored"));
    const Eigen::VectorXd x = solver.solve(b);
    if (solver.info() != Eigen::Success || !x.allFinite())
      throw SolverError(error_message("lscm", "the system could not be solved"));
    for (int v = 0; v < nv; ++v) {
      const int i = var[static_cast<size_t>(v)];
      if (i >= 0) uv.row(v) << x[i], x[n + i];
    }
  }

  // Scale each piece to its surface area (each in its own frame: layout is the charts').
  std::vector<double> area3(static_cast<size_t>(nc), 0.0), area2(static_cast<size_t>(nc), 0.0);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const Eigen::Vector2d a = uv.row(mesh.F(f, 0)), b = uv.row(mesh.F(f, 1)), c = uv.row(mesh.F(f, 2));
    const Eigen::Vector2d e = b - a, g = c - a;
    area2[static_cast<size_t>(piece[f])] += 0.5 * (e.x() * g.y() - e.y() * g.x());
    area3[static_cast<size_t>(piece[f])] += area[static_cast<size_t>(f)];
  }
  std::vector<double> scale(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    if (!(area2[static_cast<size_t>(c)] > 0)) {
      throw SolverError(error_message("lscm", "piece " + std::to_string(c) + " has no positive flat area"));
    }
    scale[static_cast<size_t>(c)] = std::sqrt(area3[static_cast<size_t>(c)] / area2[static_cast<size_t>(c)]);
  }
  for (int v = 0; v < nv; ++v) {
    const int c = comp[static_cast<size_t>(v)];
    if (c >= 0) uv.row(v) *= scale[static_cast<size_t>(c)];
  }
  LscmResult r;
  r.uv = std::move(uv);
  r.piece = std::move(piece);
  r.vertex_piece = std::move(comp);
  r.num_pieces = nc;
  r.pins = std::move(pins);
  r.dropped = dropped;
  return r;
}

}  // namespace unfurl
