#include "core/geometry/mesh_curvature.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "core/geometry/sampled_mesh.h"
#include "core/geometry/shape_operator.h"
#include "core/geometry/voronoi_area.h"
#include "core/mesh/topology.h"
#include "core/surface/builtin_surfaces.h"
#include "support/small_meshes.h"

namespace unfurl {
namespace {

using test::SampledMesh;
constexpr double kPi = std::numbers::pi;

struct Errors {
  double K, H, k1, k2;
};

// Max errors of angle-defect K, cotangent H and Algorithm 1's k1, k2 over the vertices `keep`
// selects, on the (nu-1) r + 1 by (nv-1) r + 1 grid, optionally jittered.
Errors curvature_errors(const SurfacePtr& s, int nu, int nv, int r, const std::function<bool(double, double)>& keep,
                        double jitter = 0) {
  SampledMesh m = test::sample_mesh(s, (nu - 1) * r + 1, (nv - 1) * r + 1);
  if (jitter > 0) test::jitter_parameters(m, jitter, 20240 + static_cast<unsigned>(r));
  const test::ExactCurvature ex = test::exact_curvature(m);
  const std::vector<int> sel = test::select_vertices(m, keep);
  EXPECT_GT(sel.size(), 100u);
  const MeshCurvatureResult c = mesh_curvature(m.mesh);
  const ShapeOperatorResult so = shape_operator(m.mesh);
  for (int i : sel) EXPECT_FALSE(c.boundary[static_cast<size_t>(i)]);
  return {test::max_error(c.K, ex.K, sel), test::max_error(c.H, ex.H, sel), test::max_error(so.k1, ex.k1, sel),
          test::max_error(so.k2, ex.k2, sel)};
}

// Three resolutions h, h/2, h/4: each error shrinks by at least `ratio` per halving.
void expect_convergence(const std::array<Errors, 3>& e, double ratio_KH, double ratio_k) {
  for (int r = 0; r < 2; ++r) {
    EXPECT_GT(e[r].K / e[r + 1].K, ratio_KH) << "K, step " << r;
    EXPECT_GT(e[r].H / e[r + 1].H, ratio_KH) << "H, step " << r;
    EXPECT_GT(e[r].k1 / e[r + 1].k1, ratio_k) << "k1, step " << r;
    EXPECT_GT(e[r].k2 / e[r + 1].k2, ratio_k) << "k2, step " << r;
  }
}

std::array<Errors, 3> three_resolutions(const SurfacePtr& s, int nu, int nv,
                                        const std::function<bool(double, double)>& keep) {
  return {curvature_errors(s, nu, nv, 1, keep), curvature_errors(s, nu, nv, 2, keep),
          curvature_errors(s, nu, nv, 4, keep)};
}

TEST(MeshCurvature, AngleDefectsSumToTwoPiTimesEulerCharacteristic) {
  // Discrete Gauss-Bonnet, with pi - sum of angles on the boundary: exact for any mesh.
  for (const TriMesh& m : {test::tetrahedron(), test::torus(7, 5), test::grid_disc(4), test::unit_square()}) {
    const MeshCurvatureResult c = mesh_curvature(m);
    EXPECT_NEAR(c.angle_defect.sum(), 2 * kPi * euler_characteristic(m), 1e-12);
  }
  SampledMesh torus = test::sample_mesh(make_builtin_surface("torus"), 33, 17);
  test::jitter_parameters(torus, 0.3, 5);
  EXPECT_NEAR(mesh_curvature(torus.mesh).angle_defect.sum(), 0, 1e-10);
}

TEST(MeshCurvature, FlatGridHasZeroCurvatureInsideAndMarksTheBoundary) {
  const TriMesh m = test::grid_disc(4);
  const MeshCurvatureResult c = mesh_curvature(m);
  int boundary = 0;
  for (int i = 0; i < m.num_vertices(); ++i) {
    const bool on_boundary = m.V(i, 0) == 0 || m.V(i, 0) == 1 || m.V(i, 1) == 0 || m.V(i, 1) == 1;
    EXPECT_EQ(c.boundary[static_cast<size_t>(i)], on_boundary);
    boundary += on_boundary;
    if (!on_boundary) {
      EXPECT_NEAR(c.K[i], 0, 1e-12);
      EXPECT_NEAR(c.H[i], 0, 1e-12);
    }
  }
  EXPECT_EQ(boundary, 16);
  // Corners of the square turn by pi/2 (pi - pi/2), straight boundary vertices by 0.
  EXPECT_NEAR(c.angle_defect[0], kPi / 2, 1e-12);
}

TEST(MeshCurvature, MixedVoronoiAreasTileTheSurfaceEvenWithObtuseTriangles) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 4, 0, 0, 2, 0.3, 0, 2, -3, 0.5;  // face 0 is obtuse at vertex 2
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 1, 0, 3;
  const VoronoiAreas a = mixed_voronoi_areas(m);
  EXPECT_NEAR(a.corner(0, 2), 0.5 * 0.6, 1e-12);  // half of the obtuse triangle's area 0.6
  EXPECT_NEAR(a.corner(0, 0), 0.25 * 0.6, 1e-12);
  double total = 0;
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d p0 = m.V.row(m.F(f, 0)), p1 = m.V.row(m.F(f, 1)), p2 = m.V.row(m.F(f, 2));
    total += 0.5 * (p1 - p0).cross(p2 - p0).norm();
  }
  EXPECT_NEAR(a.vertex.sum(), total, 1e-12);
  EXPECT_NEAR(a.corner.sum(), total, 1e-12);
}

