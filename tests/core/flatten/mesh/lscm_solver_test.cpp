// LscmSolver (lscm_solver.h): the Hermitian form H is the least-squares energy of lscm.h
// (z^H H z = lscm_energy on random UVs, Hermitian, u and v coupled only on boundary edges); the
// solve is its minimiser with the pins held (no first-order change of lscm_energy in any free
// direction); with two pins a moved pair gives the same map moved by the similarity that takes the
// old pins to the new; with more pins a re-solve from the kept factor equals a fresh solver's.
#include "core/flatten/mesh/lscm_solver.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <random>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

TriMesh hemisphere_mesh(int n) { return open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), n, n)); }

MatrixX2d random_uv(int rows, unsigned seed, double scale = 50) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-scale, scale);
  MatrixX2d uv(rows, 2);
  for (int i = 0; i < rows; ++i) uv.row(i) << d(rng), d(rng);
  return uv;
}

double form_energy(const Eigen::SparseMatrix<std::complex<double>>& H, const MatrixX2d& uv) {
  Eigen::VectorXcd z(uv.rows());
  for (Eigen::Index i = 0; i < uv.rows(); ++i) z[i] = {uv(i, 0), uv(i, 1)};
  const std::complex<double> e = z.dot(H * z);  // z^H H z
  return e.real();
}

TEST(LscmSolver, HermitianFormIsTheLeastSquaresEnergyAndCouplesUAndVOnlyOnTheBoundary) {
  const TriMesh m = hemisphere_mesh(13);
  const Eigen::SparseMatrix<std::complex<double>> H = lscm_energy_form(m);
  ASSERT_EQ(H.rows(), m.num_vertices());
  // Hermitian: H = H^H entry by entry.
  const Eigen::SparseMatrix<std::complex<double>> Hh = H.adjoint();
  EXPECT_LT((H - Hh).norm(), 1e-14 * H.norm());
  for (unsigned seed : {1u, 2u, 3u}) {
    const MatrixX2d uv = random_uv(m.num_vertices(), seed);
    const double e = lscm_energy(m, uv);
    EXPECT_NEAR(form_energy(H, uv), e, 1e-12 * e) << seed;
  }
  // Imaginary parts (the u-v coupling, signed area) only between the two ends of a boundary edge.
  std::set<std::pair<int, int>> boundary;
  {
    std::map<std::pair<int, int>, int> count;
    for (int f = 0; f < m.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        ++count[{std::min(a, b), std::max(a, b)}];
      }
    for (const auto& [e, c] : count)
      if (c == 1) boundary.insert(e);
  }
  int coupled = 0;
  for (int c = 0; c < H.outerSize(); ++c)
    for (Eigen::SparseMatrix<std::complex<double>>::InnerIterator it(H, c); it; ++it) {
      if (it.value().imag() == 0) continue;
      ++coupled;
      const int a = static_cast<int>(it.row()), b = static_cast<int>(it.col());
      EXPECT_TRUE(boundary.count({std::min(a, b), std::max(a, b)})) << a << " " << b;
      EXPECT_EQ(std::abs(it.value().imag()), 1.0);
    }
  EXPECT_EQ(coupled, 2 * static_cast<int>(boundary.size()));
}

TEST(LscmSolver, SolveIsTheMinimiserOfTheLeastSquaresEnergyWithThePinsHeld) {
  const TriMesh m = hemisphere_mesh(11);
  const LscmSolver s(m);
  ASSERT_EQ(s.num_pieces(), 1);
  const MatrixX2d uv = s.solve(s.default_pin_uv());
  const double E = lscm_energy(m, uv);
  // E is quadratic: E(uv + t d) = E + t g.d + t^2 E(d); at the minimiser g.d = 0 for every d that
  // keeps the pins, and E(uv + t d) > E.
  for (unsigned seed : {4u, 5u}) {
    MatrixX2d d = random_uv(m.num_vertices(), seed, 1.0);
    for (int p : s.pinned()) d.row(p).setZero();
    const double t = 1e-3, ep = lscm_energy(m, uv + t * d), em = lscm_energy(m, uv - t * d);
    const double slope = (ep - em) / (2 * t), curvature = (ep + em - 2 * E) / (t * t);
    EXPECT_GT(curvature, 0) << seed;
    EXPECT_LT(std::abs(slope), 1e-7 * (E + curvature)) << seed;
  }
  // lscm_solve is this solve, scaled to the surface area.
  const LscmResult r = lscm_solve(m);
  const double k = r.uv.row(s.pinned()[1]).norm() / uv.row(s.pinned()[1]).norm();
  EXPECT_LT((r.uv - k * uv).norm(), 1e-12 * r.uv.norm());
}

