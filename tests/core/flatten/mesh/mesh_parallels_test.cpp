// The parallels and transversals of the first seed on meshes (mesh_parallels.h): the heat-method
// distance bands are the grid's curves on a triangulated grid (so the reduction to the grid method
// holds for them, mesh_growth_test.cpp), their transversals descend strictly, and on graded
// triangulations of developable surfaces, where hop rings are not distance level sets, they develop
// the surface closer to its exact development than hop rings do.
#include "core/flatten/mesh/mesh_parallels.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cmath>
#include <cstdio>
#include <functional>

#include "core/flatten/grid/grid_piece.h"
#include "core/flatten/mesh/mesh_growth.h"
#include "core/geometry/heat_geodesic.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/sampled_grid.h"
#include "core/surface/sphere.h"
#include "core/surface/torus.h"

namespace unfurl {
namespace {

constexpr double kNoLimit = 1e9;

std::vector<int> grid_curve(const SampledGrid& g, bool family_u, int index) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  std::vector<int> path;
  if (family_u) {
    for (int j = 0; j < g.nv; ++j) path.push_back(weld[g.index(index, j)]);
  } else {
    for (int i = 0; i < g.nu; ++i) path.push_back(weld[g.index(i, index)]);
  }
  return path;
}

// On a triangulated grid with a grid curve whose transversals are the distance's gradient lines, the
// heat bands are the hop rings (the grid's curves C_i.) and the steepest descent picks the hop
// parents (the grid neighbour of the previous curve): the heat distance's discretisation error at
// the vertices stays below half a band, which is what the rounding to bands needs.
void expect_bands_are_grid_curves(const char* name, const SampledGrid& g, bool family_u, int index) {
  const TriMesh mesh = grid_to_mesh(g);
  const MeshGraph graph = mesh_graph(mesh);
  const std::vector<int> curve = grid_curve(g, family_u, index);
  const std::vector<unsigned char> all(static_cast<size_t>(mesh.num_faces()), 1);
  const MeshParallels hops = hop_parallels(graph, curve, all);
  const MeshParallels heat = ParallelsMaker(ParallelsRule::Marching)(graph, curve, all);
  ASSERT_EQ(heat.rule, ParallelsRule::Marching) << name;  // the fast-marching distance's bands
  ASSERT_GT(heat.spacing, 0) << name;
  double worst = 0;  // max |d / h - hop| over the vertices
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    const size_t k = static_cast<size_t>(v);
    worst = std::max(worst, std::abs(heat.distance[k] / heat.spacing - hops.band[k]));
    EXPECT_EQ(heat.band[k], hops.band[k]) << name << ": vertex " << v;
    EXPECT_EQ(heat.parent[k], hops.parent[k]) << name << ": vertex " << v;
  }
  std::printf("%s: %d vertices, spacing %.4g mm, max |d/h - hops| %.3g\n", name, mesh.num_vertices(), heat.spacing,
              worst);
  EXPECT_LT(worst, 0.5) << name;
}

// (The cone's grid curves from a generator are other generators, which are not level sets of the
// distance from it: there the bands differ from the grid's curves and only the placements reduce,
// mesh_growth_test.cpp.)
TEST(MeshParallels, MarchingBandsAreTheGridCurvesOnTriangulatedGrids) {
  for (int r : {1, 2}) {
    expect_bands_are_grid_curves("cylinder, a generator",
                                 sample_grid(*make_cylinder({50, 120, 180}), 16 * r + 1, 8 * r + 1), true, 8 * r);
    expect_bands_are_grid_curves("hemisphere, the equator",
                                 sample_grid(*make_hemisphere({50, 30}), 12 * r + 1, 6 * r + 1), false, 3 * r);
  }
}

