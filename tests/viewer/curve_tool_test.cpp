// The viewer's curve tool (issue 14, part 5) on a sphere mesh in an offscreen OSMesa context: clicks
// cast against the triangles place points joined by shortest paths, the smoothing follows the
// closeness and stays within the max deviation, the curves file round-trips, and a cut along a closed
// curve (through the flatten worker) gives two pieces whose seams lie on the curve.
#include "curve_tool.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <thread>

#include "app_state.h"
#include "core/curves/draw_surface_curve.h"
#include "core/io/mesh_file.h"
#include "core/io/surface_curves_json.h"
#include "curve_actions.h"
#include "curve_script.h"
#include "mesh_picking.h"
#include "render/osmesa_context.h"
#include "render/renderer.h"
#include "scene_ray.h"
#include "support/small_meshes.h"

namespace unfurl::viewer {
namespace {

constexpr int kW = 320, kH = 240;
constexpr double kR = 50.0;  // the sphere's radius, mm

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("unfurl_curve_tool_" + name)).string();
}

// Distance from x to segment a-b.
double segment_distance(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double l2 = d.squaredNorm();
  const double t = l2 > 0 ? std::clamp((x - a).dot(d) / l2, 0.0, 1.0) : 0.0;
  return (x - (a + t * d)).norm();
}

// Distance from x to the polyline of `curve` on `mesh` (closing segment included when closed).
double polyline_distance(const TriMesh& mesh, const SurfaceCurve& curve, const Eigen::Vector3d& x) {
  const MatrixX3d P = positions(mesh, curve);
  double best = INFINITY;
  const Eigen::Index n = P.rows();
  for (Eigen::Index k = 0; k + (curve.closed ? 0 : 1) < n; ++k)
    best = std::min(best, segment_distance(x, P.row(k), P.row((k + 1) % n)));
  return best;
}

// A viewer showing the subdivided octahedron of radius 50 mm (1026 vertices) from an OBJ file, in the
// 3D view of a kW x kH window without panels.
struct SphereViewer {
  render::OsmesaContext gl{kW, kH};
  AppState state;
  std::string path = temp_path("sphere.obj");
  TriMesh mesh;

  SphereViewer() {
    mesh = test::icosphere(4);
    mesh.V *= kR;
    write_mesh(path, mesh);
    state.use_mesh = true;
    state.mesh_path = path;
    state.method = "catmull";  // no UVs: shown with its projection (the tool needs no flattening)
    state.curve_tool.mesh_path = path;
    state.curve_tool.active = true;
    state.scene.mode = render::ViewMode::catmull;
    state.layout.scene = WindowRect{0, 0, kW, kH};
    state.layout.target = render::RenderTarget{0, kW, kH, 0, 0};
    request_flatten(state);
    apply_next();
  }
  ~SphereViewer() { std::filesystem::remove(path); }