TEST(LscmSolver, BothFactorisationsGiveTheMinimiser) {
  // Below 10 000 unknowns the factor is Eigen's SimplicialLDLT, from 10 000 on CHOLMOD's
  // supernodal one where the build has it (lscm_solver.cpp): the minimiser on either side.
  for (int n : {71, 102}) {
    const TriMesh m = hemisphere_mesh(n);
    const LscmSolver s(m);
    EXPECT_EQ(s.num_unknowns() >= 10000, n == 102) << s.num_unknowns();
    const MatrixX2d uv = s.solve(s.default_pin_uv());
    const double E = lscm_energy(m, uv);
    MatrixX2d d = random_uv(m.num_vertices(), 7u, 1.0);
    for (int p : s.pinned()) d.row(p).setZero();
    const double t = 1e-3, ep = lscm_energy(m, uv + t * d), em = lscm_energy(m, uv - t * d);
    const double slope = (ep - em) / (2 * t), curvature = (ep + em - 2 * E) / (t * t);
    EXPECT_GT(curvature, 0) << n;
    EXPECT_LT(std::abs(slope), 1e-7 * (E + curvature)) << n;
  }
}

TEST(LscmSolver, MovingTwoPinsMovesTheMapByASimilarity) {
  const TriMesh m = hemisphere_mesh(9);
  const LscmSolver s(m);
  const MatrixX2d uv = s.solve(s.default_pin_uv());
  MatrixX2d pins(2, 2);
  pins << 3.0, -2.0, 10.0, 25.0;
  const MatrixX2d moved = s.solve(pins);
  // a z + b with a, b taking the default pins (0 and d) to the new ones.
  const std::complex<double> p0(pins(0, 0), pins(0, 1)), p1(pins(1, 0), pins(1, 1));
  const std::complex<double> a = (p1 - p0) / uv(s.pinned()[1], 0);
  double worst = 0;
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (s.vertex_piece()[static_cast<size_t>(v)] < 0) continue;  // in no triangle: 0
    const std::complex<double> w = a * std::complex<double>(uv(v, 0), uv(v, 1)) + p0;
    worst = std::max(worst, std::abs(w - std::complex<double>(moved(v, 0), moved(v, 1))));
  }
  EXPECT_LT(worst, 1e-10 * std::abs(p1 - p0));
}

TEST(LscmSolver, ResolveWithMovedPinsEqualsAFreshSolve) {
  const TriMesh m = hemisphere_mesh(15);
  // Four pins: the two default ones and two more boundary corners; positions that no similarity
  // relates, so each placement is a new problem.
  const LscmSolver first(m);
  std::vector<int> pins = first.pinned();
  std::vector<int> boundary;  // boundary vertices, in order of index
  {
    std::map<std::pair<int, int>, int> count;
    for (int f = 0; f < m.num_faces(); ++f)
      for (int k = 0; k < 3; ++k) {
        const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
        ++count[{std::min(a, b), std::max(a, b)}];
      }
    std::set<int> b;
    for (const auto& [e, c] : count)
      if (c == 1) b.insert({e.first, e.second});
    for (int v : b)
      if (v != pins[0] && v != pins[1]) boundary.push_back(v);
  }
  ASSERT_GT(boundary.size(), 10u);
  pins.push_back(boundary[boundary.size() / 3]);
  pins.push_back(boundary[2 * boundary.size() / 3]);
  const LscmSolver kept(m, pins);
  ASSERT_EQ(kept.pinned(), pins);
  MatrixX2d a(4, 2), b(4, 2);
  a << 0, 0, 100, 0, 10, 60, 80, 70;
  b << 0, 0, 90, 10, 20, 50, 95, 80;
  const MatrixX2d ua = kept.solve(a);
  const MatrixX2d ub = kept.solve(b);  // the kept factor, new right-hand side
  const MatrixX2d fresh = LscmSolver(m, pins).solve(b);
  EXPECT_LT((ub - fresh).norm(), 1e-12 * fresh.norm());
  EXPECT_GT((ua - ub).norm(), 1.0);  // the placement matters
  for (int i = 0; i < 4; ++i) EXPECT_EQ(ub.row(pins[static_cast<size_t>(i)]), b.row(i));
  // And ub minimises E with its four pins held, as the two-pin solve does.
  const double E = lscm_energy(m, ub);
  MatrixX2d d = random_uv(m.num_vertices(), 9, 1.0);
  for (int p : pins) d.row(p).setZero();
  const double t = 1e-3, ep = lscm_energy(m, ub + t * d), em = lscm_energy(m, ub - t * d);
  EXPECT_LT(std::abs(ep - em) / (2 * t), 1e-7 * (E + (ep + em - 2 * E) / (t * t)));
}

