#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRep_Tool.hxx>
#include <STEPControl_Reader.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>
#include <TopoDS_Edge.hxx>

#include "cad_fixtures.h"
#include "core/cad/face_grid.h"
#include "core/cad/flatten_cad.h"
#include "core/cad/occt_surface.h"
#include "core/cad/read_cad_model.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/surface/bspline_surface.h"
#include "support/flat_fit.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

using Family = InitialCurve::Family;
constexpr double kNoLimit = 1e9;

const CadFace& face_of_kind(const CadModel& m, const std::string& kind) {
  for (const CadFace& f : m.faces)
    if (f.kind == kind) return f;
  ADD_FAILURE() << "no " << kind << " face in " << m.path;
  return m.faces.front();
}

FlattenOptions one_piece_around(Family family, int index) {
  FlattenOptions o;
  o.pieces.curves = {InitialCurve{family, index, 0, -1}};
  o.pieces.grow = {kNoLimit, kNoLimit};
  return o;
}

// The faces of `path` as Open CASCADE reads them, in the order read_cad_model lists them.
std::vector<opencascade::handle<Geom_Surface>> occt_surfaces(const std::string& path) {
  STEPControl_Reader r;
  EXPECT_EQ(r.ReadFile(path.c_str()), IFSelect_RetDone);
  r.TransferRoots();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(r.OneShape(), TopAbs_FACE, faces);
  std::vector<opencascade::handle<Geom_Surface>> out;
  for (int k = 1; k <= faces.Extent(); ++k) out.push_back(BRep_Tool::Surface(TopoDS::Face(faces(k))));
  return out;
}

TEST(CadSurface, DerivativesAreOcctD2AndFiniteDifferencesOfItsD0) {
  const std::string dir = test::scratch_dir("cad_derivatives");
  test::write_step(test::trimmed_bspline_patch(40, 60, 0.3), dir + "/patch.step");
  test::write_step(test::cone_solid(30, 80), dir + "/cone.step");
  test::write_step(test::nurbs_cylinder_face(30, 50, 1.5 * std::numbers::pi), dir + "/nurbs.step");
  int own_bsplines = 0, reversed = 0;
  for (const std::string file : {"patch.step", "cone.step", "nurbs.step"}) {
    const CadModel m = read_cad_model(dir + "/" + file);
    const auto reference = occt_surfaces(dir + "/" + file);
    ASSERT_EQ(reference.size(), m.faces.size());
    for (const CadFace& f : m.faces) {
      const opencascade::handle<Geom_Surface>& g = reference[static_cast<size_t>(f.index)];
      own_bsplines += dynamic_cast<const BSplineSurface*>(f.surface.get()) != nullptr;
      const ParamDomain d = f.surface->domain();
      const double hu = 1e-4 * (d.u1 - d.u0), hv = 1e-4 * (d.v1 - d.v0);
      // A reversed face is Open CASCADE's surface with u mirrored: x(u, v) = g(u0 + u1 - u, v).
      auto occt_u = [&](double u) { return f.reversed ? d.u0 + d.u1 - u : u; };
      const double sign_u = f.reversed ? -1 : 1;
      reversed += f.reversed;
      auto D0 = [&](double u, double v) {
        gp_Pnt p;
        g->D0(occt_u(u), v, p);
        return Eigen::Vector3d(p.X(), p.Y(), p.Z());
      };
      auto vec = [](const gp_XYZ& a) { return Eigen::Vector3d(a.X(), a.Y(), a.Z()); };
      for (double a : {0.03, 0.3, 0.61, 0.97}) {
        const double u = d.u0 + a * (d.u1 - d.u0), v = d.v0 + (1 - a) * (d.v1 - d.v0);
        const SurfaceDerivatives x = f.surface->derivatives(u, v);
        const double scale = std::max(1.0, x.x.norm());
        gp_Pnt p;
        gp_Vec du, dv, duu, dvv, duv;
        g->D2(occt_u(u), v, p, du, dv, duu, dvv, duv);
        // Open CASCADE's own D2, to rounding (the project's B-spline evaluation or D2 itself).
        const double su = scale / (d.u1 - d.u0), sv = scale / (d.v1 - d.v0);
        EXPECT_LT((x.x - vec(p.XYZ())).norm(), 1e-11 * scale) << file;
        EXPECT_LT((x.xu - sign_u * vec(du.XYZ())).norm(), 1e-10 * su) << file;
        EXPECT_LT((x.xv - vec(dv.XYZ())).norm(), 1e-10 * sv) << file;
        EXPECT_LT((x.xuu - vec(duu.XYZ())).norm(), 1e-9 * su / (d.u1 - d.u0)) << file;
        EXPECT_LT((x.xuv - sign_u * vec(duv.XYZ())).norm(), 1e-9 * su / (d.v1 - d.v0)) << file;
        EXPECT_LT((x.xvv - vec(dvv.XYZ())).norm(), 1e-9 * sv / (d.v1 - d.v0)) << file;
        // Central differences of D0: O(h^2) errors, h = 1e-4 of the domain.
        EXPECT_LT((x.xu - (D0(u + hu, v) - D0(u - hu, v)) / (2 * hu)).norm(), 1e-5 * su) << file;
        EXPECT_LT((x.xv - (D0(u, v + hv) - D0(u, v - hv)) / (2 * hv)).norm(), 1e-5 * sv) << file;
        const Eigen::Vector3d xuu = (D0(u + hu, v) - 2 * D0(u, v) + D0(u - hu, v)) / (hu * hu);
        const Eigen::Vector3d xvv = (D0(u, v + hv) - 2 * D0(u, v) + D0(u, v - hv)) / (hv * hv);
        const Eigen::Vector3d xuv =
            (D0(u + hu, v + hv) - D0(u + hu, v - hv) - D0(u - hu, v + hv) + D0(u - hu, v - hv)) / (4 * hu * hv);
        EXPECT_LT((x.xuu - xuu).norm(), 1e-3 * su / (d.u1 - d.u0)) << file;
        EXPECT_LT((x.xvv - xvv).norm(), 1e-3 * sv / (d.v1 - d.v0)) << file;
        EXPECT_LT((x.xuv - xuv).norm(), 1e-3 * su / (d.v1 - d.v0)) << file;
      }
    }
  }
  EXPECT_EQ(own_bsplines, 2);  // the patch (polynomial) and the NURBS cylinder (rational)
  EXPECT_GT(reversed, 0);      // the cone's base (its plane's normal points into the solid)
}