  void apply_next() {
    while (!apply_worker_result(state, kW, kH)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const TriMesh& shown() const { return *state.uploaded_source->mesh; }
  // Clicks at the points of a circle of `radius` pixels around the window's centre.
  void click_circle(int n, double radius) {
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      ASSERT_TRUE(click_curve_point(state, kW / 2.0 + radius * std::cos(a), kH / 2.0 + radius * std::sin(a)))
          << state.curve_tool.error;
    }
  }
};

double longest_edge(const TriMesh& m) {
  double l = 0;
  for (int f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) l = std::max(l, (m.V.row(m.F(f, k)) - m.V.row(m.F(f, (k + 1) % 3))).norm());
  return l;
}

// The radius of the largest ball about the centre inside every face's plane: no point of the
// surface is nearer to the centre.
double inner_radius(const TriMesh& m) {
  double r = INFINITY;
  for (int f = 0; f < m.num_faces(); ++f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    r = std::min(r, std::abs((b - a).cross(c - a).normalized().dot(a)));
  }
  return r;
}

TEST(CurveTool, HoverPreviewIsTheLegAClickThereAdds) {
  SphereViewer v;
  CurveTool& tool = v.state.curve_tool;
  // No curve being drawn: nothing to preview.
  update_curve_preview(v.state, std::pair{150.0, 120.0}, true);
  EXPECT_TRUE(tool.preview.points.empty());
  ASSERT_TRUE(click_curve_point(v.state, 110, 90)) << tool.error;
  ASSERT_TRUE(click_curve_point(v.state, 200, 100)) << tool.error;
  const long long serial = tool.serial;
  const SurfaceCurve before = tool.curves[0].jagged;
  ASSERT_TRUE(update_curve_preview(v.state, std::pair{190.0, 170.0}, true));
  const SurfaceCurve preview = tool.preview;
  ASSERT_GE(preview.points.size(), 2u);
  // From the last pick to the point under the cursor; the curves are untouched.
  const std::optional<SurfacePoint> under = surface_point_under(v.state, 190, 170, v.state.layout.scene);
  ASSERT_TRUE(under);
  EXPECT_EQ((position(v.shown(), preview.points.front()) - position(v.shown(), tool.curves[0].picks.back())).norm(), 0.0);
  EXPECT_EQ((position(v.shown(), preview.points.back()) - position(v.shown(), *under)).norm(), 0.0);
  EXPECT_EQ(tool.serial, serial);
  EXPECT_EQ(tool.curves[0].jagged.points.size(), before.points.size());
  EXPECT_NO_THROW(check_surface_curves(v.shown(), {v.shown().num_vertices(), {preview}}, "preview"));
  // The same cursor again: nothing recomputed.
  EXPECT_FALSE(update_curve_preview(v.state, std::pair{190.0, 170.0}, false));
  // A click there adds exactly the previewed leg: the new curve ends with the preview's points, but
  // for its first (the old end pick, which in the middle of a curve gives way to its nearest vertex,
  // draw_surface_curve.h).
  ASSERT_TRUE(click_curve_point(v.state, 190, 170)) << tool.error;
  const SurfaceCurve& after = tool.curves[0].jagged;
  ASSERT_GE(after.points.size() + 1, preview.points.size());
  const size_t off = after.points.size() + 1 - preview.points.size();
  for (size_t k = 1; k < preview.points.size(); ++k)
    EXPECT_LT((position(v.shown(), after.points[off + k - 1]) - position(v.shown(), preview.points[k])).norm(), 1e-9) << k;
  // The curve changed, so the preview follows its new last pick at once (the cursor has not moved):
  // from the pick to itself.
  ASSERT_TRUE(update_curve_preview(v.state, std::pair{190.0, 170.0}, false));
  ASSERT_FALSE(tool.preview.points.empty());
  EXPECT_EQ((position(v.shown(), tool.preview.points.front()) - position(v.shown(), *under)).norm(), 0.0);
  EXPECT_EQ((position(v.shown(), tool.preview.points.back()) - position(v.shown(), *under)).norm(), 0.0);
  // Off the scene, or once the curve is closed: no preview.
  update_curve_preview(v.state, std::nullopt, true);
  EXPECT_TRUE(tool.preview.points.empty());
  update_curve_preview(v.state, std::pair{120.0, 160.0}, true);
  EXPECT_FALSE(tool.preview.points.empty());
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph)) << tool.error;
  update_curve_preview(v.state, std::pair{120.0, 160.0}, true);
  EXPECT_TRUE(tool.preview.points.empty());
}

