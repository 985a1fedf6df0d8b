// LSCM (lscm.h): a planar mesh comes back up to a similarity; meshes of planar quads on a cone and a
// cylinder (exactly developable as meshes) come back isometric, the cone as an exact annulus sector
// (of angle 2 pi sin(alpha) in the limit) and the cylinder as its rectangle; a hemisphere comes back
// conformal up to a first-order discretisation error, not isometric; closed and broken meshes are
// refused.
#include "core/flatten/mesh/lscm.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/mesh/lscm_solver.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cone.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

// A jittered n x n grid in the plane z = 0, turned and moved in 3D.
TriMesh planar_mesh(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  TriMesh m;
  m.V.resize(n * n, 3);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p(10.0 * i + jitter(rng), 7.0 * j + jitter(rng), 0.0);
      m.V.row(j * n + i) = (R * p + Eigen::Vector3d(5, -3, 40)).transpose();
    }
  m.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      m.F.row(f++) << a, a + 1, a + n + 1;
      m.F.row(f++) << a, a + n + 1, a + n;
    }
  return m;
}

// planar_mesh(4, 1) and planar_mesh(5, 2) as one mesh of two parts (the second's vertices after the first's).
TriMesh two_planar_parts() {
  const TriMesh a = planar_mesh(4, 1), b = planar_mesh(5, 2);
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V;
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, (b.F.array() + static_cast<int>(a.V.rows())).matrix();
  return m;
}

double max_isometric_error(const Flattening& f) {
  const AffineDistortion d = affine_distortion(assembled_mesh(f));
  double e = 0;
  for (Eigen::Index t = 0; t < d.dp.size(); ++t) {
    if (d.flag[t] == 2) continue;
    e = std::max({e, std::abs(d.dp[t] - 1), std::abs(d.dq[t] - 1)});
  }
  return e;
}

TEST(Lscm, PlanarMeshIsReproducedUpToASimilarity) {
  const TriMesh m = planar_mesh(9, 7);
  const Flattening f = flatten_lscm(m);
  const TriMesh f_mesh = assembled_mesh(f);
  EXPECT_EQ(f.method, "lscm");
  EXPECT_EQ(f.num_pieces, 1);
  EXPECT_TRUE(f.uv_scale_is_physical);
  // Area matched and conformal: an isometry, so every triangle keeps its shape and size.
  EXPECT_LT(max_isometric_error(f), 1e-9);
  EXPECT_LT(lscm_energy(f_mesh, f_mesh.UV), 1e-16 * summarize_distortion(f_mesh).area3d);
  const AffineDistortion d = affine_distortion(f_mesh);
  EXPECT_GT(d.det.minCoeff(), 0.0);  // not mirrored
}

TEST(Lscm, ConeOfPlanarQuadsDevelopsToAnExactAnnulusSector) {
  const ConeParams p;  // H 100 mm, alpha 30 deg, full sweep: the sector angle is 2 pi sin(alpha) = pi
  const SampledGrid g = sample_grid(*make_cone(p), 49, 9);
  const Flattening f = flatten_grid(g, "lscm");
  ASSERT_EQ(f.num_pieces, 1);
  EXPECT_LT(max_isometric_error(f), 1e-7);
  // Each flat point lies at its 3D distance t from the apex from one centre: the intersection of the
  // images of the first and last generatrices (C_0. and C_nu-1.). The mesh's own development has the
  // angle of its nu - 1 planar sectors, 2 asin(sin(alpha) sin(pi / (nu - 1))) each, which tends to
  // 2 pi sin(alpha) = pi as the grid is refined.
  const Eigen::Vector3d apex(0, 0, p.height);
  const TriMesh f_mesh = assembled_mesh(f);
  auto P = [&](int i, int j) { return Eigen::Vector2d(f_mesh.UV.row(g.index(i, j)).transpose()); };
  const Eigen::Vector2d a0 = P(0, 0), a1 = P(0, g.nv - 1), b0 = P(g.nu - 1, 0), b1 = P(g.nu - 1, g.nv - 1);
  Eigen::Matrix2d A;
  A << (a1 - a0), -(b1 - b0);
  const Eigen::Vector2d st = A.colPivHouseholderQr().solve(b0 - a0);
  const Eigen::Vector2d centre = a0 + st[0] * (a1 - a0);
  const double angle = std::acos((a1 - a0).normalized().dot((b1 - b0).normalized()));
  const double alpha = p.half_angle_deg * std::numbers::pi / 180;
  const double sector = 2 * std::asin(std::sin(alpha) * std::sin(std::numbers::pi / (g.nu - 1)));
  EXPECT_NEAR(angle, (g.nu - 1) * sector, 1e-7);
  EXPECT_NEAR(angle, std::numbers::pi, 2e-3);
  double worst = 0;
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const double t = (g.M.row(g.index(i, j)).transpose() - apex).norm();
      worst = std::max(worst, std::abs((P(i, j) - centre).norm() - t) / t);
    }
  EXPECT_LT(worst, 1e-7);
}