TEST(CadCylinder, LateralFaceDevelopsIntoTheExactRectangle) {
  const double R = 20, H = 50;
  const std::string path = test::scratch_dir("cad_cylinder") + "/cylinder.step";
  test::write_step(test::cylinder_solid(R, H), path);
  const CadModel m = read_cad_model(path);
  ASSERT_EQ(m.faces.size(), 3u);
  const CadFace& lateral = face_of_kind(m, "cylinder");
  EXPECT_TRUE(lateral.surface->domain().periodic_u);
  const int nu = 33, nv = 9;
  const CadFlattening f =
      flatten_cad(m, "geodesic", one_piece_around(Family::U, 16), {.grid = {nu, nv}, .faces = {lateral.index}, .join = {}});
  ASSERT_EQ(f.result.charts.size(), 1u);
  EXPECT_EQ(f.faces[0].outside_quads, 0);
  const Chart& c = f.result.charts[0];
  ASSERT_EQ(c.mesh.UV.rows(), nu * nv);  // one flat point per grid point: local row i * nv + j
  auto P = [&](int i, int j) { return Eigen::Vector2d(c.mesh.UV.row(i * nv + j).transpose()); };
  const double width = (nu - 1) * 2 * R * std::sin(std::numbers::pi / (nu - 1));  // the chords of the grid
  const Eigen::Vector2d o = P(0, 0), ex = P(nu - 1, 0) - o, ey = P(0, nv - 1) - o;
  EXPECT_NEAR(ex.norm(), width, 1e-9);
  EXPECT_NEAR(ey.norm(), H, 1e-9);
  EXPECT_NEAR(ex.dot(ey), 0, 1e-9);
  EXPECT_LT((P(nu - 1, nv - 1) - (o + ex + ey)).norm(), 1e-9);
  EXPECT_NEAR(width, 2 * std::numbers::pi * R, 2 * std::numbers::pi * R * 2e-3);
}