TEST(CurveTool, ClicksPlaceSurfacePointsJoinedByShortestPaths) {
  SphereViewer v;
  ASSERT_TRUE(v.state.source_triangles);
  const std::array<std::array<double, 2>, 4> clicks = {{{110, 90}, {200, 100}, {190, 170}, {120, 160}}};
  for (const auto& at : clicks) {
    // The point the tool takes is where the camera ray first meets the triangles: the same point as
    // the viewer's brute-force pick over every triangle (mesh_picking.h).
    const std::optional<Ray> ray = scene_ray(v.state.scene, at[0], at[1], v.state.layout.scene);
    ASSERT_TRUE(ray);
    const std::optional<MeshHit> brute = pick_mesh(v.shown(), *ray);
    ASSERT_TRUE(brute);
    ASSERT_TRUE(click_curve_point(v.state, at[0], at[1])) << v.state.curve_tool.error;
    const ToolCurve& c = v.state.curve_tool.curves.back();
    const Eigen::Vector3d x = position(v.shown(), c.picks.back());
    const glm::dvec3 y = ray->origin + brute->t * ray->dir;
    EXPECT_LT((x - Eigen::Vector3d(y.x, y.y, y.z)).norm(), 1e-6 * kR);
  }
  finish_curve(v.state.curve_tool);
  ASSERT_EQ(v.state.curve_tool.curves.size(), 1u);
  const ToolCurve& c = v.state.curve_tool.curves[0];
  ASSERT_EQ(c.picks.size(), 4u);
  ASSERT_GE(c.jagged.points.size(), 6u);
  // On the surface: every point between the inner radius of the faces and the sphere, and every
  // segment inside one triangle (check_surface_curves).
  const double r_in = inner_radius(v.shown());
  for (const SurfacePoint& p : c.jagged.points) {
    const double r = position(v.shown(), p).norm();
    EXPECT_GE(r, r_in - 1e-9);
    EXPECT_LE(r, kR + 1e-9);
  }
  EXPECT_NO_THROW(check_surface_curves(v.shown(), {v.shown().num_vertices(), {c.jagged}}, "tool"));
  // Joining the picks: an open curve starts and ends at the first and last pick exactly, and passes
  // within a triangle of each other pick (its nearest corner), in order.
  const MatrixX3d P = positions(v.shown(), c.jagged);
  EXPECT_EQ((P.row(0).transpose() - position(v.shown(), c.picks.front())).norm(), 0.0);
  EXPECT_EQ((P.row(P.rows() - 1).transpose() - position(v.shown(), c.picks.back())).norm(), 0.0);
  const double h = longest_edge(v.shown());
  Eigen::Index last = 0;
  for (const SurfacePoint& pick : c.picks) {
    Eigen::Index at = 0;
    const double d = (P.rowwise() - position(v.shown(), pick).transpose()).rowwise().norm().minCoeff(&at);
    EXPECT_LE(d, h);
    EXPECT_GE(at, last);
    last = at;
  }
  // Undo removes the last pick; the curve then ends at the third.
  ASSERT_TRUE(undo_curve_point(v.state.curve_tool, *v.state.source_graph));
  const ToolCurve& u = v.state.curve_tool.curves[0];
  EXPECT_EQ(u.picks.size(), 3u);
  EXPECT_EQ((position(v.shown(), u.jagged.points.back()) - position(v.shown(), u.picks.back())).norm(), 0.0);
  // A click beside the sphere misses: no point, a message.
  EXPECT_FALSE(click_curve_point(v.state, 2, 2));
  EXPECT_NE(v.state.curve_tool.error.find("no surface under"), std::string::npos);
}

TEST(CurveTool, ClosenessChangesTheSmoothingWhichStaysWithinTheMaxDeviation) {
  SphereViewer v;
  v.click_circle(7, 60);
  CurveTool& tool = v.state.curve_tool;
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph)) << tool.error;
  ASSERT_TRUE(tool.curves[0].closed);
  const double bound = 0.4 * v.state.source_graph->mean_edge;
  tool.smoothing.max_deviation = bound;
  std::vector<MatrixX3d> shapes;
  for (double balance : {0.0, 0.6}) {
    tool.smoothing.balance = balance;  // the slider
    restale_curves(tool);
    ASSERT_EQ(smooth_curves(tool, *v.state.source_graph), 1);
    const ToolCurve& c = tool.curves[0];
    ASSERT_TRUE(c.smoothed);
    EXPECT_TRUE(c.smoothed->problems.empty());
    // Every point within the bound of the drawn curve (measured here, over every segment).
    for (const SurfacePoint& p : c.smoothed->curve.points)
      EXPECT_LE(polyline_distance(v.shown(), c.jagged, position(v.shown(), p)), bound * (1 + 1e-9));
    EXPECT_LT(c.smoothed->turning_after, c.smoothed->turning_before);
    shapes.push_back(positions(v.shown(), c.smoothed->curve));
  }
  // The closer curve differs from the smoothest one: some point of it lies off the other's polyline.
  SurfaceCurve smoothest;
  double farthest = 0;
  {
    tool.smoothing.balance = 0.0;
    restale_curves(tool);
    smooth_curves(tool, *v.state.source_graph);
    smoothest = tool.curves[0].smoothed->curve;
  }
  for (Eigen::Index k = 0; k < shapes[1].rows(); ++k)
    farthest = std::max(farthest, polyline_distance(v.shown(), smoothest, shapes[1].row(k).transpose()));
  EXPECT_GT(farthest, 0.02 * bound);
}

