// The LSCM solve as it was before lscm_solver.h (commit f41de88, src/core/flatten/mesh/lscm.cpp):
// the normal equations A^T A x = A^T b of the least-squares form, 2n real unknowns coupled at every
// edge, factored by Eigen's SimplicialLDLT. The baseline of bench_mesh_solvers.cpp. What the old
// solve shared with the library (the input checks, the pieces, the farthest pins and the per-piece
// scaling) is the library's: LscmSolver::unfactored and lscm_result; only the normal equations are
// assembled and solved here.
#include "lscm_normal_equations.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <array>
#include <cmath>
#include <complex>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/flatten/mesh/lscm_solver.h"
#include "core/flatten/mesh/triangle_frame.h"

namespace unfurl {

namespace {

using Complex = std::complex<double>;

// The corners of triangle f in its plane as complex numbers (triangle_frame.h).
std::array<Complex, 3> local_frame(const TriMesh& m, int f) {
  const std::array<Eigen::Vector2d, 3> p = triangle_local_frame(m, f);
  return {Complex(p[0].x(), p[0].y()), Complex(p[1].x(), p[1].y()), Complex(p[2].x(), p[2].y())};
}

}  // namespace

LscmResult lscm_solve_normal_equations(const TriMesh& mesh) {
  // Checks, pieces and pins as lscm_solve's (its H_fp is assembled too, one pass over the triangles).
  const LscmSolver pieces = LscmSolver::unfactored(mesh);
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);

  // Unknowns: u and v of every used, unpinned vertex; the pins at the default places.
  MatrixX2d uv = MatrixX2d::Zero(nv, 2);
  std::vector<bool> pinned(static_cast<size_t>(nv), false);
  const MatrixX2d pin_uv = pieces.default_pin_uv();
  for (size_t i = 0; i < pieces.pinned().size(); ++i) {
    pinned[static_cast<size_t>(pieces.pinned()[i])] = true;
    uv.row(pieces.pinned()[i]) = pin_uv.row(static_cast<Eigen::Index>(i));
  }
  std::vector<int> var(static_cast<size_t>(nv), -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (pieces.vertex_piece()[static_cast<size_t>(v)] >= 0 && !pinned[static_cast<size_t>(v)])
      var[static_cast<size_t>(v)] = n++;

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
  return lscm_result(mesh, pieces, std::move(uv));
}

}  // namespace unfurl