TEST(LscmSolver, BadPinsAreRefused) {
  const TriMesh m = hemisphere_mesh(5);
  EXPECT_THROW(LscmSolver(m, {0}), InvalidInput);          // one pin: scale and rotation free
  EXPECT_THROW(LscmSolver(m, {0, 0}), InvalidInput);       // the same vertex twice
  EXPECT_THROW(LscmSolver(m, {0, 1000}), InvalidInput);    // outside the mesh
  const LscmSolver s(m);
  EXPECT_THROW(s.solve(MatrixX2d::Zero(3, 2)), InvalidInput);
}

// right_hand_side is -H_fp z_p (H the whole form, z_p the pins alone): the same with and without
// the factor; the solve's minimiser z_f satisfies H_ff z_f = b; without the factor solve refuses.
TEST(LscmSolver, RightHandSideIsTheFreeRowsOfTheFormTimesThePins) {
  const TriMesh m = hemisphere_mesh(11);
  const LscmSolver full(m), bare = LscmSolver::unfactored(m);
  ASSERT_EQ(bare.pinned(), full.pinned());
  const MatrixX2d pin_uv = full.default_pin_uv();
  const MatrixX2d b = bare.right_hand_side(pin_uv);
  EXPECT_EQ(b, full.right_hand_side(pin_uv));
  EXPECT_THROW(bare.solve(pin_uv), SolverError);
  const Eigen::SparseMatrix<std::complex<double>> H = lscm_energy_form(m);
  Eigen::VectorXcd zp = Eigen::VectorXcd::Zero(m.num_vertices()), z(m.num_vertices());
  for (size_t i = 0; i < full.pinned().size(); ++i)
    zp[full.pinned()[i]] = {pin_uv(static_cast<Eigen::Index>(i), 0), pin_uv(static_cast<Eigen::Index>(i), 1)};
  const MatrixX2d uv = full.solve(pin_uv);
  for (int v = 0; v < m.num_vertices(); ++v) z[v] = {uv(v, 0), uv(v, 1)};
  const Eigen::VectorXcd Hp = H * zp, Hz = H * z - Hp;  // H_ff z_f on the free rows
  const double scale = b.norm();
  ASSERT_GT(scale, 0);
  for (int v = 0; v < m.num_vertices(); ++v) {
    if (std::find(full.pinned().begin(), full.pinned().end(), v) != full.pinned().end()) {
      EXPECT_EQ(b(v, 0), 0.0);
      EXPECT_EQ(b(v, 1), 0.0);
      continue;
    }
    EXPECT_NEAR(b(v, 0), -Hp[v].real(), 1e-12 * scale) << v;
    EXPECT_NEAR(b(v, 1), -Hp[v].imag(), 1e-12 * scale) << v;
    EXPECT_NEAR(Hz[v].real(), b(v, 0), 1e-9 * scale) << v;
    EXPECT_NEAR(Hz[v].imag(), b(v, 1), 1e-9 * scale) << v;
  }
}

}  // namespace
}  // namespace unfurl