TEST(CurveTool, SavedCurvesLoadBackTheSame) {
  SphereViewer v;
  CurveTool& tool = v.state.curve_tool;
  v.click_circle(5, 50);
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph));
  ASSERT_TRUE(click_curve_point(v.state, 125, 80)) << tool.error;
  ASSERT_TRUE(click_curve_point(v.state, 195, 80)) << tool.error;
  finish_curve(tool);
  tool.smoothing.max_deviation = 2.0;
  tool.path = temp_path("saved.json");
  ASSERT_TRUE(save_curves(v.state)) << tool.error;
  const SurfaceCurveSet saved = tool_curve_set(tool, v.shown().num_vertices());
  ASSERT_EQ(saved.curves.size(), 2u);
  EXPECT_TRUE(saved.curves[0].closed);
  EXPECT_FALSE(saved.curves[1].closed);

  CurveTool other;
  other.path = tool.path;
  load_tool_curves(other, v.shown(), tool.path);
  ASSERT_EQ(other.curves.size(), 2u);
  for (size_t k = 0; k < 2; ++k) {
    const SurfaceCurve& a = saved.curves[k];
    const SurfaceCurve& b = cut_curve(other.curves[k]);  // loaded curves are cut as they are
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.closed, a.closed);
    ASSERT_EQ(b.points.size(), a.points.size());
    for (size_t i = 0; i < a.points.size(); ++i) {
      EXPECT_EQ(b.points[i].kind, a.points[i].kind);
      EXPECT_EQ(position(v.shown(), b.points[i]), position(v.shown(), a.points[i])) << k << " " << i;
    }
  }
  // A file drawn on another mesh is refused in the panel, naming the file; the tool is unchanged.
  SurfaceCurveSet wrong = saved;
  wrong.vertex_count = 8;
  write_surface_curves(tool.path, wrong);
  const size_t before = tool.curves.size();
  EXPECT_FALSE(load_curves(v.state));
  EXPECT_EQ(tool.error, tool.path + ": drawn on a mesh of 8 vertices, the shown mesh has 1026");
  EXPECT_EQ(tool.curves.size(), before);
  std::ofstream(tool.path) << "{ not json";
  EXPECT_FALSE(load_curves(v.state));
  EXPECT_NE(tool.error.find(tool.path), std::string::npos);
  std::filesystem::remove(tool.path);
}

