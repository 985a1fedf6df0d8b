#include "core/surface/parametric_surface.h"

#include <gtest/gtest.h>

#include <random>

#include "core/surface/builtin_surfaces.h"
#include "core/surface/surface_normal.h"

namespace unfurl {
namespace {

// Every built-in surface: exact derivatives agree with central differences of the position at
// random interior points (seeded), and normals are unit length and orthogonal to x_u, x_v.
class EveryBuiltin : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBuiltin, DerivativesMatchFiniteDifferences) {
  const SurfacePtr s = make_builtin_surface(GetParam());
  const ParamDomain d = s->domain();
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> U(0.05, 0.95);
  const double hu = 1e-5 * (d.u1 - d.u0), hv = 1e-5 * (d.v1 - d.v0);
  for (int k = 0; k < 50; ++k) {
    const double u = d.u0 + U(rng) * (d.u1 - d.u0), v = d.v0 + U(rng) * (d.v1 - d.v0);
    const SurfaceDerivatives D = s->derivatives(u, v);
    const double scale = 1 + D.x.norm();
    auto P = [&](double a, double b) { return s->position(a, b); };
    EXPECT_LT((D.x - P(u, v)).norm(), 1e-12 * scale);
    EXPECT_LT((D.xu - (P(u + hu, v) - P(u - hu, v)) / (2 * hu)).norm(), 1e-5 * (1 + D.xu.norm()));
    EXPECT_LT((D.xv - (P(u, v + hv) - P(u, v - hv)) / (2 * hv)).norm(), 1e-5 * (1 + D.xv.norm()));
    const Eigen::Vector3d fuu = (P(u + hu, v) - 2 * P(u, v) + P(u - hu, v)) / (hu * hu);
    const Eigen::Vector3d fvv = (P(u, v + hv) - 2 * P(u, v) + P(u, v - hv)) / (hv * hv);
    const Eigen::Vector3d fuv = (P(u + hu, v + hv) - P(u + hu, v - hv) - P(u - hu, v + hv) + P(u - hu, v - hv)) /
                                (4 * hu * hv);
    // Second differences lose about half the digits: tolerance from roundoff eps * |x| / h^2.
    const double tol2 = 1e-16 * scale / (hu * hv) * 50 + 1e-4 * (1 + D.xuu.norm() + D.xvv.norm() + D.xuv.norm());
    EXPECT_LT((D.xuu - fuu).norm(), tol2) << GetParam() << " at " << u << "," << v;
    EXPECT_LT((D.xvv - fvv).norm(), tol2) << GetParam();
    EXPECT_LT((D.xuv - fuv).norm(), tol2) << GetParam();
    const Eigen::Vector3d n = unit_normal(*s, u, v);
    EXPECT_NEAR(n.norm(), 1.0, 1e-14);
    EXPECT_LT(std::abs(n.dot(D.xu)), 1e-10 * D.xu.norm());
    EXPECT_LT(std::abs(n.dot(D.xv)), 1e-10 * D.xv.norm());
  }
}

TEST_P(EveryBuiltin, NormalIsFiniteAndUnitEverywhereOnTheDomainBoundary) {
  const SurfacePtr s = make_builtin_surface(GetParam());
  const ParamDomain d = s->domain();
  for (int k = 0; k <= 20; ++k) {
    const double t = k / 20.0;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(d.u0, d.v0 + t * (d.v1 - d.v0)),
                                     Eigen::Vector2d(d.u1, d.v0 + t * (d.v1 - d.v0)),
                                     Eigen::Vector2d(d.u0 + t * (d.u1 - d.u0), d.v0),
                                     Eigen::Vector2d(d.u0 + t * (d.u1 - d.u0), d.v1)}) {
      const Eigen::Vector3d n = unit_normal(*s, p.x(), p.y());
      ASSERT_TRUE(n.allFinite()) << GetParam() << " at " << p.transpose();
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Surfaces, EveryBuiltin, ::testing::ValuesIn(builtin_surface_names()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace unfurl