TEST(Lscm, CylinderDevelopsToItsRectangle) {
  const SampledGrid g = sample_grid(*make_builtin_surface("cylinder"), 65, 9);
  const Flattening f = flatten_grid(g, "lscm");
  const TriMesh f_mesh = assembled_mesh(f);
  EXPECT_LT(max_isometric_error(f), 1e-7);
  // The rectangle's sides are the circle's polygon perimeter and the height (defaults R 50, H 120).
  const double perimeter = 64 * 2 * 50 * std::sin(std::numbers::pi / 64);
  Eigen::Vector2d e0 = (f_mesh.UV.row(g.index(g.nu - 1, 0)) - f_mesh.UV.row(g.index(0, 0))).transpose();
  Eigen::Vector2d e1 = (f_mesh.UV.row(g.index(0, g.nv - 1)) - f_mesh.UV.row(g.index(0, 0))).transpose();
  EXPECT_NEAR(e0.norm(), perimeter, 1e-6);
  EXPECT_NEAR(e1.norm(), 120.0, 1e-6);
  EXPECT_NEAR(e0.dot(e1), 0.0, 1e-6);
  // On the welded mesh, the seam splits the UVs: the two ends of the circle are one vertex.
  EXPECT_LT(f_mesh.num_vertices(), g.nu * g.nv);
  EXPECT_EQ(f_mesh.UV.rows(), g.nu * g.nv);
}

TEST(Lscm, HemisphereIsConformalNotIsometricAndConvergesToConformalAtFirstOrder) {
  std::vector<double> excess;  // mean d_p / d_q - 1 on 9x9, 17x17, 33x33, 65x65 grids
  for (int n : {9, 17, 33, 65}) {
    const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere"), n, n);
    const Flattening f = flatten_grid(g, "lscm");
    const TriMesh f_mesh = assembled_mesh(f);
    const DistortionSummary s = summarize_distortion(f_mesh);
    EXPECT_EQ(s.flipped, 0) << n;
    excess.push_back(s.conformal.mean - 1);
    EXPECT_GT(s.area.max, 1.5) << n;  // a sphere cannot keep areas and angles at once
    // LSCM's energy per flat area is below that of Catmull's parameter map (a scale-free ratio).
    const Flattening c = flatten_catmull(g);
    const TriMesh c_mesh = assembled_mesh(c);
    TriMesh open;
    open.V = g.M;
    open.F = triangulate_grid(g);
    MatrixX2d uv_l(g.nu * g.nv, 2), uv_c(g.nu * g.nv, 2);
    for (Eigen::Index f2 = 0; f2 < open.F.rows(); ++f2)
      for (int k = 0; k < 3; ++k) {
        uv_l.row(open.F(f2, k)) = f_mesh.UV.row(f_mesh.FUV(f2, k));
        uv_c.row(open.F(f2, k)) = c_mesh.UV.row(c_mesh.FUV(f2, k));
      }
    open.UV = uv_l;
    open.FUV = open.F;
    const double area_l = summarize_distortion(open).area_flat;
    open.UV = uv_c;
    const double area_c = summarize_distortion(open).area_flat;
    EXPECT_LT(lscm_energy(open, uv_l) / area_l, lscm_energy(open, uv_c) / area_c) << n;
  }
  // Halving the grid spacing halves the conformal error (measured: 0.124, 0.070, 0.035, 0.018).
  for (size_t k = 2; k < excess.size(); ++k) {
    EXPECT_GT(excess[k] / excess[k - 1], 0.4) << k;
    EXPECT_LT(excess[k] / excess[k - 1], 0.6) << k;
  }
}

TEST(Lscm, SeparatePartsBecomeSeparatePiecesThatDoNotOverlap) {
  const TriMesh m = two_planar_parts();
  const Flattening f = flatten_mesh(m, "lscm");
  const TriMesh f_mesh = assembled_mesh(f);
  ASSERT_EQ(f.num_pieces, 2);
  Eigen::AlignedBox2d box[2];
  for (int t = 0; t < m.num_faces(); ++t)
    for (int k = 0; k < 3; ++k) box[f.piece[t]].extend(Eigen::Vector2d(f_mesh.UV.row(f_mesh.FUV(t, k)).transpose()));
  EXPECT_TRUE(box[0].intersection(box[1]).isEmpty());
  EXPECT_LT(max_isometric_error(f), 1e-9);
}