TEST(CurveTool, CutAlongAClosedCurveGivesTwoPiecesWithSeamsOnTheCurve) {
  SphereViewer v;
  v.click_circle(6, 55);
  CurveTool& tool = v.state.curve_tool;
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph));
  tool.smoothing.max_deviation = 0.5 * v.state.source_graph->mean_edge;
  v.state.method = "lscm";
  ASSERT_TRUE(cut_along_tool_curves(v.state)) << tool.error;
  v.apply_next();
  ASSERT_TRUE(v.state.result) << v.state.error;
  ASSERT_TRUE(v.state.result->cut) << v.state.error;
  const FlattenOutput& r = *v.state.result;
  EXPECT_EQ(r.cut->pieces.size(), 2u);
  EXPECT_GE(r.flat.num_pieces, 2);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_GT(r.seams.edges, 0);
  EXPECT_EQ(r.seams.open, r.seams.edges);
  // The curve that was cut: the smoothed one (the tool's cut_curve), as sent to the worker.
  ASSERT_TRUE(v.state.cuts);
  const SurfaceCurve& curve = v.state.cuts->curves[0];
  EXPECT_EQ(positions(v.shown(), curve), positions(v.shown(), tool.curves[0].smoothed->curve));
  // Every seam edge runs along the curve: both ends and the midpoint lie on its polyline, up to the
  // cut's sliver rule (cut_along_curves.h: a point within snap x h of a vertex is moved onto it, h the
  // longest edge of its face); exactly where nothing was snapped.
  const TriMesh& refined = r.cut->refined;
  const double slack = CutOptions{}.snap * longest_edge(v.shown()) * (1 + 1e-9);
  int off = 0;
  for (const SeamEdge& s : r.cut->seams) {
    const Eigen::Vector3d a = refined.V.row(s.v0), b = refined.V.row(s.v1);
    for (const Eigen::Vector3d& x : {a, b, Eigen::Vector3d(0.5 * (a + b))}) {
      const double d = polyline_distance(v.shown(), curve, x);
      EXPECT_LE(d, slack);
      off += d > 1e-9 * kR;
    }
  }
  if (r.cut->snapped == 0) {
    EXPECT_EQ(off, 0);
  }
  // The two pieces cover the sphere: their areas add up to the mesh's.
  auto area = [](const TriMesh& m, const std::vector<int>& faces) {
    double s = 0;
    for (int f : faces)
      s += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
    return s;
  };
  std::vector<int> all(static_cast<size_t>(v.shown().num_faces()));
  for (size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  const double whole = area(v.shown(), all);
  EXPECT_NEAR(area(refined, r.cut->pieces[0].faces) + area(refined, r.cut->pieces[1].faces), whole, 1e-9 * whole);
  EXPECT_EQ(describe_cut(r).find("cut along 1 curve(s) into 2 piece(s): "), 0u) << describe_cut(r);
  // Uncut: the whole mesh again.
  uncut(v.state);
  v.apply_next();
  EXPECT_FALSE(v.state.result->cut);
}

