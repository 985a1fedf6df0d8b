#include "core/curves/smooth_surface_curve.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/curves/curve_meshes.h"
#include "core/curves/curve_turning.h"
#include "core/curves/draw_surface_curve.h"
#include "core/curves/surface_projection.h"
#include "core/error.h"

namespace unfurl {
namespace {

// The curve drawn through the surface points nearest to `xs`.
SurfaceCurve sketch(const MeshGraph& g, const std::vector<Eigen::Vector3d>& xs, bool closed) {
  const TriangleGrid grid = triangle_grid(*g.mesh);
  std::vector<SurfacePoint> picks;
  for (const auto& x : xs) picks.push_back(project_to_surface(grid, x).point);
  return draw_surface_curve(g, picks, closed);
}

void expect_on_surface(const TriMesh& m, const SurfaceCurve& c) {
  EXPECT_NO_THROW(check_surface_curves(m, SurfaceCurveSet{m.num_vertices(), {c}}, "result"));
}

// Farthest point of c from the polyline `initial`, by brute force.
double max_deviation(const TriMesh& m, const SurfaceCurve& c, const MatrixX3d& initial, bool closed) {
  const MatrixX3d X = positions(m, c);
  double d = 0;
  for (int i = 0; i < X.rows(); ++i) d = std::max(d, test::distance_to_polyline(X.row(i), initial, closed));
  return d;
}

// A sketch across a jittered plane: a staircase of edges between two picked points.
struct PlaneCase {
  TriMesh mesh = test::jittered_plane(30, 30.0, 0.3, 7);
  MeshGraph g = mesh_graph(mesh);
  SurfaceCurve curve = sketch(g, {{3.2, 5.1, 0}, {26.7, 24.3, 0}}, false);
};

// Largest distance of the points of X from the line through its first and last rows.
double off_chord(const MatrixX3d& X) {
  const Eigen::Vector3d a = X.row(0), u = (X.row(X.rows() - 1).transpose() - a).normalized();
  double off = 0;
  for (int i = 0; i < X.rows(); ++i) {
    const Eigen::Vector3d d = X.row(i).transpose() - a;
    off = std::max(off, (d - d.dot(u) * u).norm());
  }
  return off;
}

// A loop sketched around the sphere of radius R near the great circle normal to `n`: 24 picks
// alternately `wobble` mm above and below it, joined by shortest edge paths.
std::vector<Eigen::Vector3d> wobbly_loop(double R, const Eigen::Vector3d& n, double wobble, int picks = 24) {
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Eigen::Vector3d> xs;
  for (int k = 0; k < picks; ++k) {
    const double a = 2 * M_PI * k / picks;
    xs.push_back((R * (std::cos(a) * u + std::sin(a) * v) + (k % 2 ? wobble : -wobble) * n).normalized() * R);
  }
  return xs;
}

double max_off_plane(const MatrixX3d& X, const Eigen::Vector3d& n) {
  double d = 0;
  for (int i = 0; i < X.rows(); ++i) d = std::max(d, std::abs(X.row(i).dot(n)));
  return d;
}

TEST(SmoothSurfaceCurve, OnAPlaneSmoothsToTheStraightSegmentWhenTheBoundAllows) {
  PlaneCase p;
  SmoothCurveOptions o;
  o.max_deviation = 10;
  o.max_iterations = 3000;
  o.min_decrease = 0;
  const SmoothCurveResult r = smooth_surface_curve(p.g, p.curve, o);
  expect_on_surface(p.mesh, r.curve);
  EXPECT_TRUE(r.problems.empty());  // min_decrease 0: it ends when no point moves any more
  EXPECT_EQ(r.stop, SmoothStop::converged);
  const MatrixX3d X0 = positions(p.mesh, p.curve), X = positions(p.mesh, r.curve);
  const double chord = (X.row(X.rows() - 1) - X.row(0)).norm();
  std::printf(
      "plane: iterations %d (best %d) %s, turning %.4f -> %.4f, off the chord %.4f -> %.4f mm, length %.4f -> %.4f "
      "(chord %.4f)\n",
      r.iterations, r.best_iteration, smooth_stop_name(r.stop), r.turning_before, r.turning_after, off_chord(X0),
      off_chord(X), r.length_before, r.length_after, chord);
  // Measured: 2.75 mm -> 0.0013 mm off the chord, turning 15.4 -> 0.0007 rad, length = chord to 1e-5.
  EXPECT_LT(off_chord(X), 0.01);
  EXPECT_LT(r.length_after, chord * (1 + 1e-4));
  EXPECT_LT(r.turning_after, 0.01);
}

TEST(SmoothSurfaceCurve, OnASphereAJaggedLoopNearAGreatCircleConvergesTowardTheCircle) {
  const double R = 10;
  const TriMesh m = test::icosphere(4, R);
  const MeshGraph g = mesh_graph(m);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 1).normalized();
  const SurfaceCurve c = sketch(g, wobbly_loop(R, n, 0.8), true);
  SmoothCurveOptions o;
  o.max_deviation = 3;
  o.max_iterations = 1000;
  const SmoothCurveResult r = smooth_surface_curve(g, c, o);
  expect_on_surface(m, r.curve);
  const double off0 = max_off_plane(positions(m, c), n), off = max_off_plane(positions(m, r.curve), n);
  std::printf(
      "sphere: iterations %d %s, points %zu -> %zu, mean |kg| %.4f -> %.4f /mm, off the great circle's plane %.4f -> "
      "%.4f mm\n",
      r.iterations, smooth_stop_name(r.stop), c.points.size(), r.curve.points.size(), r.mean_kg_before, r.mean_kg_after,
      off0, off);
  EXPECT_LT(off, off0 / 3);
  EXPECT_LT(r.mean_kg_after, r.mean_kg_before / 5);
  EXPECT_NEAR(r.length_after, 2 * M_PI * R, 0.02 * 2 * M_PI * R);
}

TEST(SmoothSurfaceCurve, NoPointLeavesTheEnvelopeAndTheBoundIsReached) {
  PlaneCase p;
  const MatrixX3d X0 = positions(p.mesh, p.curve);
  for (double D : {0.1, 0.3, 1.0}) {
    SmoothCurveOptions o;
    o.max_deviation = D;
    const SmoothCurveResult r = smooth_surface_curve(p.g, p.curve, o);
    expect_on_surface(p.mesh, r.curve);
    const double dev = max_deviation(p.mesh, r.curve, X0, false);
    std::printf("bound %.2f: deviation reached %.4f (reported %.4f), turning %.3f -> %.3f\n", D, dev, r.max_deviation,
                r.turning_before, r.turning_after);
    EXPECT_LE(dev, D * (1 + 1e-12));
    EXPECT_GT(dev, 0.5 * D);  // the bound is what holds the curve: it can fail
    EXPECT_NEAR(r.max_deviation, dev, 1e-12);
  }
}

// Farthest point of any segment of c from the polyline `initial`, sampled every 1/200 of each segment.
double max_segment_deviation(const TriMesh& m, const SurfaceCurve& c, const MatrixX3d& initial, bool closed) {
  const MatrixX3d X = positions(m, c);
  double d = 0;
  const Eigen::Index n = X.rows();
  for (Eigen::Index i = 0; i + 1 < n || (c.closed && i < n); ++i)
    for (int k = 0; k <= 200; ++k)
      d = std::max(
          d, test::distance_to_polyline(X.row(i) + (k / 200.0) * (X.row((i + 1) % n) - X.row(i)), initial, closed));
  return d;
}

TEST(SmoothSurfaceCurve, NoSegmentLeavesTheEnvelope) {
  // A tight envelope on a coarse mesh (segments of up to 3 mm across triangles, bound 0.15 to 0.6
  // mm): chords that cut the corners of the staircase would leave it between their ends.
  const TriMesh m = test::jittered_plane(10, 30.0, 0.3, 9);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, {{1.0, 2.0, 0}, {29.0, 27.0, 0}}, false);
  const MatrixX3d X0 = positions(m, c);
  for (double D : {0.15, 0.3, 0.6}) {
    SmoothCurveOptions o;
    o.max_deviation = D;
    const SmoothCurveResult r = smooth_surface_curve(g, c, o);
    expect_on_surface(m, r.curve);
    const double seg = max_segment_deviation(m, r.curve, X0, false);
    std::printf("bound %.2f: points %.4f, segments %.4f (reported %.4f), turning %.3f -> %.3f\n", D,
                max_deviation(m, r.curve, X0, false), seg, r.max_segment_deviation, r.turning_before, r.turning_after);
    EXPECT_LE(seg, D * (1 + 1e-9));
    EXPECT_NEAR(r.max_segment_deviation, seg, 1e-3 * D);  // sampling error of the brute force
    EXPECT_GE(r.max_segment_deviation, r.max_deviation);
    EXPECT_LT(r.turning_after, 0.8 * r.turning_before);  // the bound holds it, but it still smooths
    EXPECT_TRUE(r.problems.empty());
  }
}

