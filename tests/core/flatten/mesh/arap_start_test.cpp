// ARAP's starts (arap.h, ArapStart): from the one-factor start ARAP reaches the LSCM start's result,
// exactly on developable grids (the cylinder develops into a rectangle, the cone into a sector:
// the same map up to a rigid motion) and to the iteration's tolerance on a hemisphere and on
// libcgal-demo's three_peaks (in 21 iterations instead of 105, measured); the default rule starts
// intrinsically flat meshes from LSCM and falls back to it where the one-factor result folds,
// never ending with more flipped triangles than the LSCM start.
#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "core/analysis/distortion.h"
#include "core/flatten/flattening.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

ArapOptions from(ArapStart s) {
  ArapOptions o;
  o.start = s;
  return o;
}

// max_v |R a_v + t - b_v| over the used vertices after the best rigid motion (2D Procrustes, no
// reflection), relative to the size of b.
double rigid_distance(const MatrixX2d& a, const MatrixX2d& b, const std::vector<bool>& used) {
  Eigen::Vector2d ca = Eigen::Vector2d::Zero(), cb = Eigen::Vector2d::Zero();
  int n = 0;
  for (Eigen::Index v = 0; v < a.rows(); ++v)
    if (used[static_cast<size_t>(v)]) {
      ca += a.row(v).transpose();
      cb += b.row(v).transpose();
      ++n;
    }
  ca /= n;
  cb /= n;
  Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
  double size = 0;
  for (Eigen::Index v = 0; v < a.rows(); ++v)
    if (used[static_cast<size_t>(v)]) {
      S += (b.row(v).transpose() - cb) * (a.row(v).transpose() - ca).transpose();
      size = std::max(size, (b.row(v).transpose() - cb).norm());
    }
  const double th = std::atan2(S(1, 0) - S(0, 1), S(0, 0) + S(1, 1));
  Eigen::Matrix2d R;
  R << std::cos(th), -std::sin(th), std::sin(th), std::cos(th);
  double d = 0;
  for (Eigen::Index v = 0; v < a.rows(); ++v)
    if (used[static_cast<size_t>(v)])
      d = std::max(d, (R * (a.row(v).transpose() - ca) - (b.row(v).transpose() - cb)).norm());
  return d / size;
}

// Vertices of triangles of positive area (the ones ARAP moves).
std::vector<bool> used_vertices(const TriMesh& m) {
  const std::vector<bool> keep = faces_with_area(triangle_areas(m));
  std::vector<bool> used(static_cast<size_t>(m.num_vertices()), false);
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k)
      if (keep[static_cast<size_t>(f)]) used[static_cast<size_t>(m.F(f, k))] = true;
  return used;
}

TEST(ArapStart, OneFactorDevelopsTheCylinderIntoARectangleAndTheConeIntoASector) {
  for (const char* name : {"cylinder", "cone"}) {
    const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface(name), 33, 9));
    const ArapResult one = arap_solve(m, from(ArapStart::OneFactor)), lscm = arap_solve(m, from(ArapStart::Lscm));
    EXPECT_EQ(one.start, ArapStart::OneFactor) << name;
    EXPECT_FALSE(one.fell_back) << name;
    EXPECT_TRUE(one.converged) << name;
    EXPECT_GT(one.energy.front(), 1e-3) << name;  // the start is far from the development
    EXPECT_LT(one.energy.back(), 1e-15) << name;  // and ARAP reaches it: E = 0, an isometry
    EXPECT_LT(lscm.energy.back(), 1e-15) << name;
    EXPECT_LT(rigid_distance(one.uv, lscm.uv, used_vertices(m)), 1e-7) << name;
    const DistortionSummary d = summarize_distortion(assembled_mesh(flatten_arap(m, from(ArapStart::OneFactor))));
    EXPECT_EQ(d.flipped, 0) << name;
    EXPECT_NEAR(d.isometric.mean, 1.0, 1e-7) << name;
  }
}

