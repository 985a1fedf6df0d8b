#include "core/surface/formula/formula_surface.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>

#include "core/analysis/distortion.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/registry.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/formula/formula_parser.h"
#include "core/surface/fundamental_forms.h"
#include "core/surface/regular_samples.h"
#include "core/surface/sampled_grid.h"
#include "support/flat_fit.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

std::shared_ptr<const FormulaSurface> inline_surface(const std::string& text, const std::map<std::string, double>& p = {},
                                                     const std::optional<std::string>& domain = {}) {
  return make_formula_surface(parse_surface_formula(text, "--surface"), p, domain);
}

std::shared_ptr<const FormulaSurface> gallery(const std::string& stem, const std::map<std::string, double>& p = {}) {
  return make_formula_surface(read_surface_file(test::source_path("docs/gallery/" + stem + ".surface")), p);
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// Same samples, same normals, same fundamental forms and curvatures at every grid point.
void expect_same_surface(const ParametricSurface& a, const ParametricSurface& b, int nu, int nv) {
  const SampledGrid ga = sample_grid(a, nu, nv), gb = sample_grid(b, nu, nv);
  const double size = (ga.M.colwise().maxCoeff() - ga.M.colwise().minCoeff()).norm();
  EXPECT_LT((ga.M - gb.M).cwiseAbs().maxCoeff(), 1e-13 * size);
  EXPECT_LT((ga.N - gb.N).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(ga.domain.periodic_u, gb.domain.periodic_u);
  EXPECT_EQ(ga.domain.periodic_v, gb.domain.periodic_v);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const FundamentalForms fa = fundamental_forms(a, ga.u[i], ga.v[j]);
      const FundamentalForms fb = fundamental_forms(b, gb.u[i], gb.v[j]);
      const double K = gaussian_curvature(fa), H = mean_curvature(fa);
      EXPECT_NEAR(gaussian_curvature(fb), K, 1e-12 * std::max(std::abs(K), 1e-4)) << i << " " << j;
      EXPECT_NEAR(mean_curvature(fb), H, 1e-12 * std::max(std::abs(H), 1e-2)) << i << " " << j;
      EXPECT_NEAR(fb.E, fa.E, 1e-12 * fa.E);
      EXPECT_NEAR(fb.L, fa.L, 1e-12 * (std::abs(fa.L) + 1));
      EXPECT_NEAR(fb.M, fa.M, 1e-12 * (std::abs(fa.L) + 1));
    }
}

TEST(FormulaSurface, TheBuiltInConeWrittenAsAFormulaIsTheSameSurface) {
  const auto f = inline_surface(
      "H = 100; a = 30*pi/180; x = v*sin(a)*cos(u); y = v*sin(a)*sin(u); z = H - v*cos(a);"
      "domain = 0:2*pi, 0.1*H/cos(a):H/cos(a)");
  expect_same_surface(*make_builtin_surface("cone"), *f, 33, 11);
  EXPECT_TRUE(f->domain().periodic_u);
  EXPECT_FALSE(f->domain().periodic_v);
}

TEST(FormulaSurface, TheBuiltInSphereWrittenAsAFormulaIsTheSameSurface) {
  const auto f = inline_surface("R = 50; x = R*cos(v)*cos(u); y = R*cos(v)*sin(u); z = R*sin(v)",
                                {{"R", 40}}, "0:2*pi, -80*pi/180:80*pi/180");
  expect_same_surface(*make_builtin_surface("sphere", {{"radius", 40}, {"max_latitude", 80}}), *f, 33, 17);
}

TEST(FormulaSurface, ThePseudosphereHasKMinusOneOverRSquaredEverywhere) {
  for (double R : {40.0, 7.5}) {
    const auto s = gallery("pseudosphere", {{"R", R}});
    const auto [nu, nv] = s->default_grid();
    const SampledGrid g = sample_grid(*s, nu, nv);
    double worst = 0;
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j)
        worst = std::max(worst, std::abs(gaussian_curvature(fundamental_forms(*s, g.u[i], g.v[j])) * R * R + 1));
    EXPECT_LT(worst, 1e-10) << R;  // K R^2 = -1 to rounding
  }
}

TEST(FormulaSurface, HelicoidAndCatenoidHaveTheSameFirstFundamentalForm) {
  const auto h = gallery("helicoid"), c = gallery("catenoid");
  const SampledGrid g = sample_grid(*h, 25, 21);
  for (int i = 0; i < g.nu; ++i)
    for (int j = 0; j < g.nv; ++j) {
      const FundamentalForms a = fundamental_forms(*h, g.u[i], g.v[j]), b = fundamental_forms(*c, g.u[i], g.v[j]);
      EXPECT_NEAR(a.E, b.E, 1e-12 * a.E);
      EXPECT_NEAR(a.F, b.F, 1e-12 * a.E);
      EXPECT_NEAR(a.G, b.G, 1e-12 * a.G);
      EXPECT_NEAR(gaussian_curvature(a), gaussian_curvature(b), 1e-12 * std::abs(gaussian_curvature(a)));
      EXPECT_GT(std::abs(a.L - b.L), 1e-3);  // the shapes differ: the second forms do not agree
    }
}