TEST(SmoothSurfaceCurve, ALargerBalanceKeepsTheCurveCloserAndLessSmooth) {
  PlaneCase p;
  const MatrixX3d X0 = positions(p.mesh, p.curve);
  SmoothCurveOptions o;
  o.max_deviation = 2;
  const SmoothCurveResult r0 = smooth_surface_curve(p.g, p.curve, o);
  o.balance = 0.8;
  const SmoothCurveResult r1 = smooth_surface_curve(p.g, p.curve, o);
  expect_on_surface(p.mesh, r1.curve);
  const double d0 = max_deviation(p.mesh, r0.curve, X0, false), d1 = max_deviation(p.mesh, r1.curve, X0, false);
  std::printf("balance 0: deviation %.4f turning %.4f; balance 0.8: deviation %.4f turning %.4f\n", d0,
              r0.turning_after, d1, r1.turning_after);
  EXPECT_LT(d1, d0);
  EXPECT_GT(r1.turning_after, r0.turning_after);
  EXPECT_LT(r1.turning_after, r1.turning_before);
}

TEST(SmoothSurfaceCurve, ReturnsTheIterateOfLeastTurningBelowTheInputs) {
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, wobbly_loop(10, Eigen::Vector3d::UnitZ(), 1.0), true);
  SmoothCurveOptions o;
  o.max_deviation = 2;
  const SmoothCurveResult r = smooth_surface_curve(g, c, o);
  ASSERT_EQ(r.turning_history.size(), static_cast<size_t>(r.iterations) + 1);
  const double least = *std::min_element(r.turning_history.begin(), r.turning_history.end());
  EXPECT_DOUBLE_EQ(r.turning_after, least);
  EXPECT_DOUBLE_EQ(r.turning_history[static_cast<size_t>(r.best_iteration)], least);
  EXPECT_LE(r.turning_history[0], r.turning_before + 1e-9);
  EXPECT_EQ(r.stop, SmoothStop::converged);
  // Sweeps that raise the turning exist (points passing vertices); count them for the record.
  int rises = 0;
  for (size_t k = 1; k < r.turning_history.size(); ++k) rises += r.turning_history[k] > r.turning_history[k - 1];
  std::printf("history: %zu sweeps, %d rises, best at %d\n", r.turning_history.size() - 1, rises, r.best_iteration);
}