// The curve tool on a built-in surface: the clicks are ray-cast against its grid's welded mesh (the one
// `unfurl sample --out X.obj` writes), not taken as isoparametric picks; a cut along a closed curve
// flattens two mesh pieces whose areas add up to the grid mesh's; a surface-only method is refused
// for the cut, and another surface drops the curves.
TEST(CurveTool, OnABuiltInSurfaceClicksDrawOnItsGridMeshAndACutFlattensThePieces) {
  render::OsmesaContext gl{kW, kH};
  AppState state;
  state.use_mesh = false;
  state.surface = SurfaceSpec{"sphere", {}, 33, 33};
  state.method = "geodesic";
  state.scene.mode = render::ViewMode::catmull;
  state.layout.scene = WindowRect{0, 0, kW, kH};
  state.layout.target = render::RenderTarget{0, kW, kH, 0, 0};
  auto apply_next = [&] {
    while (!apply_worker_result(state, kW, kH)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  };
  request_flatten(state);
  apply_next();
  ASSERT_TRUE(state.result) << state.error;
  const LoadedSource& src = *state.uploaded_source;
  ASSERT_TRUE(src.grid_mesh);
  ASSERT_EQ(src.curve_mesh(), &*src.grid_mesh);
  EXPECT_EQ(src.grid_mesh->num_vertices(), grid_to_mesh(*src.grid).num_vertices());
  EXPECT_EQ(src.grid_mesh->num_vertices(), 33 * 33 - 33 - 2 * 31);  // the seam welded, each pole one vertex
  ASSERT_TRUE(state.source_graph);
  EXPECT_EQ(state.source_graph->mesh, &*src.grid_mesh);
  EXPECT_EQ(state.curve_tool.mesh_path, src.curve_key());

  CurveTool& tool = state.curve_tool;
  tool.active = true;
  const size_t picked = state.pieces.specs.size();
  for (int k = 0; k < 6; ++k) {
    const double a = 2 * M_PI * k / 6;
    ASSERT_TRUE(click_curve_point(state, kW / 2.0 + 55 * std::cos(a), kH / 2.0 + 55 * std::sin(a))) << tool.error;
  }
  EXPECT_EQ(state.pieces.specs.size(), picked);  // no isoparametric was picked
  ASSERT_TRUE(close_curve(tool, *state.source_graph));
  // The curve's points are places on the grid mesh, every segment inside one of its triangles.
  EXPECT_NO_THROW(check_surface_curves(*src.grid_mesh, tool_curve_set(tool, src.grid_mesh->num_vertices()), "tool"));
  state.method = "revolution";  // grid-only: its pieces are no meshes
  ASSERT_TRUE(cut_along_tool_curves(state)) << tool.error;
  apply_next();
  EXPECT_NE(state.error.find("the pieces of a cut are meshes, and revolution"), std::string::npos) << state.error;
  state.method = "arap";
  ASSERT_TRUE(cut_along_tool_curves(state)) << tool.error;
  apply_next();
  ASSERT_TRUE(state.result && state.result->cut) << state.error;
  const FlattenOutput& r = *state.result;
  EXPECT_EQ(r.cut->pieces.size(), 2u);
  EXPECT_GE(r.flat.num_pieces, 2);
  EXPECT_TRUE(r.problems.empty());
  EXPECT_EQ(r.seams.open, r.seams.edges);
  EXPECT_GT(r.seams.edges, 0);
  auto area = [](const TriMesh& m, const std::vector<int>& faces) {
    double sum = 0;
    for (int f : faces)
      sum += 0.5 * (m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0))).cross(m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0))).norm();
    return sum;
  };
  std::vector<int> all(static_cast<size_t>(src.grid_mesh->num_faces()));
  for (size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  const double whole = area(*src.grid_mesh, all);
  EXPECT_NEAR(area(r.cut->refined, r.cut->pieces[0].faces) + area(r.cut->refined, r.cut->pieces[1].faces), whole,
              1e-9 * whole);
  // Another surface: the curves drawn on the sphere are dropped.
  uncut(state);
  state.surface = SurfaceSpec{"cone", {}, 0, 0};
  state.method = "geodesic";
  request_flatten(state);
  apply_next();
  ASSERT_TRUE(state.result) << state.error;
  EXPECT_TRUE(state.curve_tool.curves.empty());
  EXPECT_EQ(state.curve_tool.mesh_path, state.uploaded_source->curve_key());
}

// The smoothed points of two results are the same points.
void expect_same_curve(const SurfaceCurve& a, const SurfaceCurve& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (size_t i = 0; i < a.points.size(); ++i) {
    EXPECT_EQ(a.points[i].kind, b.points[i].kind) << "point " << i;
    EXPECT_EQ(a.points[i].v0, b.points[i].v0) << "point " << i;
    EXPECT_EQ(a.points[i].v1, b.points[i].v1) << "point " << i;
    EXPECT_EQ(a.points[i].t, b.points[i].t) << "point " << i;
  }
}

TEST(CurveTool, SmoothingOffTheFrameShowsTheJaggedCurveAtOnceAndTheSmoothedOneWhenReady) {
  SphereViewer v;
  v.click_circle(7, 60);
  CurveTool& tool = v.state.curve_tool;
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph)) << tool.error;
  // The frame sends the curve to the worker and goes on: the curve shows (and cuts) as drawn.
  EXPECT_FALSE(update_curve_smoothing(v.state));
  const ToolCurve& c = tool.curves[0];
  EXPECT_NE(c.pending, 0);
  EXPECT_FALSE(c.smoothed);
  EXPECT_EQ(&cut_curve(c), &c.jagged);
  EXPECT_TRUE(curve_smoothing_busy(v.state));
  // When the job is done, a later frame shows its result: the smoothing the frame used to make.
  while (!update_curve_smoothing(v.state)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  ASSERT_TRUE(c.smoothed);
  EXPECT_EQ(c.pending, 0);
  EXPECT_FALSE(curve_smoothing_busy(v.state));
  EXPECT_EQ(&cut_curve(c), &c.smoothed->curve);
  EXPECT_EQ(tool.smoothed_count, 1);
  const SmoothCurveResult here = smooth_surface_curve(*v.state.source_graph, c.jagged, tool.smoothing);
  expect_same_curve(c.smoothed->curve, here.curve);
  EXPECT_EQ(c.smoothed->iterations, here.iterations);
  EXPECT_LT(c.smoothed->turning_after, c.smoothed->turning_before);
}