TEST(CadCone, LateralFaceDevelopsIntoItsDiscSector) {
  const double R = 30, H = 80, slant = std::hypot(R, H);
  const std::string path = test::scratch_dir("cad_cone") + "/cone.step";
  test::write_step(test::cone_solid(R, H), path);
  const CadModel m = read_cad_model(path);
  const CadFace& lateral = face_of_kind(m, "cone");
  const int nu = 129, nv = 33;
  const CadFlattening f =
      flatten_cad(m, "geodesic", one_piece_around(Family::U, 64), {.grid = {nu, nv}, .faces = {lateral.index}, .join = {}});
  ASSERT_EQ(f.result.charts.size(), 1u);
  const Chart& c = f.result.charts[0];
  std::vector<Eigen::Vector2d> rim, apex;
  // Flat images of the rim (z = 0) and of the apex (z = H), through the chart's per-corner UVs.
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      const double z = c.mesh.V(c.mesh.F(t, k), 2);
      const Eigen::Vector2d p = c.mesh.UV.row(c.mesh.FUV(t, k)).transpose();
      if (std::abs(z) < 1e-9) rim.push_back(p);
      if (std::abs(z - H) < 1e-9) apex.push_back(p);
    }
  ASSERT_FALSE(rim.empty());
  ASSERT_FALSE(apex.empty());
  const test::Circle2 circle = test::fit_circle(rim);
  EXPECT_NEAR(circle.radius, slant, 1e-3 * slant);
  for (const Eigen::Vector2d& a : apex) EXPECT_LT((a - circle.centre).norm(), 1e-3 * slant);
  // The sector's angle: the spread of the rim's directions from the centre.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : rim) mean += (p - circle.centre).normalized();
  const double a0 = std::atan2(mean.y(), mean.x());
  double lo = 0, hi = 0;
  for (const Eigen::Vector2d& p : rim) {
    double a = std::atan2(p.y() - circle.centre.y(), p.x() - circle.centre.x()) - a0;
    a = std::remainder(a, 2 * std::numbers::pi);
    lo = std::min(lo, a);
    hi = std::max(hi, a);
  }
  EXPECT_NEAR(hi - lo, 2 * std::numbers::pi * R / slant, 1e-3);
}

TEST(CadTrimmedPatch, FlatOutlineIsTheTrimCirclesDevelopment) {
  const double R = 40, L = 60, rho = 0.3;
  const std::string path = test::scratch_dir("cad_trimmed") + "/patch.step";
  test::write_step(test::trimmed_bspline_patch(R, L, rho), path);
  const CadModel m = read_cad_model(path);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].kind, "B-spline");
  ASSERT_FALSE(m.faces[0].boundary.empty());
  const CadFlattening f = flatten_cad(m, "arap", {}, {.grid = {65, 65}, .faces = {}, .join = {}});
  const CadFaceResult& r = f.faces[0];
  EXPECT_GT(r.outside_quads, 0);
  EXPECT_EQ(r.num_charts, 1);
  // The development of the surface is (s, t) = (R atan2(x, z), y): each 3D sample of the trim curve
  // developed exactly, against its image carried through the chart, up to a rigid motion.
  std::vector<Eigen::Vector2d> flat, exact;
  for (size_t e = 0; e < m.faces[0].boundary.size(); ++e) {
    const MatrixX3d& P = m.faces[0].boundary[e].points;
    for (Eigen::Index k = 0; k < P.rows(); ++k) {
      exact.emplace_back(R * std::atan2(P(k, 0), P(k, 2)), P(k, 1));
      flat.push_back(r.flat_outline[e].row(k).transpose());
    }
  }
  const double rms = test::rigid_rms(flat, exact);
  EXPECT_LT(rms, 0.02) << "mm, over a trim circle of radius " << rho * L << " mm";
  // The boundary triangles are clipped to the trim: the trim curve lies on the piece's outline, off it
  // by the sagitta of a chord of a grid step (h^2 / 8 rho, 0.003 mm here; about 0.6 mm unclipped).
  EXPECT_LT(r.outline_gap_mm, 0.01);
  EXPECT_NEAR(r.flat_outline_mm, r.outline_mm, 1e-3 * r.outline_mm);
  std::printf("trim outline: rms %.3g mm, gap %.3g mm, flat %.6g / 3D %.6g mm\n", rms, r.outline_gap_mm,
              r.flat_outline_mm, r.outline_mm);
}