TEST(SmoothSurfaceCurve, SpacingStaysWithinTheDocumentedBounds) {
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, wobbly_loop(10, Eigen::Vector3d(1, 1, 1).normalized(), 0.8), true);
  SmoothCurveOptions o;
  o.max_deviation = 2;
  const SmoothCurveResult r = smooth_surface_curve(g, c, o);
  const auto& P = r.curve.points;
  double worst_low = INFINITY, worst_high = 0;
  for (size_t i = 0; i < P.size(); ++i) {
    const SurfacePoint &p = P[i], &q = P[(i + 1) % P.size()];
    int f = -1;
    for (int ff = 0; ff < m.num_faces() && f < 0; ++ff) {
      const auto holds = [&](const SurfacePoint& x) {
        const auto has = [&](int v) { return m.F(ff, 0) == v || m.F(ff, 1) == v || m.F(ff, 2) == v; };
        return x.kind == SurfacePoint::Kind::Vertex ? has(x.v0) : has(x.v0) && has(x.v1);
      };
      if (holds(p) && holds(q)) f = ff;
    }
    ASSERT_GE(f, 0);
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), cc = m.V.row(m.F(f, 2));
    const double area2 = (b - a).cross(cc - a).norm();
    const double longest = std::max({(b - a).norm(), (cc - b).norm(), (a - cc).norm()});
    const double h_min = area2 / longest;
    const double d = (position(m, p) - position(m, q)).norm();
    worst_low = std::min(worst_low, d / (o.snap * h_min));
    worst_high = std::max(worst_high, d / longest);
  }
  std::printf("spacing: min %.3f x snap h_min, max %.3f x longest edge\n", worst_low, worst_high);
  EXPECT_GE(worst_low, 1.0);
  EXPECT_LE(worst_high, 1.0 + 1e-12);
}

