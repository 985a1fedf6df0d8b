#include "core/analysis/scalar_fields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/torus.h"

namespace unfurl {
namespace {

struct Flattened {
  SampledGrid grid;
  SurfacePtr surface;
  Flattening flat;
  FieldSource source() const { return {&flat, &grid, surface.get()}; }
};

Flattened flatten(const SurfacePtr& s, int nu, int nv, const std::string& method) {
  Flattened f{sample_grid(*s, nu, nv), s, {}};
  f.flat = flatten_grid(f.grid, method);
  return f;
}

TEST(ScalarFields, DevelopedCylinderIsUndistortedAndParabolic) {
  const Flattened c = flatten(make_builtin_surface("cylinder"), 25, 9, "geodesic");
  const FieldSource src = c.source();
  const Eigen::VectorXd conformal = compute_field("conformal", src), area = compute_field("area", src);
  ASSERT_EQ(conformal.size(), assembled_mesh(c.flat).num_faces());
  EXPECT_NEAR(conformal.maxCoeff(), 1, 1e-9);
  EXPECT_NEAR(area.cwiseAbs().maxCoeff(), 0, 1e-9);
  EXPECT_NEAR(compute_field("edge_error", src).maxCoeff(), 0, 1e-9);
  EXPECT_EQ(compute_field("flipped", src).sum(), 0);
  const Eigen::VectorXd K = compute_field("gauss", src), cls = compute_field("point_class", src);
  ASSERT_EQ(K.size(), assembled_mesh(c.flat).num_vertices());
  EXPECT_NEAR(K.cwiseAbs().maxCoeff(), 0, 1e-15);
  EXPECT_EQ(cls.cwiseAbs().maxCoeff(), 0);  // parabolic everywhere (Theorem 1)
  EXPECT_NEAR(compute_field("mean", src).cwiseAbs().minCoeff(), 1 / (2 * 50.0), 1e-12);
}

// UVs of arbitrary scale (uv_scale_is_physical false) are measured after the report's area
// normalisation; physical ones as they are.
TEST(ScalarFields, ArbitraryScaleMethodsAreMeasuredAfterAreaNormalisation) {
  Flattened c = flatten(make_builtin_surface("cylinder"), 25, 9, "geodesic");
  for (Chart& ch : c.flat.charts) {  // the whole layout scaled by 0.01
    ch.mesh.UV *= 0.01;
    ch.placement.translation *= 0.01;
  }
  EXPECT_NEAR(compute_field("area", c.source()).mean(), std::log2(1e-4), 1e-9);
  c.flat.uv_scale_is_physical = false;
  EXPECT_NEAR(compute_field("area", c.source()).cwiseAbs().maxCoeff(), 0, 1e-9);
  EXPECT_NEAR(compute_field("edge_error", c.source()).maxCoeff(), 0, 1e-9);
}

TEST(ScalarFields, TorusHasEllipticOuterAndHyperbolicInnerPoints) {
  const Flattened t = flatten(make_torus({}), 33, 33, "catmull");
  const Eigen::VectorXd K = compute_field("gauss", t.source()), cls = compute_field("point_class", t.source());
  int elliptic = 0, hyperbolic = 0;
  for (Eigen::Index v = 0; v < K.size(); ++v) {
    if (std::abs(K[v]) < 1e-12) continue;  // the parabolic circles
    EXPECT_EQ(cls[v], K[v] > 0 ? 1.0 : -1.0) << v;
    (K[v] > 0 ? elliptic : hyperbolic)++;
  }
  EXPECT_GT(elliptic, 100);
  EXPECT_GT(hyperbolic, 100);
}

TEST(ScalarFields, HemisphereIsEllipticEverywhereWithKOneOverRSquared) {
  const Flattened h = flatten(make_builtin_surface("hemisphere"), 17, 17, "relax");
  const Eigen::VectorXd K = compute_field("gauss", h.source());
  EXPECT_NEAR(K.minCoeff(), 1 / 2500.0, 1e-12);
  EXPECT_NEAR(K.maxCoeff(), 1 / 2500.0, 1e-12);
  EXPECT_EQ(compute_field("point_class", h.source()).minCoeff(), 1);
  const Eigen::VectorXd piece = compute_field("piece", h.source());
  EXPECT_EQ(piece.maxCoeff(), h.flat.num_pieces - 1);
  EXPECT_EQ(compute_field("cr", h.source()), h.flat.curve_error);
}

// Without the surface, vertex fields come from the mesh (src/core/geometry): on a torus mesh they
// approach the exact values at interior vertices and are NaN on no vertex (the torus is closed).
TEST(ScalarFields, MeshVertexFieldsAreDiscreteEstimatesCloseToTheExactOnes) {
  const Flattened t = flatten(make_torus({}), 49, 49, "catmull");
  const FieldSource mesh_only{&t.flat, nullptr, nullptr};
  for (const char* name : {"gauss", "mean", "k1", "k2"}) {
    const Eigen::VectorXd exact = compute_field(name, t.source()), mesh = compute_field(name, mesh_only);
    ASSERT_EQ(mesh.size(), exact.size());
    ASSERT_TRUE(mesh.allFinite()) << name;
    const double scale = exact.cwiseAbs().maxCoeff();
    EXPECT_LT((mesh - exact).cwiseAbs().maxCoeff(), 0.03 * scale) << name;
  }
  const Eigen::VectorXd cls = compute_field("point_class", mesh_only), exact = compute_field("point_class", t.source());
  EXPECT_GT((cls.array() == exact.array()).count(), 0.9 * cls.size());
  // A mesh with a boundary: its boundary vertices get NaN.
  const Flattened c = flatten(make_builtin_surface("cylinder"), 25, 9, "geodesic");
  const Eigen::VectorXd K = compute_field("gauss", FieldSource{&c.flat, nullptr, nullptr});
  EXPECT_EQ(K.array().isNaN().count(), 2 * 24);  // the two rim circles, 24 welded points each
}

TEST(ScalarFields, EveryFieldIsDocumentedAndMissingInputsAreNamed) {
  for (const FieldInfo& f : scalar_fields()) {
    EXPECT_FALSE(f.range.empty()) << f.name;
    EXPECT_FALSE(f.doc.empty()) << f.name;
    EXPECT_TRUE(std::string(colormap_name(f.colormap)) ==
                (f.colormap == FieldColormap::diverging ? "diverging" : "viridis"))
        << f.name;
    EXPECT_EQ(&find_field(f.name), &f);
  }
  EXPECT_THROW(find_field("beauty"), InvalidInput);
  const Flattened c = flatten(make_builtin_surface("cone"), 17, 9, "catmull");
  const FieldSource mesh_only{&c.flat, nullptr, nullptr};
  EXPECT_THROW(compute_field("cr", mesh_only), InvalidInput);  // catmull has no per-curve error
  const std::vector<std::string> faces = available_fields(mesh_only, FieldLocation::face);
  EXPECT_EQ(std::count(faces.begin(), faces.end(), "cr"), 0);
  EXPECT_EQ(std::count(faces.begin(), faces.end(), "conformal"), 1);
  EXPECT_EQ(available_fields(mesh_only, FieldLocation::vertex).size(), 5u);
  EXPECT_EQ(available_fields(c.source(), FieldLocation::vertex).size(), 5u);
  for (const std::string& n : faces)
    EXPECT_EQ(compute_field(n, mesh_only).size(), assembled_mesh(c.flat).num_faces()) << n;
}

}  // namespace
}  // namespace unfurl
