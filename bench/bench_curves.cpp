// Curves on meshes (issue 14): smoothing curves of about 500 and over 1000 points on a 100k-triangle sphere,
// drawing it (A* legs) against drawing it by one full Dijkstra per leg (the baseline of the same
// run), projecting its picks, and cutting a real mesh along curves and flattening its pieces.
// build/bench/unfurl_curve_bench; the table of bench/README.md comes from bench/run_curve_bench.sh,
// which sets UNFURL_CGAL_MESH_DIR (libcgal-demo's data/meshes, extracted by the test build).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "core/curves/cut_along_curves.h"
#include "core/curves/draw_surface_curve.h"
#include "core/curves/isoline_curves.h"
#include "core/curves/smooth_surface_curve.h"
#include "core/curves/surface_projection.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/flatten_cut.h"
#include "core/flatten/mesh/mesh_graph.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/io/mesh_file.h"
#include "core/mesh/sphere_mesh.h"

namespace {

using namespace unfurl;

constexpr int kLongPicks = 384, kLongPeriods = 48;
constexpr double kLongHeight = 8.0;

struct Case {
  TriMesh mesh = uv_sphere_mesh(224, 224, 100.0);  // 99 904 triangles, edges about 1.4-2.8 mm
  MeshGraph g = mesh_graph(mesh);
  TriangleGrid grid = triangle_grid(mesh);
  std::vector<Eigen::Vector3d> xs;
  std::vector<SurfacePoint> picks;
  SurfaceCurve curve;
  // A tilted loop with a wave of `periods` periods, `height` mm high, sketched by `count` picks.
  Case(int count, int periods, double height) {
    const Eigen::Vector3d n = Eigen::Vector3d(0.4, -0.3, 1).normalized(), u = n.unitOrthogonal(), v = n.cross(u);
    for (int k = 0; k < count; ++k) {
      const double a = 2 * M_PI * k / count;
      xs.push_back((100 * (std::cos(a) * u + std::sin(a) * v) + height * std::sin(periods * a) * n).normalized() *
                   100.0);
    }
    for (const auto& x : xs) picks.push_back(project_to_surface(grid, x).point);
    curve = draw_surface_curve(g, picks, true);
  }
};

// 128 picks, 16 periods 8 mm high: a curve of 479 points.
const Case& the_case() {
  static const Case c(128, 16, 8.0);  // benchmark fixture, built once
  return c;
}

// The size: 384 picks, 48 periods 8 mm high, a curve of over 1000 points on the same sphere.
const Case& the_long_case() {
  static const Case c(kLongPicks, kLongPeriods, kLongHeight);  // benchmark fixture, built once
  return c;
}

void BM_DrawCurve(benchmark::State& state) {
  const Case& c = the_case();
  for (auto _ : state) benchmark::DoNotOptimize(draw_surface_curve(c.g, c.picks, true));
  state.counters["points"] = static_cast<double>(c.curve.points.size());
  state.counters["faces"] = c.mesh.num_faces();
}

// The drawing as it was before A*: one full Dijkstra (edge_distances, no early exit) per leg, the
// path read back from its parents. The baseline of the table.
void BM_DrawCurveDijkstra(benchmark::State& state) {
  const Case& c = the_case();
  std::vector<int> vert;
  for (const SurfacePoint& p : c.picks) {
    int k = 0;
    p.bary.maxCoeff(&k);
    vert.push_back(p.kind == SurfacePoint::Kind::Face     ? c.mesh.F(p.face, k)
                   : p.kind == SurfacePoint::Kind::Vertex ? p.v0
                                                          : (p.t <= 0.5 ? p.v0 : p.v1));
  }
  size_t points = 0;
  for (auto _ : state) {
    std::vector<int> curve;
    std::vector<int> parent;
    for (size_t k = 0; k < vert.size(); ++k) {
      const int a = vert[k], b = vert[(k + 1) % vert.size()];
      if (a == b) continue;
      edge_distances(c.g, {a}, {}, &parent);
      std::vector<int> leg;
      for (int v = b; v != a; v = parent[static_cast<size_t>(v)]) leg.push_back(v);
      curve.insert(curve.end(), leg.rbegin(), leg.rend());
    }
    points = curve.size();
    benchmark::DoNotOptimize(curve.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["faces"] = c.mesh.num_faces();
}

void BM_ProjectPicks(benchmark::State& state) {
  const Case& c = the_case();
  for (auto _ : state)
    for (const auto& x : c.xs) benchmark::DoNotOptimize(project_to_surface(c.grid, x));
  state.counters["faces"] = c.mesh.num_faces();
}

enum class Mode { standard, monotone, free };

void smooth_curve(benchmark::State& state, const Case& c, Mode mode) {
  SmoothCurveOptions o;
  o.monotone = mode == Mode::monotone;
  o.free = mode == Mode::free;
  o.max_deviation = static_cast<double>(state.range(0));
  SmoothCurveResult r;
  for (auto _ : state) {
    r = smooth_surface_curve(c.g, c.curve, o);
    benchmark::DoNotOptimize(r.curve.points.data());
  }
  state.counters["points_in"] = static_cast<double>(c.curve.points.size());
  state.counters["points_out"] = static_cast<double>(r.curve.points.size());
  state.counters["sweeps"] = r.iterations;
  state.counters["sweeps_run"] = r.sweeps;
  state.counters["turning_before"] = r.turning_before;
  state.counters["turning_after"] = r.turning_after;
  state.counters["deviation"] = r.max_deviation;                  // farthest point from the initial curve, mm
  state.counters["segment_deviation"] = r.max_segment_deviation;  // farthest point of any segment, mm
  state.counters["problems"] = static_cast<double>(r.problems.size());
  state.counters["faces"] = c.mesh.num_faces();
}

void BM_SmoothCurve(benchmark::State& state) { smooth_curve(state, the_case(), Mode::standard); }
void BM_SmoothCurveMonotone(benchmark::State& state) { smooth_curve(state, the_case(), Mode::monotone); }
void BM_SmoothCurveFree(benchmark::State& state) { smooth_curve(state, the_case(), Mode::free); }
void BM_SmoothLongCurve(benchmark::State& state) { smooth_curve(state, the_long_case(), Mode::standard); }
void BM_SmoothLongCurveMonotone(benchmark::State& state) { smooth_curve(state, the_long_case(), Mode::monotone); }
void BM_SmoothLongCurveFree(benchmark::State& state) { smooth_curve(state, the_long_case(), Mode::free); }

// A real disc (libcgal-demo's mushroom.off) cut along 4 isolines of x into 5 strips; range(0) = 0:
// the cut alone, 1: the cut and LSCM on its pieces (flatten_cut).
struct CutCase {
  TriMesh mesh;
  SurfaceCurveSet curves;
  std::string error;
  CutCase() {
    const char* dir = std::getenv("UNFURL_CGAL_MESH_DIR");
    const std::string path = std::string(dir ? dir : "build/cgal_data/data/meshes") + "/mushroom.off";
    if (!std::ifstream(path)) {
      error = path + ": not found (set UNFURL_CGAL_MESH_DIR to libcgal-demo's data/meshes)";
      return;
    }
    mesh = read_mesh(path);
    const Eigen::VectorXd x = mesh.V.col(0);
    curves = isoline_curves(mesh, x, isoline_levels(x.minCoeff(), x.maxCoeff(), 4), "x");
  }
};

const CutCase& the_cut_case() {
  static const CutCase c;  // benchmark fixture, built once
  return c;
}

void BM_CutAndFlatten(benchmark::State& state) {
  const CutCase& c = the_cut_case();
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    return;
  }
  const bool flatten = state.range(0) == 1;
  size_t pieces = 0, charts = 0, problems = 0;
  for (auto _ : state) {
    const CutResult cut = cut_along_curves(c.mesh, c.curves, "mushroom-isolines");
    pieces = cut.pieces.size();
    if (flatten) {
      const Flattening f = flatten_cut(cut, "lscm");
      charts = f.charts.size();
      problems = check_flattening(f).size();
      benchmark::DoNotOptimize(f.charts.data());
    }
    benchmark::DoNotOptimize(cut.mesh.V.data());
  }
  state.counters["faces"] = c.mesh.num_faces();
  state.counters["curves"] = static_cast<double>(c.curves.curves.size());
  state.counters["pieces"] = static_cast<double>(pieces);
  if (flatten) state.counters["charts"] = static_cast<double>(charts);
  if (flatten) state.counters["problems"] = static_cast<double>(problems);
}

}  // namespace

BENCHMARK(BM_DrawCurveDijkstra)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DrawCurve)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ProjectPicks)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothCurve)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothCurveMonotone)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothCurveFree)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothLongCurve)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothLongCurveMonotone)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SmoothLongCurveFree)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CutAndFlatten)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