TEST(SmoothSurfaceCurve, ANoisyMeshStillSmooths) {
  const double R = 10;
  const TriMesh m = test::noisy(test::icosphere(4, R), 0.2, 0.3, 17);
  const MeshGraph g = mesh_graph(m);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 1).normalized();
  const SurfaceCurve c = sketch(g, wobbly_loop(R, n, 0.8), true);
  SmoothCurveOptions o;
  o.max_deviation = 2;
  const SmoothCurveResult r = smooth_surface_curve(g, c, o);
  expect_on_surface(m, r.curve);
  EXPECT_TRUE(r.problems.empty());
  const double off0 = max_off_plane(positions(m, c), n), off = max_off_plane(positions(m, r.curve), n);
  std::printf("noisy sphere: %d sweeps, mean |kg| %.4f -> %.4f, off the plane %.4f -> %.4f, deviation %.4f\n",
              r.iterations, r.mean_kg_before, r.mean_kg_after, off0, off, r.max_deviation);
  EXPECT_LT(r.mean_kg_after, r.mean_kg_before / 3);
  EXPECT_LT(off, off0 / 2);
  EXPECT_LE(max_deviation(m, r.curve, positions(m, c), true), o.max_deviation * (1 + 1e-12));
}

TEST(SmoothSurfaceCurve, TheSameSketchOnTwoTriangulationsEndsClose) {
  const double R = 10;
  const TriMesh a = test::icosphere(4, R), b = test::uv_sphere(48, 96, R);
  const MeshGraph ga = mesh_graph(a), gb = mesh_graph(b);
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.2, 1).normalized();
  const std::vector<Eigen::Vector3d> xs = wobbly_loop(R, n, 0.8);
  const SurfaceCurve ca = sketch(ga, xs, true), cb = sketch(gb, xs, true);
  SmoothCurveOptions o;
  o.max_deviation = 3;
  const SmoothCurveResult ra = smooth_surface_curve(ga, ca, o), rb = smooth_surface_curve(gb, cb, o);
  expect_on_surface(a, ra.curve);
  expect_on_surface(b, rb.curve);
  const double before = test::hausdorff(positions(a, ca), true, positions(b, cb), true, 0.05);
  const double after = test::hausdorff(positions(a, ra.curve), true, positions(b, rb.curve), true, 0.05);
  std::printf("two triangulations: Hausdorff %.4f mm before, %.4f mm after smoothing\n", before, after);
  // Measured 2.22 mm before and 0.73 mm after: each result is within about half an edge of the great
  // circle, so they stay within 1.5 mean edge lengths of the coarser mesh of each other.
  EXPECT_LT(after, 0.4 * before);
  EXPECT_LT(after, 1.5 * std::max(ga.mean_edge, gb.mean_edge));
}