TEST(MeshCurvature, ConvergesAtSecondOrderOnSphereAwayFromThePoles) {
  // Valence-6 grids from a smooth parameterisation: angle defect and cotangent H converge at O(h^2).
  // Algorithm 1 with Max's normals is exact on any sphere mesh (checked below), so only K and H trend.
  const auto keep = [](double, double v) { return std::abs(v) < kPi / 3; };
  const SurfacePtr s = make_builtin_surface("sphere");
  const std::array<Errors, 3> e = three_resolutions(s, 41, 21, keep);
  for (int r = 0; r < 2; ++r) {
    EXPECT_GT(e[r].K / e[r + 1].K, 3.2);
    EXPECT_GT(e[r].H / e[r + 1].H, 3.2);
  }
  EXPECT_LT(e[0].K, 0.01 / (50.0 * 50.0));  // 1 % of K = 1/R^2 on the coarsest grid
  EXPECT_LT(e[2].k1, 1e-8);
  EXPECT_LT(e[2].k2, 1e-8);
}

TEST(MeshCurvature, ConvergesAtSecondOrderOnTorus) {
  const std::array<Errors, 3> e =
      three_resolutions(make_builtin_surface("torus"), 41, 21, [](double, double) { return true; });
  expect_convergence(e, 3.5, 3.5);
  EXPECT_LT(e[2].K, 1e-3 * 1.25e-3);  // 0.1 % of max |K| = 1/(rho (R - rho)) = 1/(20 * 40)
  EXPECT_LT(e[2].k1, 1e-3 * 0.05);    // 0.1 % of 1/rho
}

TEST(MeshCurvature, ConvergesOnLandscapeInterior) {
  // Sharp Gaussian peaks: still pre-asymptotic at these sizes, so the required rates are lower.
  const std::array<Errors, 3> e = three_resolutions(make_builtin_surface("landscape"), 61, 61, [](double u, double v) {
    return std::abs(u) < 80 && std::abs(v) < 80;
  });
  expect_convergence(e, 2.5, 1.7);
}