// The flat area of a face's charts, mm^2 (each chart's own UVs).
double flat_area(const CadFlattening& f, const CadFaceResult& r) {
  double area = 0;
  for (int k = r.first_chart; k < r.first_chart + r.num_charts; ++k) {
    const TriMesh& m = f.result.charts[static_cast<size_t>(k)].mesh;
    for (Eigen::Index t = 0; t < m.FUV.rows(); ++t) {
      const Eigen::Vector2d a = m.UV.row(m.FUV(t, 0)), b = m.UV.row(m.FUV(t, 1)), c = m.UV.row(m.FUV(t, 2));
      area += 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    }
  }
  return area;
}

// Every point of a face's flat outline, placed.
std::vector<Eigen::Vector2d> outline_points(const CadFaceResult& r) {
  std::vector<Eigen::Vector2d> out;
  for (const MatrixX2d& P : r.flat_outline)
    for (Eigen::Index k = 0; k < P.rows(); ++k) out.emplace_back(P.row(k).transpose());
  return out;
}

TEST(CadTrimmedFace, PlaneDiscFlattensToTheDiscItself) {
  const double r = 20;
  const std::string path = test::scratch_dir("cad_disc") + "/disc.step";
  test::write_step(test::plane_disc(r), path);
  const CadModel m = read_cad_model(path);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].kind, "plane");
  for (const std::string method : {"arap", "geodesic"}) {
    const CadFlattening f = flatten_cad(m, method, {}, {.grid = {65, 65}, .faces = {}, .join = {}});
    const CadFaceResult& fr = f.faces[0];
    EXPECT_GT(fr.outside_quads, 0) << method;
    // The inscribed polygon of the cut points: its area short of pi r^2 by (2 pi / n)^2 / 6 for n
    // cuts (about 1e-4 here); the quads inside the trim alone miss about h / r = 3 %.
    EXPECT_NEAR(flat_area(f, fr), std::numbers::pi * r * r, 1e-3 * std::numbers::pi * r * r) << method;
    EXPECT_LT(fr.outline_gap_mm, 0.01) << method;
    if (method == "arap") {  // one chart: its outline is the circle (a piece method's pieces lie apart)
      EXPECT_EQ(fr.num_charts, 1);
      EXPECT_NEAR(test::fit_circle(outline_points(fr)).radius, r, 1e-3);
    }
    EXPECT_TRUE(check_flattening(f.result).empty()) << method << ": " << check_flattening(f.result).front().text();
    std::printf("%s: disc r = %g: flat area %.6g (pi r^2 %.6g), outline gap %.3g mm, %d chart(s)\n", method.c_str(), r,
                flat_area(f, fr), std::numbers::pi * r * r, fr.outline_gap_mm, fr.num_charts);
  }
}