// The history of the total turning never rises: each sweep's value at most the one before plus 1e-12
// of the first. Every step is taken only when the terms it changes do not rise in sum, so what is
// left is the rounding of the sums: a total of n terms >= 0 is off by at most (n - 1) 2^-53 of
// itself, under 1.2e-13 of the input's turning for the few hundred to thousand points here.
void expect_turning_never_rises(const SmoothCurveResult& r, const std::string& what) {
  ASSERT_EQ(r.turning_history.size(), static_cast<size_t>(r.iterations) + 1) << what;
  const double allow = 1e-12 * r.turning_history[0];
  int rises = 0;
  double worst = -INFINITY;
  for (size_t k = 1; k < r.turning_history.size(); ++k) {
    const double d = r.turning_history[k] - r.turning_history[k - 1];
    worst = std::max(worst, d);
    rises += d > allow;
  }
  std::printf(
      "%s: %d steps of %d sweeps (%s, returned %d), turning %.4f -> %.4f rad, largest change per step %.3g, points "
      "%zu\n",
      what.c_str(), r.iterations, r.sweeps, smooth_stop_name(r.stop), r.best_iteration, r.turning_before,
      r.turning_after, worst, r.curve.points.size());
  EXPECT_EQ(rises, 0) << what;
  // The result is the last sweep or one whose turning is within rounding of the last.
  const double returned = r.turning_history[static_cast<size_t>(r.best_iteration)];
  EXPECT_DOUBLE_EQ(r.turning_after, returned) << what;
  EXPECT_LE(returned, r.turning_history.back() + 1e-300) << what;
  EXPECT_LE(r.turning_history.back() - returned, allow) << what;
  EXPECT_LE(r.turning_history[0], r.turning_before + 1e-9) << what;
  EXPECT_TRUE(r.problems.empty()) << what;
}

// The never-rises checks, each run in two modes: `monotone` (one sweep a step) and the default
// (compound steps of free sweeps, else a checked sweep). `what` is prefixed with "default, " for the
// default.
SmoothCurveOptions never_rises_options(bool monotone, double D) {
  SmoothCurveOptions o;
  o.monotone = monotone;
  o.max_deviation = D;
  return o;
}

std::string mode_label(bool monotone, const std::string& what) { return (monotone ? "" : "default, ") + what; }

void plane_never_rises(bool monotone) {
  PlaneCase p;
  for (double D : {0.1, 0.3, 1.0, 2.0})
    expect_turning_never_rises(smooth_surface_curve(p.g, p.curve, never_rises_options(monotone, D)),
                               mode_label(monotone, "plane, D = " + std::to_string(D)));
}

void sphere_loops_never_rise(bool monotone) {
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve wobbly = sketch(g, wobbly_loop(10, Eigen::Vector3d::UnitZ(), 1.0), true);
  const SurfaceCurve tilted = sketch(g, wobbly_loop(10, Eigen::Vector3d(0.3, -0.2, 1).normalized(), 0.8), true);
  for (double D : {0.5, 1.0, 2.0, 3.0}) {
    const SmoothCurveOptions o = never_rises_options(monotone, D);
    expect_turning_never_rises(smooth_surface_curve(g, wobbly, o),
                               mode_label(monotone, "sphere loop, D = " + std::to_string(D)));
    expect_turning_never_rises(smooth_surface_curve(g, tilted, o),
                               mode_label(monotone, "tilted sphere loop, D = " + std::to_string(D)));
  }
}

void noisy_sphere_never_rises(bool monotone) {
  const TriMesh m = test::noisy(test::icosphere(4, 10), 0.2, 0.3, 17);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, wobbly_loop(10, Eigen::Vector3d(0.3, -0.2, 1).normalized(), 0.8), true);
  for (double D : {0.5, 1.0, 2.0, 3.0})
    expect_turning_never_rises(smooth_surface_curve(g, c, never_rises_options(monotone, D)),
                               mode_label(monotone, "noisy sphere, D = " + std::to_string(D)));
}

