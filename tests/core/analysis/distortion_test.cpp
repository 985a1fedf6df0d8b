#include "core/analysis/distortion.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <random>

#include "core/error.h"

namespace unfurl {
namespace {

// A 4x3 grid of unit squares in the plane z = 0, UV equal to (x, y) mapped by `map`.
TriMesh planar_grid(const Eigen::Matrix2d& map) {
  TriMesh m;
  const int nx = 5, ny = 4;
  m.V.resize(nx * ny, 3);
  m.UV.resize(nx * ny, 2);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      m.V.row(i * ny + j) << i, j, 0;
      m.UV.row(i * ny + j) = (map * Eigen::Vector2d(i, j)).transpose();
    }
  m.F.resize(2 * (nx - 1) * (ny - 1), 3);
  int f = 0;
  for (int i = 1; i < nx; ++i)
    for (int j = 1; j < ny; ++j) {
      const int a = (i - 1) * ny + j - 1, b = i * ny + j - 1, c = (i - 1) * ny + j, d = i * ny + j;
      m.F.row(f++) << a, b, c;
      m.F.row(f++) << c, b, d;
    }
  m.FUV = m.F;
  return m;
}

TEST(Svd2, MatchesEigenJacobiSvdOnRandomMatrices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> N(0, 1);
  for (int k = 0; k < 200; ++k) {
    Eigen::Matrix2d f;
    f << N(rng), N(rng), N(rng), N(rng);
    const Svd2 s = svd2(f);
    Eigen::JacobiSVD<Eigen::Matrix2d> ref(f);
    EXPECT_NEAR(s.s1, ref.singularValues()[0], 1e-12);
    EXPECT_NEAR(std::abs(s.s2), ref.singularValues()[1], 1e-12);
    EXPECT_NEAR(s.s1 * s.s2, f.determinant(), 1e-12);
    // The major axis direction phi is where f stretches the unit circle most: |f^T (cos, sin)| = s1.
    const Eigen::Vector2d dir(std::cos(s.phi), std::sin(s.phi));
    EXPECT_NEAR((f.transpose() * dir).norm(), s.s1, 1e-10);
  }
}

TEST(Distortion, IdentityMapHasUnitFactorsAndIndices) {
  const TriMesh m = planar_grid(Eigen::Matrix2d::Identity());
  const DistortionSummary s = summarize_distortion(m);
  EXPECT_NEAR(s.min_dp, 1, 1e-14);
  EXPECT_NEAR(s.max_dq, 1, 1e-14);
  EXPECT_NEAR(s.homogeneity_p, 1, 1e-14);
  EXPECT_NEAR(s.homogeneity_q, 1, 1e-14);
  EXPECT_NEAR(s.homogeneity, 1, 1e-14);
  EXPECT_NEAR(s.aspect_ratio, 1, 1e-14);
  EXPECT_NEAR(s.conformal.max, 1, 1e-14);
  EXPECT_NEAR(s.area.max, 1, 1e-14);
  EXPECT_NEAR(s.isometric.max, 1, 1e-14);
  EXPECT_NEAR(s.symmetric_dirichlet.mean, 4, 1e-13);
  EXPECT_NEAR(s.edge_length_error.max, 0, 1e-14);
  EXPECT_EQ(s.flipped, 0);
  EXPECT_EQ(s.degenerate, 0);
  EXPECT_NEAR(s.area3d, 12, 1e-12);
}

TEST(Distortion, AnisotropicScaleGivesItsFactors) {
  Eigen::Matrix2d S;
  S << 2, 0, 0, 0.5;
  const Eigen::Matrix2d R = Eigen::Rotation2Dd(0.3).toRotationMatrix();
  const TriMesh m = planar_grid(R * S);
  const AffineDistortion d = affine_distortion(m);
  for (int t = 0; t < m.num_faces(); ++t) {
    EXPECT_NEAR(d.dp[t], 2, 1e-12);
    EXPECT_NEAR(d.dq[t], 0.5, 1e-12);
    EXPECT_NEAR(std::remainder(d.phi[t] - 0.3, M_PI), 0, 1e-12);  // major axis along R's x axis
  }
  const DistortionSummary s = summarize_distortion(m);
  EXPECT_NEAR(s.homogeneity, 1, 1e-12);
  EXPECT_NEAR(s.aspect_ratio, 4, 1e-12);  // r = min d_p / max d_q
  EXPECT_NEAR(s.conformal.mean, 4, 1e-12);
  EXPECT_NEAR(s.isometric.mean, 2, 1e-12);
  EXPECT_NEAR(s.area.mean, 1, 1e-12);
}

TEST(Distortion, MirroredImageIsCountedAsFlipped) {
  Eigen::Matrix2d mirror;
  mirror << 1, 0, 0, -1;
  const TriMesh m = planar_grid(mirror);
  const DistortionSummary s = summarize_distortion(m);
  EXPECT_EQ(s.flipped, m.num_faces());
  EXPECT_NEAR(s.conformal.max, 1, 1e-14);  // a mirror is still an isometry in size
  TriMesh one = planar_grid(Eigen::Matrix2d::Identity());
  one.UV.row(one.FUV(0, 0)) << 2, 2;  // fold one corner over
  EXPECT_GE(summarize_distortion(one).flipped, 1);
}

TEST(Distortion, AreaNormalisationScalesFlatAreaToSurfaceArea) {
  const TriMesh m = planar_grid(3 * Eigen::Matrix2d::Identity());
  EXPECT_NEAR(area_normalising_scale(m), 1.0 / 3, 1e-14);
  const DistortionSummary raw = summarize_distortion(m);
  EXPECT_NEAR(raw.min_dp, 3, 1e-12);
  const DistortionSummary norm = summarize_distortion(m, {.normalise_area = true});
  EXPECT_NEAR(norm.min_dp, 1, 1e-12);
  EXPECT_NEAR(norm.area_flat, norm.area3d, 1e-10);
  EXPECT_EQ(norm.scale_rule, "area-normalised");
  EXPECT_NEAR(norm.uv_scale, 1.0 / 3, 1e-14);
}

TEST(Distortion, DegenerateTrianglesAreCountedNotMeasured) {
  TriMesh m = planar_grid(Eigen::Matrix2d::Identity());
  m.V.row(m.F(0, 1)) = m.V.row(m.F(0, 0));  // collapses the first triangle (and bends its neighbours)
  const AffineDistortion d = affine_distortion(m);
  EXPECT_EQ(d.flag[0], 2);
  const DistortionSummary s = summarize_distortion(m);
  EXPECT_GE(s.degenerate, 1);
  EXPECT_TRUE(std::isfinite(s.conformal.mean));
  EXPECT_TRUE(std::isfinite(s.symmetric_dirichlet.max));
}

TEST(Distortion, MeshWithoutUvIsRejected) {
  TriMesh m = planar_grid(Eigen::Matrix2d::Identity());
  m.UV.resize(0, 2);
  m.FUV.resize(0, 3);
  EXPECT_THROW(summarize_distortion(m), InvalidInput);
}

// Two pieces of one plane: piece 0 keeps its size, piece 1 (its own texture coordinates) is
// doubled. Each piece's summary sees only its own triangles; the whole sees both.
TEST(Distortion, EachPieceIsSummarisedAlone) {
  TriMesh m = planar_grid(Eigen::Matrix2d::Identity());
  const Eigen::Index nuv = m.UV.rows();
  m.UV.conservativeResize(2 * nuv, 2);
  m.UV.bottomRows(nuv) = 2.0 * m.UV.topRows(nuv);
  Eigen::VectorXi piece(m.num_faces());
  for (int t = 0; t < m.num_faces(); ++t) {
    piece[t] = t % 3 == 0 ? 1 : 0;
    if (piece[t] == 1) m.FUV.row(t).array() += static_cast<int>(nuv);
  }
  const std::vector<DistortionSummary> s = summarize_pieces(m, piece, 2);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].triangles + s[1].triangles, m.num_faces());
  EXPECT_EQ(s[1].triangles, (m.num_faces() + 2) / 3);
  EXPECT_NEAR(s[0].max_dp, 1, 1e-12);
  EXPECT_NEAR(s[0].min_dq, 1, 1e-12);
  EXPECT_NEAR(s[1].min_dp, 2, 1e-12);
  EXPECT_NEAR(s[1].max_dq, 2, 1e-12);
  EXPECT_NEAR(s[1].area.mean, 4, 1e-12);
  const DistortionSummary whole = summarize_distortion(m);
  EXPECT_NEAR(whole.homogeneity, 0.25, 1e-12);
  // One global area-normalising scale for all pieces: their ratio stays 2.
  const std::vector<DistortionSummary> n = summarize_pieces(m, piece, 2, {.normalise_area = true});
  EXPECT_NEAR(n[1].max_dp / n[0].max_dp, 2, 1e-12);
  EXPECT_EQ(n[0].uv_scale, n[1].uv_scale);
  EXPECT_NE(n[0].uv_scale, 1.0);
  // A piece with no triangle has an empty summary; bad piece vectors are rejected.
  EXPECT_EQ(summarize_pieces(m, piece, 3)[2].triangles, 0);
  EXPECT_THROW(summarize_pieces(m, piece, 1), InvalidInput);
  EXPECT_THROW(summarize_pieces(m, Eigen::VectorXi::Zero(3), 1), InvalidInput);
}

}  // namespace
}  // namespace unfurl
