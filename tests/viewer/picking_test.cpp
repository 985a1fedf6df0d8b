#include "picking.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec4.hpp>
#include <numbers>

#include "core/error.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;

// A planar grid M_ij = (10 i, 10 j, 0), normals +z.
SampledGrid plane_grid(int nu, int nv) {
  SampledGrid g;
  g.nu = nu;
  g.nv = nv;
  g.u = Eigen::VectorXd::LinSpaced(nu, 0, nu - 1);
  g.v = Eigen::VectorXd::LinSpaced(nv, 0, nv - 1);
  g.M.resize(nu * nv, 3);
  g.N.resize(nu * nv, 3);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      g.M.row(g.index(i, j)) << 10.0 * i, 10.0 * j, 0.0;
      g.N.row(g.index(i, j)) << 0.0, 0.0, 1.0;
    }
  return g;
}

Ray down_at(double x, double y) { return Ray{glm::dvec3(x, y, 100.0), glm::dvec3(0, 0, -1)}; }

TEST(CameraRay, CentrePixelLooksAlongTheViewDirectionAndTopEdgeAtHalfTheFieldOfView) {
  render::OrbitCamera cam;
  cam.target = {1, 2, 3};
  cam.distance = 50;
  cam.yaw = 0.3;
  cam.pitch = 0.2;
  const Ray centre = camera_ray(cam, 320, 240, 640, 480);
  EXPECT_NEAR(glm::length(centre.origin - cam.eye()), 0.0, 1e-12);
  EXPECT_NEAR(glm::dot(centre.dir, cam.forward()), 1.0, 1e-12);
  const Ray top = camera_ray(cam, 320, 0, 640, 480);
  EXPECT_NEAR(std::acos(glm::dot(top.dir, cam.forward())), 0.5 * cam.fov_y, 1e-9);
  EXPECT_GT(glm::dot(top.dir, cam.up()), 0.0);  // y = 0 is the top of the viewport
  const Ray right = camera_ray(cam, 640, 240, 640, 480);
  EXPECT_GT(glm::dot(right.dir, cam.right()), 0.0);
}

TEST(CameraRay, RayThroughTheProjectedPixelOfAPointPassesThroughThePoint) {
  render::OrbitCamera cam;
  cam.target = {0, 0, 0};
  cam.distance = 200;
  cam.yaw = -0.9;
  cam.pitch = 0.45;
  const double w = 800, h = 500;
  const glm::dvec3 p(12, -7, 20);
  const glm::vec4 clip = cam.projection_matrix(w / h) * cam.view_matrix() * glm::vec4(12, -7, 20, 1);
  const double ndc_x = clip.x / clip.w, ndc_y = clip.y / clip.w;
  const double px = (ndc_x + 1) * 0.5 * w, py = (1 - ndc_y) * 0.5 * h;
  const Ray r = camera_ray(cam, px, py, w, h);
  const glm::dvec3 to_p = p - r.origin;
  const double off_ray = glm::length(to_p - glm::dot(to_p, r.dir) * r.dir);
  EXPECT_LT(off_ray, 1e-3);  // float matrices of the renderer
}

TEST(IntersectTriangle, GivesDistanceAndBarycentricsAndMissesOutside) {
  const glm::dvec3 a(0, 0, 0), b(10, 0, 0), c(0, 10, 0);
  const auto hit = intersect_triangle(down_at(2, 3), a, b, c);
  ASSERT_TRUE(hit);
  EXPECT_NEAR((*hit)[0], 100.0, 1e-12);
  EXPECT_NEAR((*hit)[1], 0.2, 1e-12);
  EXPECT_NEAR((*hit)[2], 0.3, 1e-12);
  EXPECT_FALSE(intersect_triangle(down_at(6, 6), a, b, c));
  EXPECT_FALSE(intersect_triangle(Ray{glm::dvec3(2, 3, 100), glm::dvec3(0, 0, 1)}, a, b, c));  // behind
  EXPECT_FALSE(intersect_triangle(Ray{glm::dvec3(-5, 1, 0), glm::dvec3(1, 0, 0)}, a, b, c));   // in plane
}

TEST(PickGrid, HitGivesFractionalIndicesAndTheNearerIsoparametric) {
  const SampledGrid g = plane_grid(6, 8);
  const auto hit = pick_grid(g, down_at(23, 41));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->i, 2.3, 1e-9);
  EXPECT_NEAR(hit->j, 4.1, 1e-9);
  const InitialCurve c = nearest_isoparametric(*hit, g);
  EXPECT_EQ(c.family, Family::V);  // 0.1 from v_4, 0.3 from u_2
  EXPECT_EQ(c.index, 4);
  const InitialCurve d = nearest_isoparametric(*pick_grid(g, down_at(31, 47.5)), g);
  EXPECT_EQ(d.family, Family::U);
  EXPECT_EQ(d.index, 3);
  EXPECT_FALSE(pick_grid(g, down_at(-1, 5)));
}

TEST(PickGrid, TakesTheNearestOfTheTwoSidesOfASphere) {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere", {{"radius", 50}}), 33, 17);
  const Ray r{glm::dvec3(200, 0.3, 0.2), glm::dvec3(-1, 0, 0)};
  const auto hit = pick_grid(g, r);
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->t, 150.0, 1.0);  // the front at x ~ 50 (chords are inside the sphere), not the back at -50
}

TEST(CurveSegments, FollowTheGridAndLeaveOutCollapsedChords) {
  const SampledGrid g = plane_grid(6, 8);
  const auto u = curve_segments(g, InitialCurve{Family::U, 2, 0, -1});
  ASSERT_EQ(u.size(), 7u);
  EXPECT_EQ(u[0][0], Eigen::Vector3d(20, 0, 0));
  EXPECT_EQ(u[6][1], Eigen::Vector3d(20, 70, 0));
  EXPECT_EQ(curve_segments(g, InitialCurve{Family::V, 3, 1, 3}).size(), 2u);
  EXPECT_THROW(curve_segments(g, InitialCurve{Family::U, 6, 0, -1}), InvalidInput);
  // On a sphere the v = const row at a pole is one point: no segment.
  const SampledGrid s = sample_grid(*make_builtin_surface("sphere"), 33, 17);
  EXPECT_TRUE(curve_segments(s, InitialCurve{Family::V, 0, 0, -1}).empty());
  EXPECT_EQ(curve_segments(s, InitialCurve{Family::U, 5, 0, -1}).size(), 16u);
}

}  // namespace
}  // namespace unfurl::viewer