// Every parent has a strictly smaller distance and is a neighbour, so every transversal ends; on a
// closed torus (a cut locus opposite the curve, heat smoothing near it) every vertex is in a band and
// all but the curve's have a parent.
TEST(MeshParallels, DistanceTransversalsDescendStrictlyAndEnd) {
  const TriMesh mesh = grid_to_mesh(sample_grid(*make_torus({60, 20}), 41, 17));
  const MeshGraph graph = mesh_graph(mesh);
  const std::vector<int> curve = {0, 1, 2, 3, 4, 5};
  for (size_t k = 1; k < curve.size(); ++k) ASSERT_GE(graph.entry(curve[k - 1], curve[k]), 0);
  const std::vector<unsigned char> all(static_cast<size_t>(mesh.num_faces()), 1);
  for (ParallelsRule rule : {ParallelsRule::Marching, ParallelsRule::Heat}) {
    const MeshParallels p = ParallelsMaker(rule)(graph, curve, all);
    ASSERT_EQ(p.rule, rule);  // made by the rule asked for (heat did not fall back to hop rings)
    int orphans = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v) {
      const size_t k = static_cast<size_t>(v);
      ASSERT_GE(p.band[k], 0) << v;
      const bool on_curve = std::find(curve.begin(), curve.end(), v) != curve.end();
      EXPECT_EQ(p.band[k] == 0, on_curve) << v;
      if (on_curve) continue;
      const int u = p.parent[k];
      if (u < 0) {
        ++orphans;
        continue;
      }
      EXPECT_GE(graph.entry(v, u), 0) << v;
      EXPECT_LT(p.distance[static_cast<size_t>(u)], p.distance[k]) << v;
      int steps = 0;
      for (int w = v; w >= 0 && p.band[static_cast<size_t>(w)] > 0; w = p.parent[static_cast<size_t>(w)]) ++steps;
      EXPECT_LE(steps, mesh.num_vertices()) << v;
    }
    EXPECT_EQ(orphans, 0);
  }
}

// A graded triangulation of a developable surface that is exactly developable: generators (straight
// lines on the surface) carry vertices at spacings that differ from one generator to the next (3 to
// 17 per generator), neighbouring generators joined by a zipper of long thin triangles. Two
// generators of a cylinder (parallel) or of a cone (through the apex) span a plane, so every strip is
// planar and the mesh's development is known exactly: `exact` holds it. The initial curve is the
// bottom boundary (a geodesic of the development, the parallels are the lines, resp. circles, at a
// distance from it); hop rings run up the coarse generators three to five times faster than up the
// fine ones.
struct Graded {
  TriMesh mesh;
  MatrixX2d exact;
  std::vector<double> dist;  // exact distance from the curve
  std::vector<int> curve;
};