// Isometric surfaces develop alike: the geodesic development (Bennis section 3.2) around the same
// initial curve gives the same flat points, up to the chords' O(h^2) departure from arc lengths,
// which differs between the two shapes: the gap falls at second order with the grid step.
TEST(FormulaSurface, HelicoidAndCatenoidDevelopAlike) {
  auto gap = [](int n) {
    const auto h = gallery("helicoid"), c = gallery("catenoid");
    const SampledGrid gh = sample_grid(*h, n + 1, n + 1), gc = sample_grid(*c, n + 1, n + 1);
    PiecesOptions o;
    o.curves = {{InitialCurve::Family::V, n / 2, 0, -1}};
    o.auto_cover = false;
    o.grow = {1e9, 1e9};
    const DevelopFn geodesic = [](const SampledGrid& g, const InitialCurve& k, const QuadMask& m, const GrowOptions& go) {
      return develop_geodesic(g, k, m, go);
    };
    const GridPiece a = flatten_pieces(gh, geodesic, o).front(), b = flatten_pieces(gc, geodesic, o).front();
    std::vector<Eigen::Vector2d> pa, pb;
    for (int i = 0; i <= n; ++i)
      for (int j = 0; j <= n; ++j) {
        pa.push_back(a.p(i, j));
        pb.push_back(b.p(i, j));
      }
    return test::rigid_rms(pa, pb);
  };
  const double e16 = gap(16), e32 = gap(32), e64 = gap(64);
  EXPECT_LT(e64, 0.05);  // mm, on a surface 60 mm across
  EXPECT_NEAR(test::convergence_order(e16, e32), 2.0, 0.3) << e16 << " " << e32;
  EXPECT_NEAR(test::convergence_order(e32, e64), 2.0, 0.3) << e32 << " " << e64;
}

TEST(FormulaSurface, TheTangentDevelopableHasKZeroAndDevelopsWithoutError) {
  const auto s = gallery("tangent_developable");
  const auto [nu, nv] = s->default_grid();
  const SampledGrid g = sample_grid(*s, nu, nv);
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const FundamentalForms f = fundamental_forms(*s, g.u[i], g.v[j]);
      const Eigen::Vector2d k = principal_curvatures(f);
      const double kmax = std::max(std::abs(k[0]), std::abs(k[1]));
      EXPECT_GT(kmax, 1e-4) << i << " " << j;  // curved: one principal curvature, the other 0
      EXPECT_LT(std::abs(gaussian_curvature(f)), 1e-12 * kmax * kmax) << i << " " << j;
    }
  const Flattening flat = flatten_grid(g, "geodesic");
  EXPECT_TRUE(check_flattening(flat).empty());
  const DistortionSummary d = summarize_distortion(assembled_mesh(flat));
  EXPECT_LT(d.edge_length_error.mean, 2e-4);
  EXPECT_LT(d.area.max, 1.001);
}

TEST(FormulaSurface, TheMoebiusBandIsFoundNonOrientableAndSampledAsAnOpenStrip) {
  const auto s = gallery("moebius");
  EXPECT_EQ(s->seam_u(), FormulaSeam::flipped);
  EXPECT_EQ(s->seam_v(), FormulaSeam::open);
  EXPECT_FALSE(s->domain().periodic_u);
  EXPECT_NE(s->orientation_note().find("non-orientable"), std::string::npos);
  EXPECT_EQ(gallery("helicoid")->orientation_note(), "");
  // The strip cut open along u = 0: every sample its own vertex (no end welded onto the other).
  for (int nv : {16, 17}) {
    const SampledGrid g = sample_grid(*s, 49, nv);
    EXPECT_EQ(grid_to_mesh(g).num_vertices(), 49 * nv) << nv;
  }
}

TEST(FormulaSurface, TheGallerySurfacesAreRegularOnTheirGrids) {
  for (const char* stem : {"helicoid", "catenoid", "enneper", "monkey_saddle", "hyperbolic_paraboloid", "moebius",
                           "dupin_cyclide", "pseudosphere", "tangent_developable", "generalised_cone"}) {
    const auto s = gallery(stem);
    const auto [nu, nv] = s->default_grid();
    EXPECT_FALSE(first_singular_sample(*s, nu, nv)) << stem;
  }
}

TEST(FormulaSurface, ASingularDomainIsReportedWithWhere) {
  const auto apex = inline_surface("x = v*cos(u); y = v*sin(u); z = v", {}, "0:2*pi, 0:1");
  EXPECT_EQ(error_of([&] { require_regular_samples(*apex, 5, 3); }),
            "formula: singular at u=0, v=0 (sample 0, 0): x_u = 0, so the normal x_u x x_v vanishes; choose a domain "
            "without it");
  const auto pole = inline_surface("x = cos(v)*cos(u); y = cos(v)*sin(u); z = sin(v); name = globe", {},
                                   "0:2*pi, -pi/2:pi/2");
  EXPECT_NE(error_of([&] { require_regular_samples(*pole, 9, 9); }).find("globe: singular at u=0, v=-1.5708"),
            std::string::npos);
  const auto root = inline_surface("x = u; y = v; z = sqrt(u)", {}, "0:1, 0:1");
  EXPECT_EQ(error_of([&] { require_regular_samples(*root, 3, 3); }),
            "formula: singular at u=0, v=0 (sample 0, 0): x_u is not finite; choose a domain without it");
  const auto crease = inline_surface("x = u + v; y = 2*(u + v); z = 0", {}, "0:1, 0:1");  // x_u || x_v: a line
  EXPECT_NE(error_of([&] { require_regular_samples(*crease, 3, 3); }).find("parallel"), std::string::npos);
}

