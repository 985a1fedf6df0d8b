#include "heat_fields.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::viewer {
namespace {

TEST(HeatFields, ADevelopedCylinderKeepsAreaAndAnglesEverywhere) {
  const SurfacePtr s = make_builtin_surface("cylinder");
  const SampledGrid g = sample_grid(*s, 25, 13);
  const Flattening f = flatten_grid(g, "geodesic");
  const HeatValues area = compute_heat_field("area", f, &g, s.get());
  ASSERT_EQ(area.values.size(), assembled_mesh(f).num_faces());
  EXPECT_FALSE(area.per_vertex);
  EXPECT_EQ(area.info->colormap, FieldColormap::diverging);
  EXPECT_LT(area.values.cwiseAbs().maxCoeff(), 1e-6);
  const HeatValues conf = compute_heat_field("conformal", f, &g, s.get());
  EXPECT_LT((conf.values.array() - 1.0).abs().maxCoeff(), 1e-6);
  const HeatValues cr = compute_heat_field("cr", f, &g, s.get());
  EXPECT_LT(cr.values.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(HeatFields, GaussianCurvatureIsPerVertexAndOneOverRSquaredOnASphere) {
  const SurfacePtr s = make_builtin_surface("sphere", {{"radius", 40}});
  const SampledGrid g = sample_grid(*s, 33, 17);
  const Flattening f = flatten_grid(g, "geodesic");
  const HeatValues k = compute_heat_field("gauss", f, &g, s.get());
  EXPECT_TRUE(k.per_vertex);
  ASSERT_EQ(k.values.size(), assembled_mesh(f).num_vertices());
  int finite = 0;
  for (Eigen::Index v = 0; v < k.values.size(); ++v) {
    if (!std::isfinite(k.values[v])) continue;  // the poles may be singular points of the parametrisation
    ++finite;
    EXPECT_NEAR(k.values[v], 1.0 / 1600.0, 1e-9) << v;
  }
  EXPECT_GE(finite, k.values.size() - 2);
}

TEST(HeatFields, MissingInputsThrowNamingTheField) {
  const SampledGrid g = sample_grid(*make_builtin_surface("cone"), 9, 5);
  const Flattening catmull = flatten_grid(g, "catmull");
  EXPECT_THROW(compute_heat_field("cr", catmull, &g, nullptr), InvalidInput);
  EXPECT_THROW(compute_heat_field("beauty", catmull, &g, nullptr), InvalidInput);
  const HeatValues pc = compute_heat_field("point_class", catmull, &g, make_builtin_surface("cone").get());
  ASSERT_TRUE(pc.info->fixed_range);  // categorical: a fixed [-1, 1] range
  EXPECT_EQ(pc.info->fixed_range->first, -1);
  EXPECT_TRUE(pc.per_vertex);
}

}  // namespace
}  // namespace unfurl::viewer