Graded graded(bool cone) {
  const int columns = 13;
  const int counts[] = {3, 13, 5, 17, 4, 9};
  const double R = 50, H = 120, apex_z = 200, sweep = M_PI;
  std::vector<Eigen::Vector3d> base, dir;
  std::vector<double> length;
  for (int i = 0; i < columns; ++i) {
    const double t = sweep * i / (columns - 1);
    base.emplace_back(R * std::cos(t), R * std::sin(t), 0);
    const Eigen::Vector3d d =
        cone ? Eigen::Vector3d(Eigen::Vector3d(0, 0, apex_z) - base.back()) : Eigen::Vector3d(0, 0, 1);
    dir.push_back(d.normalized());
    length.push_back(cone ? 0.6 * d.norm() : H);
  }
  Graded g;
  std::vector<std::vector<int>> col(columns);
  std::vector<Eigen::Vector3d> V;
  std::vector<Eigen::Vector2d> flat;
  double x = 0, phi = 0;
  for (int i = 0; i < columns; ++i) {
    if (i > 0) {
      x += (base[static_cast<size_t>(i)] - base[static_cast<size_t>(i) - 1]).norm();
      phi += std::acos(std::clamp(dir[static_cast<size_t>(i)].dot(dir[static_cast<size_t>(i) - 1]), -1.0, 1.0));
    }
    const int m = counts[i % 6];
    const double slant = (Eigen::Vector3d(0, 0, apex_z) - base[static_cast<size_t>(i)]).norm();
    for (int j = 0; j < m; ++j) {
      // Interior points a little off the even spacing, differently on each generator.
      const double s = j == 0 || j == m - 1 ? 1.0 * j / (m - 1) : (j + 0.3 * std::sin(7.0 * i + 3.0 * j)) / (m - 1);
      const double t = s * length[static_cast<size_t>(i)];
      col[static_cast<size_t>(i)].push_back(static_cast<int>(V.size()));
      g.dist.push_back(t);
      V.push_back(base[static_cast<size_t>(i)] + t * dir[static_cast<size_t>(i)]);
      flat.push_back(cone ? Eigen::Vector2d((slant - t) * std::cos(phi), (slant - t) * std::sin(phi))
                          : Eigen::Vector2d(x, t));
    }
  }
  std::vector<Eigen::Vector3i> F;
  auto tparam = [&](int i, int v) {
    return (V[static_cast<size_t>(v)] - base[static_cast<size_t>(i)]).norm() / length[static_cast<size_t>(i)];
  };
  for (int i = 0; i + 1 < columns; ++i) {
    const std::vector<int>&a = col[static_cast<size_t>(i)], &b = col[static_cast<size_t>(i) + 1];
    size_t p = 0, q = 0;
    while (p + 1 < a.size() || q + 1 < b.size()) {
      const bool up_a = q + 1 >= b.size() || (p + 1 < a.size() && tparam(i, a[p + 1]) <= tparam(i + 1, b[q + 1]));
      // Counter-clockwise seen from outside: a (at the smaller angle), b, then up.
      if (up_a) {
        F.emplace_back(a[p], b[q], a[p + 1]);
        ++p;
      } else {
        F.emplace_back(a[p], b[q], b[q + 1]);
        ++q;
      }
    }
  }
  g.mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  g.exact.resize(static_cast<Eigen::Index>(V.size()), 2);
  for (size_t k = 0; k < V.size(); ++k) {
    g.mesh.V.row(static_cast<Eigen::Index>(k)) = V[k].transpose();
    g.exact.row(static_cast<Eigen::Index>(k)) = flat[k].transpose();
  }
  g.mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t k = 0; k < F.size(); ++k) g.mesh.F.row(static_cast<Eigen::Index>(k)) = F[k].transpose();
  for (int i = 0; i < columns; ++i) g.curve.push_back(col[static_cast<size_t>(i)].front());
  return g;
}

struct Outcome {
  size_t faces = 0;
  double position = 0;  // max |P - exact| after the best rigid motion, over the piece's diameter
  double edge = 0;      // mean relative flat edge-length error
  double cr = 0;        // the largest ring Cr
  int flipped = 0;
};