TEST(Lscm, ClosedAndBrokenMeshesAreRefusedWithTheReason) {
  // In one piece (--pieces one); the default cuts them into automatic pieces (auto_pieces_test.cpp).
  FlattenOptions one;
  one.charts.mode = AutoPiecesOptions::Mode::One;
  const TriMesh sphere = grid_to_mesh(sample_grid(*make_builtin_surface("sphere"), 17, 9));
  try {
    flatten_mesh(sphere, "lscm", one);
    ADD_FAILURE() << "a closed sphere was flattened in one piece";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
  // A tube (the welded cylinder) has a boundary but is no disc: it would overlap itself.
  const TriMesh tube = grid_to_mesh(sample_grid(*make_builtin_surface("cylinder"), 17, 5));
  try {
    flatten_mesh(tube, "lscm", one);
    ADD_FAILURE() << "a tube was flattened in one piece";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("not a topological disc (Euler characteristic 0"), std::string::npos)
        << e.what();
  }
  TriMesh m = planar_mesh(3, 3);
  m.F(2, 1) = 99;
  EXPECT_THROW(flatten_lscm(m), InvalidInput);
  m = planar_mesh(3, 3);
  m.V(4, 2) = std::nan("");
  EXPECT_THROW(flatten_lscm(m), InvalidInput);
  EXPECT_THROW(flatten_lscm(TriMesh{}), InvalidInput);
  // The sampled sphere opens along its seam and poles: that flattens.
  EXPECT_NO_THROW(flatten_grid(sample_grid(*make_builtin_surface("sphere"), 17, 9), "lscm"));
}

// Parts joined only at a vertex have Euler characteristic 1 like a disc, but a part could turn about
// that vertex: the system is singular. They are refused naming the vertex or the second loop, before
// any factorisation (Wuson.ply of assimp-testmodels holds such bowties).
TEST(Lscm, PartsJoinedOnlyAtAVertexAreRefusedAsNoDisc) {
  // Two fans sharing only vertex 0: four boundary edges meet there.
  const TriMesh bowtie = test::pinched_fans();
  try {
    flatten_lscm(bowtie);
    ADD_FAILURE() << "a bowtie was flattened in one piece";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 0 is pinched (4 boundary edges"), std::string::npos) << e.what();
  }
  // A hexagonal fan around vertex 0 and a triangle touching it there: vertex 0 is interior to the fan
  // and on the triangle's boundary, so two boundary edges meet at it, but the boundary has two loops.
  TriMesh fan;
  fan.V.resize(9, 3);
  fan.V.row(0) << 0, 0, 0;
  for (int k = 0; k < 6; ++k)
    fan.V.row(1 + k) << std::cos(k * std::numbers::pi / 3), std::sin(k * std::numbers::pi / 3), 0.3;
  fan.V.row(7) << 0.5, 0.2, -1;
  fan.V.row(8) << -0.5, 0.2, -1;
  fan.F.resize(7, 3);
  for (int k = 0; k < 6; ++k) fan.F.row(k) << 0, 1 + k, 1 + (k + 1) % 6;
  fan.F.row(6) << 0, 7, 8;
  try {
    flatten_lscm(fan);
    ADD_FAILURE() << "a fan with a triangle hanging at its centre was flattened in one piece";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("has more than one boundary loop"), std::string::npos) << e.what();
  }
  // Each part alone is a disc and flattens.
  TriMesh one_fan = fan;
  one_fan.F.conservativeResize(6, 3);
  EXPECT_NO_THROW(flatten_lscm(one_fan));
}

TEST(LscmResult, ScalesEachPieceAboutTheOriginToItsSurfaceArea) {
  // Two planar pieces; uv: each piece's plane coordinates (an isometry), the first times 3 and the
  // second times 0.5. The result undoes both factors exactly (to rounding) and keeps the solver's pins.
  const TriMesh m = two_planar_parts();
  const Eigen::Index first_part = planar_mesh(4, 1).V.rows();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  MatrixX2d plane(m.V.rows(), 2), uv(m.V.rows(), 2);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const Eigen::Vector3d p = R.transpose() * (m.V.row(v).transpose() - Eigen::Vector3d(5, -3, 40));
    plane.row(v) << p.x(), p.y();
    uv.row(v) = (v < first_part ? 3.0 : 0.5) * plane.row(v);
  }
  const LscmSolver solver = LscmSolver::unfactored(m);
  const LscmResult r = lscm_result(m, solver, uv);
  ASSERT_EQ(r.num_pieces, 2);
  EXPECT_LT((r.uv - plane).cwiseAbs().maxCoeff(), 1e-12 * plane.cwiseAbs().maxCoeff());
  EXPECT_EQ(r.pins, solver.farthest_pins());
  EXPECT_EQ(r.vertex_piece, solver.vertex_piece());
  EXPECT_EQ(r.piece, solver.piece());
  EXPECT_EQ(r.dropped, 0);
  EXPECT_THROW(lscm_result(m, solver, uv.topRows(3)), InvalidInput);
  // A piece folded flat (zero flat area) cannot be scaled.
  MatrixX2d line = uv;
  line.col(1).setZero();
  EXPECT_THROW(lscm_result(m, solver, line), SolverError);
}

TEST(LscmResult, OfTheSolversDefaultSolveIsLscmSolve) {
  const TriMesh m = planar_mesh(6, 4);
  const LscmSolver solver(m);
  const LscmResult r = lscm_result(m, solver, solver.solve(solver.default_pin_uv()));
  const LscmResult s = lscm_solve(m);
  EXPECT_EQ(r.uv, s.uv);
  EXPECT_EQ(r.pins, s.pins);
}

}  // namespace
}  // namespace unfurl