void benchmarks_sphere_never_rises(bool monotone) {
  // bench/bench_curves.cpp's case on a coarser sphere (radius 100 mm, 112 x 112 instead of 224 x 224):
  // a tilted loop with a wave of 16 periods, 8 mm high, sketched by 128 picks.
  const TriMesh m = test::uv_sphere(112, 112, 100.0);
  const MeshGraph g = mesh_graph(m);
  const Eigen::Vector3d n = Eigen::Vector3d(0.4, -0.3, 1).normalized(), u = n.unitOrthogonal(), v = n.cross(u);
  std::vector<Eigen::Vector3d> xs;
  for (int k = 0; k < 128; ++k) {
    const double a = 2 * M_PI * k / 128;
    xs.push_back((100 * (std::cos(a) * u + std::sin(a) * v) + 8 * std::sin(16 * a) * n).normalized() * 100.0);
  }
  const SurfaceCurve c = sketch(g, xs, true);
  for (double D : {1.0, 3.0, 6.0}) {
    const SmoothCurveResult r = smooth_surface_curve(g, c, never_rises_options(monotone, D));
    expect_turning_never_rises(r, mode_label(monotone, "benchmark's sphere (112 x 112), D = " + std::to_string(D)));
    // It smooths, the bound holding it: well below the input's turning, and the bound reached.
    EXPECT_LT(r.turning_after, 0.5 * r.turning_before);
    EXPECT_GT(r.max_deviation, 0.5 * D);
  }
}

void balance_never_rises(bool monotone) {
  PlaneCase p;
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, wobbly_loop(10, Eigen::Vector3d(0.3, -0.2, 1).normalized(), 0.8), true);
  for (double beta : {0.3, 0.8}) {
    SmoothCurveOptions o = never_rises_options(monotone, 2);
    o.balance = beta;
    expect_turning_never_rises(smooth_surface_curve(p.g, p.curve, o),
                               mode_label(monotone, "plane, balance " + std::to_string(beta)));
    expect_turning_never_rises(smooth_surface_curve(g, c, o),
                               mode_label(monotone, "sphere loop, balance " + std::to_string(beta)));
  }
}

TEST(SmoothSurfaceCurve, TheTurningNeverRisesOnThePlane) { plane_never_rises(true); }

// It does not stall: run until still, as OnAPlaneSmoothsToTheStraightSegmentWhenTheBoundAllows, it
// meets the same bounds (measured, monotone: 2563 sweeps, the free sweeps 68; turning 0.0009 rad,
// 0.0028 mm off the chord; default: 35 steps of 88 sweeps, 0.0000 rad, 0.0000 mm).
void plane_reaches_the_straight_segment(bool monotone) {
  PlaneCase p;
  SmoothCurveOptions o = never_rises_options(monotone, 10);
  o.max_iterations = 4000;
  o.min_decrease = 0;
  const SmoothCurveResult r = smooth_surface_curve(p.g, p.curve, o);
  expect_turning_never_rises(r, mode_label(monotone, "plane, D = 10, until still"));
  EXPECT_EQ(r.stop, SmoothStop::converged);
  const MatrixX3d X = positions(p.mesh, r.curve);
  const double chord = (X.row(X.rows() - 1) - X.row(0)).norm();
  EXPECT_LT(off_chord(X), 0.01);
  EXPECT_LT(r.length_after, chord * (1 + 1e-4));
  EXPECT_LT(r.turning_after, 0.01);
}

TEST(SmoothSurfaceCurve, TheMonotoneSmoothingReachesTheStraightSegmentOnThePlane) {
  plane_reaches_the_straight_segment(true);
}

TEST(SmoothSurfaceCurve, TheTurningNeverRisesOnTheSphereLoops) { sphere_loops_never_rise(true); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesOnTheNoisySphere) { noisy_sphere_never_rises(true); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesOnTheBenchmarksSphere) { benchmarks_sphere_never_rises(true); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesWithABalance) { balance_never_rises(true); }

// The same checks for the default options (compound steps of free sweeps, else a checked sweep):
// the history never rises there either, on every case above.
TEST(SmoothSurfaceCurve, TheTurningNeverRisesByDefaultOnThePlane) {
  plane_never_rises(false);
  plane_reaches_the_straight_segment(false);
}

TEST(SmoothSurfaceCurve, TheTurningNeverRisesByDefaultOnTheSphereLoops) { sphere_loops_never_rise(false); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesByDefaultOnTheNoisySphere) { noisy_sphere_never_rises(false); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesByDefaultOnTheBenchmarksSphere) { benchmarks_sphere_never_rises(false); }