Outcome develop(const Graded& g, const ParallelsMaker& rule) {
  const MeshGraph graph = mesh_graph(g.mesh);
  const MeshPiece p =
      grow_mesh_piece(graph, g.curve, std::vector<unsigned char>(static_cast<size_t>(g.mesh.num_faces()), 1),
                      {kNoLimit, kNoLimit}, rule);
  Outcome o;
  o.faces = p.faces.size();
  for (double c : p.curve_metric) o.cr = std::max(o.cr, c);
  const Eigen::Index n = static_cast<Eigen::Index>(p.vertices.size());
  MatrixX2d Q(n, 2);
  for (Eigen::Index k = 0; k < n; ++k) Q.row(k) = g.exact.row(p.vertices[static_cast<size_t>(k)]);
  // Best rigid motion (a reflection allowed: the development's orientation is a convention) P ~ Q.
  const Eigen::RowVector2d cp = p.P.colwise().mean(), cq = Q.colwise().mean();
  const MatrixX2d A = p.P.rowwise() - cp, B = Q.rowwise() - cq;
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(A.transpose() * B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix2d Rm = svd.matrixU() * svd.matrixV().transpose();
  const double diameter = (Q.colwise().maxCoeff() - Q.colwise().minCoeff()).norm();
  for (Eigen::Index k = 0; k < n; ++k) o.position = std::max(o.position, (A.row(k) * Rm - B.row(k)).norm() / diameter);
  std::vector<int> local(static_cast<size_t>(g.mesh.num_vertices()), -1);
  for (size_t k = 0; k < p.vertices.size(); ++k) local[static_cast<size_t>(p.vertices[k])] = static_cast<int>(k);
  int edges = 0;
  for (int f : p.faces) {
    Eigen::Vector2d c[3];
    for (int j = 0; j < 3; ++j) c[j] = p.P.row(local[static_cast<size_t>(g.mesh.F(f, j))]).transpose();
    const Eigen::Vector2d u = c[1] - c[0], w = c[2] - c[0];
    if (!(u.x() * w.y() - u.y() * w.x() > 0)) ++o.flipped;
    for (int j = 0; j < 3; ++j) {
      const double l3 = (g.mesh.V.row(g.mesh.F(f, j)) - g.mesh.V.row(g.mesh.F(f, (j + 1) % 3))).norm();
      o.edge += std::abs((c[(j + 1) % 3] - c[j]).norm() - l3) / l3;
      ++edges;
    }
  }
  o.edge /= std::max(edges, 1);
  return o;
}

TEST(MeshParallels, MarchingBandsDevelopAGradedCylinderExactlyToItsRectangleWhereHopRingsDoNot) {
  const Graded g = graded(false);
  const Outcome fm = develop(g, ParallelsMaker(ParallelsRule::Marching));
  const Outcome heat = develop(g, ParallelsMaker(ParallelsRule::Heat));
  const Outcome hops = develop(g, ParallelsMaker(ParallelsRule::Hops));
  std::printf(
      "graded cylinder (%d faces): position error marching %.3g heat %.3g hops %.3g; mean edge error %.3g %.3g "
      "%.3g; max Cr %.3g %.3g %.3g\n",
      g.mesh.num_faces(), fm.position, heat.position, hops.position, fm.edge, heat.edge, hops.edge, fm.cr, heat.cr,
      hops.cr);
  for (const Outcome* o : {&fm, &heat, &hops}) {
    EXPECT_EQ(o->faces, static_cast<size_t>(g.mesh.num_faces()));
    EXPECT_EQ(o->flipped, 0);
  }
  // Exact distances, transversals straight down the generators: the rectangle, to rounding.
  EXPECT_LT(fm.position, 1e-12);
  EXPECT_LT(fm.edge, 1e-12);
  EXPECT_LT(fm.cr, 1e-12);
  // Hop parents turn across the strips onto the coarse generators: off by more than 1e-4.
  EXPECT_GT(hops.position, 1e-4);
}

// On the cone the cross angle with the base circle is not kept exactly by its tangent-plane
// projection (the generators meet the base chords at an angle), so no rule is exact; the marching
// bands still develop the edges closer to their lengths than hop rings.
TEST(MeshParallels, MarchingBandsDevelopAGradedConeWithLessEdgeErrorThanHopRings) {
  const Graded g = graded(true);
  const Outcome fm = develop(g, ParallelsMaker(ParallelsRule::Marching));
  const Outcome hops = develop(g, ParallelsMaker(ParallelsRule::Hops));
  std::printf(
      "graded cone (%d faces): position error marching %.3g hops %.3g; mean edge error %.3g %.3g; max Cr "
      "%.3g %.3g\n",
      g.mesh.num_faces(), fm.position, hops.position, fm.edge, hops.edge, fm.cr, hops.cr);
  EXPECT_EQ(fm.faces, static_cast<size_t>(g.mesh.num_faces()));
  EXPECT_EQ(fm.flipped, 0);
  EXPECT_EQ(hops.flipped, 0);
  EXPECT_LT(fm.edge, 0.8 * hops.edge);
}

}  // namespace
}  // namespace unfurl
