#include "core/flatten/grid/catmull.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/distortion.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/cylinder.h"

namespace unfurl {
namespace {

TEST(Catmull, MapsTheGridOntoARectangleOfMeanCurveLengths) {
  const SampledGrid g = sample_grid(*make_cylinder({10, 30, 360}), 33, 7);
  const MatrixX2d UV = catmull_uv(g);
  const double chord = 2 * 10 * std::sin(std::numbers::pi / 32);
  EXPECT_NEAR(UV(g.index(32, 6), 0), 32 * chord, 1e-12);
  EXPECT_NEAR(UV(g.index(32, 6), 1), 30, 1e-12);
  EXPECT_DOUBLE_EQ(UV(g.index(0, 0), 0), 0);
  const MatrixX2d unit = catmull_uv(g, {.physical_scale = false});
  EXPECT_DOUBLE_EQ(unit(g.index(32, 6), 0), 1);
  EXPECT_DOUBLE_EQ(unit(g.index(16, 3), 1), 0.5);
}

TEST(Catmull, IsAnIsometryOnTheCylinderToRoundingError) {
  const SampledGrid g = sample_grid(*make_cylinder({25, 60, 360}), 49, 13);
  const Flattening f = flatten_catmull(g);
  const TriMesh f_mesh = assembled_mesh(f);
  EXPECT_EQ(f.num_pieces, 1);
  EXPECT_EQ(f_mesh.num_faces(), grid_triangle_count(49, 13));
  const DistortionSummary s = summarize_distortion(f_mesh);
  EXPECT_NEAR(s.max_dp, 1, 1e-12);
  EXPECT_NEAR(s.min_dq, 1, 1e-12);
  EXPECT_LT(s.edge_length_error.max, 1e-12);
}

TEST(Catmull, DistortsTheHemisphereTowardsThePoles) {
  const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"max_latitude", 80}}), 33, 33);
  const Flattening f = flatten_catmull(g);
  const DistortionSummary s = summarize_distortion(assembled_mesh(f));
  EXPECT_GT(s.conformal.max, 3);  // parallels near latitude 80 are stretched about 1/cos(80)/(mean)
  EXPECT_LT(s.homogeneity, 0.5);
  EXPECT_EQ(s.flipped, 0);
}

}  // namespace
}  // namespace unfurl