TEST(CurveTool, AResultForAnEarlierClosenessIsDropped) {
  SphereViewer v;
  v.click_circle(7, 60);
  CurveTool& tool = v.state.curve_tool;
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph)) << tool.error;
  tool.smoothing.max_deviation = 0.4 * v.state.source_graph->mean_edge;
  CurveSmoothingWorker& w = v.state.curve_smoother;
  // The smoothing at closeness 0 is running when the slider moves to 0.6: the curve is asked for again.
  w.request(stale_curves_job(tool, v.state.source_graph, w));
  const long long first = tool.curves[0].pending;
  tool.smoothing.balance = 0.6;
  restale_curves(tool);
  w.request(stale_curves_job(tool, v.state.source_graph, w));
  const long long second = tool.curves[0].pending;
  ASSERT_NE(first, second);
  std::optional<CurveSmoothingOutcome> o = w.wait();
  ASSERT_TRUE(o);
  ASSERT_EQ(o->results.size(), 1u);
  EXPECT_EQ(o->results[0].ticket, first);
  EXPECT_EQ(apply_curve_smoothing(tool, *o), 0);  // out of date: dropped, nothing shown from it
  EXPECT_EQ(tool.dropped_results, 1);
  EXPECT_FALSE(tool.curves[0].smoothed);
  o = w.wait();
  ASSERT_TRUE(o);
  EXPECT_EQ(apply_curve_smoothing(tool, *o), 1);
  EXPECT_FALSE(w.busy());
  const ToolCurve& c = tool.curves[0];
  ASSERT_TRUE(c.smoothed);
  SmoothCurveOptions closer = tool.smoothing, smoothest = tool.smoothing;
  smoothest.balance = 0;
  expect_same_curve(c.smoothed->curve, smooth_surface_curve(*v.state.source_graph, c.jagged, closer).curve);
  // ... and it is not the closeness-0 curve the dropped result held.
  const SurfaceCurve zero = smooth_surface_curve(*v.state.source_graph, c.jagged, smoothest).curve;
  double farthest = 0;
  for (const SurfacePoint& p : c.smoothed->curve.points)
    farthest = std::max(farthest, polyline_distance(v.shown(), zero, position(v.shown(), p)));
  EXPECT_GT(farthest, 0.02 * tool.smoothing.max_deviation);
}