TEST(FormulaSurface, ErrorsNameTheStatementAndTheColumn) {
  EXPECT_EQ(error_of([] { inline_surface("x=cos(u;y=v;z=0", {}, "0:1,0:1"); }),
            "--surface: x=cos(u: column 8: expected ')' (to close the '(' at column 6)");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=sn(u)", {}, "0:1,0:1"); }),
            "--surface: z=sn(u): column 3: unknown function 'sn' (did you mean sin?)");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v", {}, "0:1,0:1"); }),
            "--surface: 'x=u; y=v': no z = ... (a surface needs x, y and z in u and v)");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u; x=v", {}, "0:1,0:1"); }), "--surface: x=v: column 1: x is given twice");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u*v"); }),
            "formula: no domain: give --domain U0:U1,V0:V1 or a 'domain = U0:U1, V0:V1' statement");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u*v", {}, "0:1"); }),
            "--domain: 0:1: column 4: expected 'U0:U1, V0:V1' (two ranges separated by ',')");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u*v", {}, "1:0, 0:1"); }),
            "--domain: 1:0, 0:1: column 1: the u range 1:0 is empty (the end must exceed the start)");
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u*v", {}, "0:1, 0:q"); }),
            "--domain: 0:1, 0:q: column 8: unknown name 'q' (did you mean e?)");
  EXPECT_EQ(error_of([] { inline_surface("a = 2; x=u; y=v; z=a*u*v", {{"b", 1}}, "0:1,0:1"); }),
            "formula: unknown parameter 'b' (parameters: a)");
  EXPECT_EQ(error_of([] { inline_surface("u = 2; x=u; y=v; z=u", {}, "0:1,0:1"); }),
            "--surface: u = 2: column 1: 'u' is reserved and cannot be a parameter");
}

TEST(FormulaSurface, DomainBoundsMayHoldCommasAndColonsInsideParentheses) {
  const auto s = inline_surface("x=u; y=v; z=u*v", {}, "atan2(1,2):pi, 0:atan2(3, 4)");
  EXPECT_DOUBLE_EQ(s->domain().u0, std::atan2(1.0, 2.0));
  EXPECT_DOUBLE_EQ(s->domain().u1, std::numbers::pi);
  EXPECT_DOUBLE_EQ(s->domain().v0, 0);
  EXPECT_DOUBLE_EQ(s->domain().v1, std::atan2(3.0, 4.0));
  EXPECT_EQ(error_of([] { inline_surface("x=u; y=v; z=u*v", {}, "atan2(1,2):pi"); }),
            "--domain: atan2(1,2):pi: column 14: expected 'U0:U1, V0:V1' (two ranges separated by ',')");
}

TEST(FormulaSurface, ParametersTakeDefaultsOverridesAndUndeclaredNames) {
  const auto s = inline_surface("a = 2; b = a + 1; x=u; y=v; z=a*b*c*u", {{"a", 5}, {"c", 10}}, "0:1,0:1");
  EXPECT_DOUBLE_EQ(s->position(1, 0).z(), 5 * 6 * 10);  // b follows the overridden a
  ASSERT_EQ(s->params().size(), 3u);
  EXPECT_EQ(s->params()[0].name, "a");
  EXPECT_DOUBLE_EQ(s->params()[0].default_value, 2);
  EXPECT_DOUBLE_EQ(s->params()[0].value, 5);
}

TEST(FormulaSurface, AFileGivesLineNumbersAndItsStemAsLabel) {
  const std::string dir = test::scratch_dir("formula_surface_file");
  const std::string path = dir + "/wave.surface";
  std::ofstream(path) << "# a wave\nA = 3   # mm\nx = u\ny = v\nz = A*sin(u) +\ndomain = 0:10, 0:10\n";
  EXPECT_EQ(error_of([&] { make_formula_surface(read_surface_file(path)); }),
            path + ":5: z = A*sin(u) +: column 15: expected a number, a name or '('");
  std::ofstream(path) << "A = 3\nx = u\ny = v\nz = A*sin(u)\ndomain = 0:10, 0:10\ngrid = 31x11\n";
  const auto s = make_formula_surface(read_surface_file(path));
  EXPECT_EQ(s->name(), "wave");
  EXPECT_EQ(s->default_grid(), std::pair(31, 11));
  EXPECT_EQ(error_of([] { read_surface_file("/nonexistent/x.surface"); }),
            "/nonexistent/x.surface: cannot open the surface file");
}

}  // namespace
}  // namespace unfurl