TEST(CadTrimmedFace, CylinderFaceTrimmedByAnEllipseDevelopsIntoTheCircle) {
  const double R = 30, a = 15;
  const std::string path = test::scratch_dir("cad_ellipse") + "/trimmed_cylinder.step";
  test::write_step(test::cylinder_face_trimmed_to_develop_a_circle(R, a), path);
  const CadModel m = read_cad_model(path);
  ASSERT_EQ(m.faces.size(), 1u);
  EXPECT_EQ(m.faces[0].kind, "cylinder");
  const CadFlattening f = flatten_cad(m, "arap", {}, {.grid = {65, 65}, .faces = {}, .join = {}});
  const CadFaceResult& fr = f.faces[0];
  EXPECT_GT(fr.outside_quads, 0);
  EXPECT_EQ(fr.num_charts, 1);
  // The cylinder develops isometrically: the trim's development is the circle of radius a.
  EXPECT_NEAR(flat_area(f, fr), std::numbers::pi * a * a, 1e-3 * std::numbers::pi * a * a);
  EXPECT_LT(fr.outline_gap_mm, 0.01);
  const test::Circle2 c = test::fit_circle(outline_points(fr));
  EXPECT_NEAR(c.radius, a, 2e-3 * a);
  EXPECT_NEAR(fr.flat_outline_mm, 2 * std::numbers::pi * a, 2e-3 * 2 * std::numbers::pi * a);
  EXPECT_TRUE(check_flattening(f.result).empty());
  std::printf("cylinder R = %g trimmed to develop a circle of radius %g: flat area %.6g (pi a^2 %.6g), fitted radius "
              "%.6g, outline gap %.3g mm\n",
              R, a, flat_area(f, fr), std::numbers::pi * a * a, c.radius, fr.outline_gap_mm);
}

// For every triangle of every chart of `f`: whether its 3D normal (F's order) points away from
// `centre` (outward on a convex solid around it) and its flat image keeps F's orientation.
struct Sides {
  int outward = 0, inward = 0, flat_positive = 0, flat_negative = 0;
};
Sides sides(const CadFlattening& f, const Eigen::Vector3d& centre) {
  Sides s;
  for (const Chart& c : f.result.charts) {
    const TriMesh& m = c.mesh;
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
      const Eigen::Vector3d a = m.V.row(m.F(t, 0)), b = m.V.row(m.F(t, 1)), d = m.V.row(m.F(t, 2));
      const double out = (b - a).cross(d - a).dot((a + b + d) / 3 - centre);
      ++(out > 0 ? s.outward : s.inward);
      const Eigen::Vector2d p = m.UV.row(m.FUV(t, 0)), q = m.UV.row(m.FUV(t, 1)), r = m.UV.row(m.FUV(t, 2));
      ++((q - p).x() * (r - p).y() - (q - p).y() * (r - p).x() > 0 ? s.flat_positive : s.flat_negative);
    }
  }
  return s;
}

TEST(CadOrientation, EveryFaceOfASolidIsSeenFromOutside) {
  const std::string dir = test::scratch_dir("cad_orientation");
  test::write_step(test::box_solid(30, 20, 10), dir + "/box.step");
  test::write_step(test::cylinder_solid(20, 50), dir + "/cylinder.step");
  test::write_step(test::cone_solid(30, 80), dir + "/cone.step");
  test::write_iges(test::cylinder_solid(20, 50), dir + "/cylinder.igs");
  struct Case {
    std::string file, method;
    Eigen::Vector3d centre;
  };
  for (const Case& k : {Case{"box.step", "arap", {15, 10, 5}}, Case{"box.step", "geodesic", {15, 10, 5}},
                        Case{"cylinder.step", "geodesic", {0, 0, 25}}, Case{"cone.step", "geodesic", {0, 0, 20}},
                        Case{"cylinder.igs", "geodesic", {0, 0, 25}}}) {
    const CadModel m = read_cad_model(dir + "/" + k.file);
    int reversed = 0;
    for (const CadFace& face : m.faces) reversed += face.reversed;
    // The test means something: some face of each STEP solid is reversed (IGES writes the faces'
    // surfaces already facing out).
    if (k.file.ends_with(".step")) {
      EXPECT_GT(reversed, 0) << k.file;
    }
    const CadFlattening f = flatten_cad(m, k.method, {}, {.grid = {33, 33}, .faces = {}, .join = {}});
    EXPECT_EQ(f.faces.size(), m.faces.size());
    const Sides s = sides(f, k.centre);
    EXPECT_EQ(s.inward, 0) << k.file << " " << k.method;
    EXPECT_EQ(s.flat_negative, 0) << k.file << " " << k.method;
    EXPECT_GT(s.outward, 0);
    EXPECT_TRUE(check_flattening(f.result).empty()) << k.file << " " << k.method;
    std::printf("%s, %s: %d face(s), %d reversed; %d triangles facing out, %d in; %d flat positive, %d negative\n",
                k.file.c_str(), k.method.c_str(), static_cast<int>(m.faces.size()), reversed, s.outward, s.inward,
                s.flat_positive, s.flat_negative);
  }
}