TEST(SmoothSurfaceCurve, TheTurningNeverRisesByDefaultWithABalance) { balance_never_rises(false); }

// The sweeps' account: every sweep run is taken (free, alone or in a compound step of 2 to 10, or
// checked) or discarded (at most 10 before each checked sweep), and each step of the history is
// one free sweep, one compound step or one checked sweep; `monotone` makes no compound step, `free`
// takes every sweep as it comes. Here (the loop of ReturnsTheIterateOfLeastTurningBelowTheInputs,
// whose free history rises in 25 of 52 sweeps) the default ends below the free iteration's least.
TEST(SmoothSurfaceCurve, EverySweepRunIsTakenOrDiscarded) {
  const TriMesh m = test::icosphere(4, 10);
  const MeshGraph g = mesh_graph(m);
  const SurfaceCurve c = sketch(g, wobbly_loop(10, Eigen::Vector3d::UnitZ(), 1.0), true);
  SmoothCurveOptions o;
  o.max_deviation = 2;
  SmoothCurveOptions mono = o, f = o;
  mono.monotone = true;
  f.free = true;
  const SmoothCurveResult r = smooth_surface_curve(g, c, o), rm = smooth_surface_curve(g, c, mono),
                          rf = smooth_surface_curve(g, c, f);
  for (const SmoothCurveResult* x : {&r, &rm}) {
    EXPECT_EQ(x->sweeps, x->free_sweeps + x->discarded_sweeps + x->checked_sweeps);
    const int free_steps = x->iterations - x->checked_sweeps;
    EXPECT_GE(free_steps, x->compound_steps);
    EXPECT_GE(x->free_sweeps, free_steps + x->compound_steps);  // a compound step has 2 sweeps or more
    EXPECT_LE(x->free_sweeps, free_steps + 9 * x->compound_steps);
    EXPECT_LE(x->discarded_sweeps, 10 * x->checked_sweeps);
  }
  EXPECT_GT(r.compound_steps, 0);
  EXPECT_EQ(rm.compound_steps, 0);
  EXPECT_LE(rm.discarded_sweeps, rm.checked_sweeps);
  EXPECT_EQ(rf.sweeps, rf.iterations);
  EXPECT_EQ(rf.free_sweeps + rf.discarded_sweeps + rf.checked_sweeps + rf.compound_steps, 0);
  int rises = 0;
  for (size_t k = 1; k < rf.turning_history.size(); ++k) rises += rf.turning_history[k] > rf.turning_history[k - 1];
  std::printf(
      "free: %d sweeps, %d rises, least %.4f at %d; default: %d steps, %d sweeps run (%d free in %d steps, %d "
      "of them compound; %d discarded, %d checked), %.4f; monotone: %d steps, %.4f\n",
      rf.iterations, rises, rf.turning_after, rf.best_iteration, r.iterations, r.sweeps, r.free_sweeps,
      r.iterations - r.checked_sweeps, r.compound_steps, r.discarded_sweeps, r.checked_sweeps, r.turning_after,
      rm.iterations, rm.turning_after);
  EXPECT_GT(rises, 0);
  EXPECT_LT(r.turning_after, rf.turning_after);
  SmoothCurveOptions both = mono;
  both.free = true;
  EXPECT_THROW(smooth_surface_curve(g, c, both), InvalidInput);
}

TEST(SmoothSurfaceCurve, RefusesOptionsOutOfRangeAndCurvesOffTheMesh) {
  PlaneCase p;
  SmoothCurveOptions o;
  o.max_deviation = 0;
  EXPECT_THROW(smooth_surface_curve(p.g, p.curve, o), InvalidInput);
  o.max_deviation = 1;
  o.balance = 1;
  EXPECT_THROW(smooth_surface_curve(p.g, p.curve, o), InvalidInput);
  SurfaceCurve bad = p.curve;
  bad.points[1] = SurfacePoint::at_vertex(p.mesh.num_vertices() + 3);
  EXPECT_THROW(smooth_surface_curve(p.g, bad, {}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
