// One rule from a core field to its heat style and from a flattening to its seam lines, shared by
// the command line and the viewer.
#include "render/field_style.h"

#include <gtest/gtest.h>

#include "core/flatten/registry.h"
#include "core/mesh/topology.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::render {
namespace {

TEST(FieldStyle, SignedFieldsDivergeAboutZeroCategoricalOnesKeepTheirRange) {
  HeatStyle s;
  s.auto_range = true;
  apply_field_style(find_field("area"), s);
  EXPECT_EQ(s.colormap, ColormapKind::diverging);
  EXPECT_TRUE(s.rule.symmetric);
  EXPECT_TRUE(s.auto_range);
  EXPECT_EQ(s.title, find_field("area").legend);
  apply_field_style(find_field("conformal"), s);
  EXPECT_EQ(s.colormap, ColormapKind::viridis);
  EXPECT_FALSE(s.rule.symmetric);
  EXPECT_EQ(s.rule.lower_bound, 1.0);  // conformal distortion starts at its physical minimum
  EXPECT_TRUE(s.classes.empty());
  EXPECT_TRUE(s.auto_range);  // a user's range choice for a continuous field stays
  apply_field_style(find_field("point_class"), s);
  EXPECT_FALSE(s.auto_range);
  EXPECT_EQ(s.min, -1);
  EXPECT_EQ(s.max, 1);
  ASSERT_EQ(s.classes.size(), 3u);  // a discrete legend: hyperbolic, parabolic/planar, elliptic
  EXPECT_EQ(s.classes[0].name, "hyperbolic");
}

TEST(FieldStyle, SeamSegmentsAreTheSeamEdgesInThreeD) {
  const SampledGrid g = sample_grid(*make_builtin_surface("cylinder"), 13, 5);
  const Flattening f = flatten_grid(g, "geodesic");
  const TriMesh f_mesh = assembled_mesh(f);
  const MatrixX2i E = seam_edges(f_mesh);
  const std::vector<Segment3> s = seam_segments(f_mesh);
  ASSERT_EQ(s.size(), static_cast<size_t>(E.rows()));
  ASSERT_GT(s.size(), 0u);  // the periodic seam of the cylinder at least
  for (size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k][0], f_mesh.V.row(E(static_cast<Eigen::Index>(k), 0)).transpose());
    EXPECT_EQ(s[k][1], f_mesh.V.row(E(static_cast<Eigen::Index>(k), 1)).transpose());
  }
}

}  // namespace
}  // namespace unfurl::render