TEST(CadTrimmedFace, PieceMethodsGiveOnePieceOnADevelopableDiscLikeFace) {
  const std::string dir = test::scratch_dir("cad_trimmed_pieces");
  test::write_step(test::plane_disc(20), dir + "/disc.step");
  test::write_step(test::cylinder_face_trimmed_to_develop_a_circle(30, 15), dir + "/trimmed_cylinder.step");
  test::write_step(test::trimmed_bspline_patch(40, 60, 0.3), dir + "/patch.step");
  struct Case {
    std::string file;
    double area;  // the trim's developed area, mm^2 (0: not known in closed form)
  };
  for (const Case& k : {Case{"disc.step", std::numbers::pi * 400}, Case{"trimmed_cylinder.step", std::numbers::pi * 225},
                        Case{"patch.step", 0}})
    for (const std::string method : {"geodesic", "relax"}) {
      const CadModel m = read_cad_model(dir + "/" + k.file);
      const CadFlattening f = flatten_cad(m, method, {}, {.grid = {65, 65}, .faces = {}, .join = {}});
      const CadFaceResult& fr = f.faces[0];
      EXPECT_GT(fr.outside_quads, 0) << k.file;
      // A developable face grows as one piece (the metric stays below the threshold everywhere);
      // grown over the quads inside the trim alone, the grid's rectangles took 61 pieces on the disc.
      EXPECT_EQ(fr.num_charts, 1) << k.file << " " << method;
      if (k.area > 0) {
        EXPECT_NEAR(flat_area(f, fr), k.area, 1e-3 * k.area) << k.file << " " << method;
      }
      EXPECT_LT(fr.outline_gap_mm, 0.01) << k.file << " " << method;
      EXPECT_NEAR(fr.flat_outline_mm, fr.outline_mm, 2e-3 * fr.outline_mm) << k.file << " " << method;
      EXPECT_TRUE(check_flattening(f.result).empty()) << k.file << " " << method;
      std::printf("%s, %s: %d piece(s), flat area %.6g mm^2, outline %.6g flat / %.6g mm 3D, gap %.3g mm\n",
                  k.file.c_str(), method.c_str(), fr.num_charts, flat_area(f, fr), fr.flat_outline_mm, fr.outline_mm,
                  fr.outline_gap_mm);
    }
}

TEST(CadModel, TwoFacesGiveTwoChartsAndTheirSeamKeepsItsLength) {
  const double R = 25, H = 40;
  const std::string path = test::scratch_dir("cad_two_faces") + "/half_cylinder.step";
  test::write_step(test::half_cylinder_with_top(R, H), path);
  const CadModel m = read_cad_model(path);
  ASSERT_EQ(m.faces.size(), 2u);
  ASSERT_EQ(m.edges.size(), 1u);
  EXPECT_NEAR(m.edges[0].length_mm, std::numbers::pi * R, 1e-9 * R);
  const CadFlattening f = flatten_cad(m, "arap", {}, {.grid = {65, 33}, .faces = {}, .join = {}});
  EXPECT_EQ(f.result.charts.size(), 2u);
  ASSERT_EQ(f.seams.size(), 1u);
  const CadSeam& s = f.seams[0];
  ASSERT_EQ(s.flat_mm.size(), 2u);
  for (double flat : s.flat_mm) EXPECT_NEAR(flat, s.length_mm, 1e-3 * s.length_mm);
  std::printf("seam: 3D %.6g mm, flat %.6g and %.6g mm\n", s.length_mm, s.flat_mm[0], s.flat_mm[1]);
}