// The panel's "monotone" checkbox sets tool.smoothing.monotone and restales the curves (as --monotone
// does through configure_curve_tool); the live smoothing (the worker job a frame sends) then runs the
// monotone mode: its turning history never rises beyond rounding, and it is the result
// smooth_surface_curve gives with `monotone` (one sweep per step: no compound step, which the
// default takes, nor the default's curve). The default's history never rises either.
TEST(CurveTool, TheMonotoneCheckboxMakesTheLiveSmoothingsTurningNeverRise) {
  SphereViewer v;
  v.click_circle(9, 55);
  CurveTool& tool = v.state.curve_tool;
  ASSERT_TRUE(close_curve(tool, *v.state.source_graph)) << tool.error;
  tool.smoothing.max_deviation = 0.6 * v.state.source_graph->mean_edge;
  const ToolCurve& c = tool.curves[0];
  const auto smooth_live = [&] {
    restale_curves(tool);  // what the panel does when the checkbox changes
    while (!update_curve_smoothing(v.state)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_TRUE(c.smoothed);
    EXPECT_TRUE(c.smoothed->problems.empty());
  };
  smooth_live();
  const SmoothCurveResult free_result = *c.smoothed;  // the default's
  EXPECT_GT(free_result.compound_steps, 0);
  EXPECT_EQ(turning_rises(free_result), 0);

  tool.smoothing.monotone = true;  // the checkbox
  smooth_live();
  const SmoothCurveResult& r = *c.smoothed;
  ASSERT_GE(r.turning_history.size(), 2u);
  for (size_t k = 1; k < r.turning_history.size(); ++k)
    EXPECT_LE(r.turning_history[k], r.turning_history[k - 1] + 1e-12 * r.turning_history[0]) << "sweep " << k;
  EXPECT_EQ(turning_rises(r), 0);
  EXPECT_LT(r.turning_after, r.turning_before);
  EXPECT_GT(r.free_sweeps, 0);
  EXPECT_EQ(r.compound_steps, 0);
  SmoothCurveOptions monotone = tool.smoothing;
  const SmoothCurveResult here = smooth_surface_curve(*v.state.source_graph, c.jagged, monotone);
  expect_same_curve(r.curve, here.curve);
  EXPECT_EQ(r.iterations, here.iterations);
  // Unticked again: the default smoothing comes back.
  tool.smoothing.monotone = false;
  smooth_live();
  expect_same_curve(c.smoothed->curve, free_result.curve);
  EXPECT_EQ(c.smoothed->compound_steps, free_result.compound_steps);

  // --monotone on the command line sets the same option.
  ViewerOptions opt;
  opt.curve_tool = true;
  opt.monotone = true;
  configure_curve_tool(v.state, opt);
  EXPECT_TRUE(tool.smoothing.monotone);
}

// turning_rises counts the sweeps whose total rose beyond 1e-9 of the input's turning.
TEST(CurveTool, TurningRisesCountsTheSweepsWhoseTurningRose) {
  SmoothCurveResult r;
  r.turning_history = {10.0, 8.0, 9.0, 9.0 + 5e-9, 7.0, 7.5};
  EXPECT_EQ(turning_rises(r), 2);
  r.turning_history = {10.0, 8.0, 8.0 + 1e-9, 6.0};
  EXPECT_EQ(turning_rises(r), 0);
}

TEST(CurveSmoothingWorker, AJobKeepsItsMeshAliveAfterTheViewerDropsIt) {
  // A graph sharing ownership of its mesh, as AppState::source_graph holds it.
  auto held = std::make_shared<std::pair<TriMesh, MeshGraph>>();
  held->first = test::icosphere(3);
  held->second = mesh_graph(held->first);
  std::shared_ptr<const MeshGraph> g(held, &held->second);
  const TriMesh copy = held->first;
  held.reset();
  // Three vertices joined by shortest edge paths: an open staircase along edges.
  const int nv = copy.num_vertices();
  const SurfaceCurve jagged = draw_surface_curve(
      *g, {SurfacePoint::at_vertex(0), SurfacePoint::at_vertex(nv / 3), SurfacePoint::at_vertex(2 * nv / 3)}, false);
  ASSERT_NO_THROW(check_surface_curves(copy, SurfaceCurveSet{copy.num_vertices(), {jagged}}, "test"));
  CurveSmoothingWorker w;
  CurveSmoothingInput in{g, {}, {{w.ticket(), jagged}}};
  in.options.max_deviation = 0.2;
  const SmoothCurveResult here = smooth_surface_curve(*g, jagged, in.options);
  w.request(std::move(in));
  g.reset();  // the viewer moved on to another mesh
  const std::optional<CurveSmoothingOutcome> o = w.wait();
  ASSERT_TRUE(o);
  ASSERT_EQ(o->results.size(), 1u);
  ASSERT_TRUE(o->results[0].smoothed) << o->results[0].error;
  expect_same_curve(o->results[0].smoothed->curve, here.curve);
  EXPECT_LT(o->results[0].smoothed->turning_after, o->results[0].smoothed->turning_before);
  EXPECT_NO_THROW(check_surface_curves(copy, SurfaceCurveSet{copy.num_vertices(), {o->results[0].smoothed->curve}}, "result"));
}

}  // namespace
}  // namespace unfurl::viewer