TEST(MeshCurvature, ReproducesCylinderOnEveryResolution) {
  // Grid vertices of a cylinder: each vertex star is symmetric, so all estimates are exact
  // (K = 0, H = -1/(2R), k = (0, -1/R)) up to rounding at every resolution.
  const auto keep = [](double, double v) { return v > 24 && v < 96; };
  for (int r : {1, 2, 4}) {
    const Errors e = curvature_errors(make_builtin_surface("cylinder"), 41, 11, r, keep);
    EXPECT_LT(e.K, 1e-12);
    EXPECT_LT(e.H, 1e-12);
    EXPECT_LT(e.k1, 1e-12);
    EXPECT_LT(e.k2, 1e-12);
  }
}

TEST(MeshCurvature, StaysCloseUnderTangentialJitter) {
  // Each inner vertex slides along the surface by up to 10 % of the grid step in u and v (seeded).
  // Angles and Voronoi areas then change by O(jitter) relative to each other; the mesh stays as
  // irregular when refined, so the pointwise error of angle defect and cotangent H does not vanish
  // with h (Xu 2006; Hildebrandt et al. 2006) but stays bounded: measured 13 % of |K| and |H| on the
  // sphere and 9 % on the torus; asserted below 20 %, and not growing with refinement. Algorithm 1
  // averages a least-squares fit over each vertex's faces and stays within 4 % of max |k| (6 %
  // asserted). Gauss-Bonnet holds exactly, so the errors oscillate around the exact values.
  const double jitter = 0.1;
  struct Case {
    const char* name;
    int nu, nv;
    double maxK, maxH, maxk;
    std::function<bool(double, double)> keep;
  };
  const Case cases[] = {
      {"sphere", 41, 21, 1 / 2500.0, 1 / 50.0, 1 / 50.0, [](double, double v) { return std::abs(v) < kPi / 3; }},
      {"torus", 41, 21, 1 / 800.0, 0.5 * (1 / 20.0 + 1 / 80.0), 1 / 20.0, [](double, double) { return true; }},
  };
  for (const Case& c : cases) {
    std::array<Errors, 3> e;
    for (int k = 0; k < 3; ++k)
      e[k] = curvature_errors(make_builtin_surface(c.name), c.nu, c.nv, 1 << k, c.keep, jitter);
    for (int k = 0; k < 3; ++k) {
      EXPECT_LT(e[k].K, 0.2 * c.maxK) << c.name << " resolution " << k;
      EXPECT_LT(e[k].H, 0.2 * c.maxH) << c.name << " resolution " << k;
      EXPECT_LT(e[k].k1, 0.06 * c.maxk) << c.name << " resolution " << k;
      EXPECT_LT(e[k].k2, 0.06 * c.maxk) << c.name << " resolution " << k;
    }
    EXPECT_LT(e[2].K, 1.5 * e[0].K) << c.name;
    EXPECT_LT(e[2].H, 1.5 * e[0].H) << c.name;
    // The jitter is what costs accuracy: without it the same grids are far more accurate.
    const Errors clean = curvature_errors(make_builtin_surface(c.name), c.nu, c.nv, 4, c.keep);
    EXPECT_LT(clean.H * 10, e[2].H) << c.name;
  }
}

TEST(MeshCurvature, RejectsBadMeshes) {
  TriMesh m = test::tetrahedron();
  m.F(1, 2) = 9;
  EXPECT_THROW(mesh_curvature(m), InvalidInput);
  m = test::tetrahedron();
  m.V(0, 1) = std::nan("");
  EXPECT_THROW(mesh_curvature(m), InvalidInput);
  m = test::tetrahedron();
  m.V.row(1) = m.V.row(0);  // faces at vertices 0 and 1 collapse
  EXPECT_THROW(mesh_curvature(m), InvalidInput);
  m = test::tetrahedron();
  m.F(0, 1) = m.F(0, 0);
  EXPECT_THROW(mesh_curvature(m), InvalidInput);
  EXPECT_THROW(mesh_curvature(TriMesh{}), InvalidInput);
  try {
    mesh_curvature(TriMesh{});
  } catch (const InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()).rfind("mesh_curvature: ", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace unfurl