TEST(CadModel, IgesCylinderIsSewnAndItsLateralFaceDevelopsIntoTheRectangle) {
  const std::string dir = test::scratch_dir("cad_iges");
  test::write_iges(test::cylinder_solid(20, 50), dir + "/cylinder.igs");
  const CadModel m = read_cad_model(dir + "/cylinder.igs");
  ASSERT_EQ(m.faces.size(), 3u);
  EXPECT_EQ(m.edges.size(), 2u);  // the faces sewn back: the two circles are seams again
  const CadFace& lateral = face_of_kind(m, "revolution");  // IGES writes the cylinder as a revolution
  EXPECT_TRUE(lateral.surface->domain().periodic_u);
  const CadFlattening f = flatten_cad(m, "geodesic", one_piece_around(Family::U, 16),
                                      {.grid = {33, 9}, .faces = {lateral.index}, .join = {}});
  ASSERT_EQ(f.result.charts.size(), 1u);
  const Eigen::AlignedBox2d box = own_bounds(f.result.charts[0]);
  const Eigen::Vector2d size = box.sizes();
  EXPECT_NEAR(std::max(size.x(), size.y()), 32 * 2 * 20 * std::sin(std::numbers::pi / 32), 1e-6);
  EXPECT_NEAR(std::min(size.x(), size.y()), 50, 1e-6);
}

std::string one_line_error(const std::string& path) {
  try {
    read_cad_model(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(CadRead, BadFilesFailWithOneLineNamingTheFile) {
  const std::string dir = test::scratch_dir("cad_bad");
  const std::string missing = dir + "/missing.step", corrupt = dir + "/corrupt.step", empty = dir + "/empty.stp",
                    curves = dir + "/curves.step", junk = dir + "/junk.igs";
  std::ofstream(corrupt) << "ISO-10303-21;\nHEADER;\nthis is no STEP\n";
  std::ofstream(empty) << "";
  std::ofstream(junk) << "not an IGES file at all\n";
  test::write_step(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(1, 2, 3)).Edge(), curves);
  for (const auto& [path, reason] : {std::pair{missing, "cannot open"}, std::pair{corrupt, "STEP"},
                                     std::pair{empty, "empty"}, std::pair{curves, "no face"}, std::pair{junk, "IGES"}}) {
    const std::string msg = one_line_error(path);
    EXPECT_EQ(msg.rfind(path + ": ", 0), 0u) << msg;
    EXPECT_NE(msg.find(reason), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  EXPECT_THROW(read_cad_model(missing), IoError);
  EXPECT_THROW(read_cad_model(corrupt), InvalidInput);
}

TEST(CadFaceGrid, TrimLeavesOutExactlyTheQuadsWithNoCornerInside) {
  const std::string path = test::scratch_dir("cad_mask") + "/patch.step";
  test::write_step(test::trimmed_bspline_patch(40, 60, 0.3), path);
  const CadModel m = read_cad_model(path);
  const FaceGrid fg = sample_face(m.faces[0], 41, 41);
  const ParamDomain d = m.faces[0].surface->domain();
  const double cu = 0.5 * (d.u0 + d.u1), cv = 0.5 * (d.v0 + d.v1), r = 0.5 * (d.u1 - d.u0);
  auto in = [&](int i, int j) { return std::hypot(fg.grid.u[i] - cu, fg.grid.v[j] - cv) <= r * (1 + 1e-9); };
  int mismatched = 0, free = 0, crossed = 0;
  for (int i = 1; i < 41; ++i)
    for (int j = 1; j < 41; ++j) {
      const bool any = in(i - 1, j - 1) || in(i, j - 1) || in(i - 1, j) || in(i, j);
      const bool all = in(i - 1, j - 1) && in(i, j - 1) && in(i - 1, j) && in(i, j);
      free += fg.free.is_free(i, j);
      crossed += any && !all;
      mismatched += any != fg.free.is_free(i, j);
    }
  EXPECT_LE(mismatched, 4);  // corners within the classifier's tolerance of the circle may go either way
  EXPECT_EQ(fg.outside_quads, 40 * 40 - free);
  EXPECT_NEAR(fg.crossed_quads, crossed, 4);
  EXPECT_GT(crossed, 0);
  EXPECT_GT(free, 40 * 40 * std::numbers::pi / 4);  // the disc's quads and the ones the circle crosses
}

}  // namespace
}  // namespace unfurl