TEST(ArapStart, OneFactorReachesTheLscmStartsMinimumOnAHemisphere) {
  const TriMesh m = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 33, 33));
  const ArapResult one = arap_solve(m, from(ArapStart::OneFactor)), lscm = arap_solve(m, from(ArapStart::Lscm));
  const ArapResult automatic = arap_solve(m);
  EXPECT_EQ(automatic.start, ArapStart::OneFactor);  // curved, and its result does not fold
  EXPECT_FALSE(automatic.fell_back);
  EXPECT_EQ(automatic.energy, one.energy);
  ASSERT_TRUE(one.converged);
  for (size_t k = 1; k < one.energy.size(); ++k) EXPECT_LE(one.energy[k], one.energy[k - 1] * (1 + 1e-12)) << k;
  // Both stop where E falls by less than 1e-6 of itself per iteration: the same minimum to about that.
  EXPECT_NEAR(one.energy.back(), lscm.energy.back(), 1e-5 * lscm.energy.back());
  EXPECT_LT(rigid_distance(one.uv, lscm.uv, used_vertices(m)), 1e-3);
}

TEST(ArapStart, OneFactorReachesTheLscmStartsMinimumOnThreePeaksInFewerIterations) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty() || !std::filesystem::exists(dir + "/three_peaks.off")) GTEST_SKIP() << "libcgal-demo not installed";
  const TriMesh m = read_mesh(dir + "/three_peaks.off");
  const ArapResult one = arap_solve(m, from(ArapStart::OneFactor)), lscm = arap_solve(m, from(ArapStart::Lscm));
  ASSERT_TRUE(one.converged);
  ASSERT_TRUE(lscm.converged);
  EXPECT_NEAR(one.energy.back(), lscm.energy.back(), 1e-5 * lscm.energy.back());  // measured: 0.221700 both
  EXPECT_LT(one.iterations, lscm.iterations / 2);                                 // measured: 21 against 105
  const DistortionSummary a = summarize_distortion(assembled_mesh(flatten_arap(m, from(ArapStart::OneFactor))));
  const DistortionSummary b = summarize_distortion(assembled_mesh(flatten_arap(m, from(ArapStart::Lscm))));
  EXPECT_EQ(a.flipped, 0);
  EXPECT_EQ(b.flipped, 0);
  EXPECT_NEAR(a.isometric.mean, b.isometric.mean, 0.01 * b.isometric.mean);  // measured 1.8936 and 1.8940
}

TEST(ArapStart, TheDefaultStartsFlatMeshesFromLscmAndNeverFoldsMoreThanIt) {
  // A developable grid is intrinsically flat: LSCM is its development, ARAP stops at once.
  const TriMesh cyl = open_grid_mesh(sample_grid(*make_builtin_surface("cylinder"), 33, 9));
  const ArapResult flat = arap_solve(cyl), flat_lscm = arap_solve(cyl, from(ArapStart::Lscm));
  EXPECT_EQ(flat.start, ArapStart::Lscm);
  EXPECT_FALSE(flat.fell_back);
  EXPECT_EQ(flat.energy, flat_lscm.energy);
  // No iteration: the LSCM start, whatever the rule (the option's documented meaning).
  const TriMesh hemi = open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), 9, 9));
  ArapOptions none;
  none.max_iterations = 0;
  EXPECT_EQ(arap_solve(hemi, none).start, ArapStart::Lscm);
  // Discs of libcgal-demo on which ARAP folds: the default ends with the fewer flipped triangles
  // of the two starts, and has run the LSCM start whenever the one-factor result folded.
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo not installed";
  int tried = 0;
  for (const char* name : {"corner_with_sharp_edge.off", "corner_tris_with_hole.off", "corner_with_hole.off"}) {
    if (!std::filesystem::exists(dir + "/" + name)) continue;
    const TriMesh m = read_mesh(dir + "/" + name);
    auto flips = [&](ArapStart s) { return summarize_distortion(assembled_mesh(flatten_arap(m, from(s)))).flipped; };
    const int f_one = flips(ArapStart::OneFactor), f_lscm = flips(ArapStart::Lscm),
              f_auto = flips(ArapStart::Automatic);
    const ArapResult r = arap_solve(m);
    EXPECT_EQ(f_auto, std::min(f_one, f_lscm)) << name;
    EXPECT_EQ(r.fell_back, f_one > 0) << name;
    EXPECT_GT(f_lscm, 0) << name;  // the case the fallback is for: measured 8, 2 and 1
    ++tried;
  }
  EXPECT_GT(tried, 0);
}

}  // namespace
}  // namespace unfurl
