// The first seed on meshes (mesh_growth.h) against its grid form: on a triangulated grid of a
// built-in surface, a piece grown around a grid curve is the grid method's development up to the
// difference of the mesh's vertex normals from the surface's (the discretisation error, which
// shrinks with the grid step), and developable meshes develop isometrically.
#include "core/flatten/mesh/mesh_growth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/analysis/affine_distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/pieces.h"
#include "core/flatten/mesh/mesh_relax.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/sampled_grid.h"
#include "core/surface/sphere.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

constexpr double kNoLimit = 1e9;

struct Comparison {
  double max_position = 0;  // max |P_grid - P_mesh| over the grid points, over the piece's diameter
  double max_edge = 0;      // max relative flat edge-length error of the mesh piece
  size_t faces = 0, mesh_faces = 0;
};

// The grid curve u = index (Family U) or v = index (Family V) as a vertex path of the welded mesh.
MeshPiece mesh_piece_on_grid(const SampledGrid& g, const TriMesh& mesh, const MeshGraph& graph,
                             InitialCurve::Family family, int index) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  std::vector<int> path;
  if (family == InitialCurve::Family::U) {
    for (int j = 0; j < g.nv; ++j) path.push_back(weld[g.index(index, j)]);
  } else {
    for (int i = 0; i < g.nu; ++i) path.push_back(weld[g.index(i, index)]);
  }
  return grow_mesh_piece(graph, path, std::vector<unsigned char>(static_cast<size_t>(mesh.num_faces()), 1),
                         {kNoLimit, kNoLimit});
}

double max_edge_error(const TriMesh& mesh, const MeshPiece& p) {
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  for (size_t k = 0; k < p.vertices.size(); ++k) local[static_cast<size_t>(p.vertices[k])] = static_cast<int>(k);
  double e = 0;
  for (int f : p.faces)
    for (int j = 0; j < 3; ++j) {
      const int a = mesh.F(f, j), b = mesh.F(f, (j + 1) % 3);
      const double l3 = (mesh.V.row(a) - mesh.V.row(b)).norm();
      const double lf = (p.P.row(local[static_cast<size_t>(a)]) - p.P.row(local[static_cast<size_t>(b)])).norm();
      e = std::max(e, std::abs(lf - l3) / l3);
    }
  return e;
}

Comparison compare(const SampledGrid& g, InitialCurve::Family family, int index) {
  PiecesOptions o;
  o.curves = {{family, index, 0, -1}};
  o.auto_cover = false;
  o.grow = {kNoLimit, kNoLimit};
  const std::vector<GridPiece> gp = flatten_pieces(
      g,
      [](const SampledGrid& s, const InitialCurve& c, const QuadMask& m, const GrowOptions& go) {
        return develop_geodesic(s, c, m, go);
      },
      o);
  EXPECT_EQ(gp.size(), 1u);
  const TriMesh mesh = grid_to_mesh(g);
  const MeshGraph graph = mesh_graph(mesh);
  const MeshPiece mp = mesh_piece_on_grid(g, mesh, graph, family, index);
  const Eigen::VectorXi weld = grid_weld_map(g);
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  for (size_t k = 0; k < mp.vertices.size(); ++k) local[static_cast<size_t>(mp.vertices[k])] = static_cast<int>(k);
  Comparison c;
  const GridPiece& p = gp.front();
  const double diameter = (p.P.colwise().maxCoeff() - p.P.colwise().minCoeff()).norm();
  for (int i = p.rect.i0; i <= p.rect.i1; ++i)
    for (int j = p.rect.j0; j <= p.rect.j1; ++j) {
      const int l = local[static_cast<size_t>(weld[g.index(i, j)])];
      EXPECT_GE(l, 0) << "grid point " << i << "," << j << " not in the mesh piece";
      if (l < 0) continue;
      const double e = (p.p(i, j) - mp.P.row(l).transpose()).norm() / diameter;
      if (std::getenv("MESH_GROWTH_DEBUG") && e > c.max_position) std::printf("  %d,%d: %g\n", i, j, e);
      c.max_position = std::max(c.max_position, e);
    }
  c.max_edge = max_edge_error(mesh, mp);
  c.faces = mp.faces.size();
  c.mesh_faces = static_cast<size_t>(mesh.num_faces());
  return c;
}

// The grid method's development, reproduced on the triangulated grid where the grid's transversals
// are the gradient lines of the distance from the curve (geodesics orthogonal to it, as the mesh form
// follows): the difference is the mesh normals' (Max's estimate) departure from the surface normals,
// the discretisation error. It is O(h) at the piece's boundary, where a vertex normal sees its faces on
// one side only (the hemisphere's largest differences are at the curve's end columns), O(h^2) inside
// (the cone: x4.8 per halving): halving the step divides it by 1.6 at least (not asserted where it is
// already at rounding level), and at the finer step it is below `finest_bound` of the piece's size.
void expect_reduction(const char* name, const std::function<SampledGrid(int)>& grid_at, InitialCurve::Family family,
                      double finest_bound) {
  const SampledGrid g1 = grid_at(1), g2 = grid_at(2);
  const bool u = family == InitialCurve::Family::U;
  const Comparison c1 = compare(g1, family, (u ? g1.nu : g1.nv) / 2), c2 = compare(g2, family, (u ? g2.nu : g2.nv) / 2);
  std::printf("%s: position error %.3g -> %.3g, edge error %.3g -> %.3g\n", name, c1.max_position, c2.max_position,
              c1.max_edge, c2.max_edge);
  EXPECT_EQ(c1.faces, c1.mesh_faces) << name;
  EXPECT_EQ(c2.faces, c2.mesh_faces) << name;
  EXPECT_LT(c2.max_position, finest_bound) << name;
  if (c1.max_position > 1e-12) {
    EXPECT_LT(c2.max_position, c1.max_position / 1.6) << name;
  }
}

TEST(MeshGrowth, ReducesToGridGeodesicOnTheCone) {
  expect_reduction(
      "cone",
      [](int r) {
        return sample_grid(*make_cone({100, 30, 0.2, 180}), 16 * r + 1, 8 * r + 1);
      },
      InitialCurve::Family::U, 1e-3);
}

TEST(MeshGrowth, ReducesToGridGeodesicOnTheCylinder) {
  expect_reduction(
      "cylinder",
      [](int r) {
        return sample_grid(*make_cylinder({50, 120, 180}), 16 * r + 1, 8 * r + 1);
      },
      InitialCurve::Family::U, 1e-12);
}

// Around the equator, whose transversals (the meridians) are geodesics orthogonal to it.
TEST(MeshGrowth, ReducesToGridGeodesicOnTheHemisphere) {
  expect_reduction(
      "hemisphere",
      [](int r) {
        return sample_grid(*make_hemisphere({50, 30}), 12 * r + 1, 6 * r + 1);
      },
      InitialCurve::Family::V, 4e-3);
}

// A cube, 10 mm, two triangles a side, counter-clockwise seen from outside.
TriMesh cube_mesh() {
  TriMesh m;
  m.V.resize(8, 3);
  for (int k = 0; k < 8; ++k) m.V.row(k) << 10.0 * (k & 1), 10.0 * ((k >> 1) & 1), 10.0 * ((k >> 2) & 1);
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5;
  return m;
}

// Where neither first ring meets its threshold under the angle preserver (on a cube, the vertex
// normals at a sharp edge are 45 degrees off both faces, so the transversals' placements are off by
// far more than 5%), the piece does not keep a ring above the threshold: the first ring is grown by
// unfolding, every face keeping its two new edges and a face closing a fan only within the threshold,
// so each ring's Cr is under the threshold, the faces refused are left to the next piece, and the
// cover is flip-free with no piece over its threshold.
TEST(MeshGrowth, FirstRingsOverTheThresholdAreUnfoldedNotKeptAboveIt) {
  const TriMesh cube = cube_mesh();
  const MeshGraph g = mesh_graph(cube);
  const std::vector<unsigned char> all(12, 1);
  for (ParallelsRule rule : {ParallelsRule::Heat, ParallelsRule::Hops}) {
    const MeshPiece p = grow_mesh_piece(g, {0, 1, 3}, all, {0.05, 0.05}, rule);
    EXPECT_FALSE(p.over_threshold);
    ASSERT_FALSE(p.faces.empty());
    for (double c : p.curve_metric) EXPECT_LE(c, 0.05 + 1e-12);
  }
  for (const char* method : {"geodesic", "relax"}) {
    const Flattening f = flatten_mesh(cube, method);
    EXPECT_EQ(assembled_mesh(f).num_faces(), 12) << method;
    for (const Chart& c : f.charts) {
      EXPECT_FALSE(c.figures.over_threshold) << method;
      for (double m : c.figures.curve_metric) EXPECT_LE(m, 0.05 + 1e-12) << method;
    }
    for (const Problem& p : check_flattening(f))
      EXPECT_EQ(p.kind, Problem::Kind::NotConverged) << method << ": " << p.text();
  }
}

// An unfolded first ring meets its threshold even where a face is unfolded across an edge that closed
// a fan (that edge is off, so the face's new edge to it is off too): on libcgal-demo's bones.off the
// curve 1528-1486-1487 with the three faces left free beside it (2893 and 2938, the fan around 1486,
// and 2939 across 2938's closing edge 1488-1528, off by 3.8%) was kept above the threshold, since 2939's
// edge 1488-1529 came out 5.2% off. That face is now refused like a closing face off by too much.
TEST(MeshGrowth, AFaceUnfoldedAcrossAClosingEdgeIsHeldToTheThreshold) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_mesh(dir + "/bones.off");
  const MeshGraph g = mesh_graph(m);
  std::vector<unsigned char> free_face(static_cast<size_t>(m.num_faces()), 0);
  for (int f : {2893, 2938, 2939}) free_face[static_cast<size_t>(f)] = 1;
  const MeshPiece p = grow_mesh_piece(g, {1528, 1486, 1487}, free_face, {0.05, 0.05});
  EXPECT_FALSE(p.over_threshold);
  ASSERT_FALSE(p.faces.empty());
  for (double c : p.curve_metric) EXPECT_LE(c, 0.05 + 1e-12);
  EXPECT_LE(max_edge_error(m, p), 0.05 + 1e-12);
}

// No face of a grown piece is distorted beyond kMaxFaceIsometric: on libcgal-demo's mpi.off (slivers
// of a CAD part) geodesic kept a face of isometric distortion 1.3e6 and a mean of 1317 over the mesh,
// on cow.off a face of 167 (each within the edge bound: no edge off by more than half). The faces
// that would be are unfolded or left to another piece, and the cover stays clean.
TEST(MeshGrowth, NoFaceIsKeptBeyondTheIsometricBound) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  for (const char* file : {"mpi.off", "cow.off"}) {
    SCOPED_TRACE(file);
    const TriMesh m = read_mesh(dir + "/" + file);
    const Flattening f = flatten_mesh(m, "geodesic");
    const TriMesh a = assembled_mesh(f);
    EXPECT_EQ(a.num_faces(), m.num_faces());
    const AffineDistortion d = affine_distortion(a);
    double worst = 0;
    for (Eigen::Index t = 0; t < a.num_faces(); ++t)
      if (d.flag[t] == 0) worst = std::max(worst, std::max(d.dp[t], 1 / d.dq[t]));
    std::printf("%s: largest isometric distortion of a face %.3f\n", file, worst);
    EXPECT_LE(worst, kMaxFaceIsometric * (1 + 1e-9));
    for (const Problem& p : check_flattening(f)) ADD_FAILURE() << p.text();
  }
}

// The bound is GrowOptions::max_face_isometric (`--max-face-distortion`): on cow.off a tighter bound
// keeps every face within it (1.5: 309 pieces, against 359 at 4), and without a bound (infinity) the
// growth keeps the face of 167 it kept before the bound; a bound under 1 or NaN is refused.
TEST(MeshGrowth, TheFaceBoundIsAnOption) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_mesh(dir + "/cow.off");
  auto worst_face = [&](double bound, size_t& pieces) {
    FlattenOptions o;
    o.pieces.grow.max_face_isometric = bound;
    const Flattening f = flatten_mesh(m, "geodesic", o);
    pieces = f.charts.size();
    const TriMesh a = assembled_mesh(f);
    EXPECT_EQ(a.num_faces(), m.num_faces());
    EXPECT_TRUE(check_flattening(f).empty());
    const AffineDistortion d = affine_distortion(a);
    double worst = 0;
    for (Eigen::Index t = 0; t < a.num_faces(); ++t)
      if (d.flag[t] == 0) worst = std::max(worst, std::max(d.dp[t], 1 / d.dq[t]));
    return worst;
  };
  size_t p4 = 0, p15 = 0, pinf = 0;
  const double w4 = worst_face(kMaxFaceIsometric, p4), w15 = worst_face(1.5, p15), winf = worst_face(INFINITY, pinf);
  std::printf("cow.off: largest face %.3f (%zu pieces) at 4, %.3f (%zu) at 1.5, %.3f (%zu) unbounded\n", w4, p4, w15,
              p15, winf, pinf);
  EXPECT_LE(w4, 4 * (1 + 1e-9));
  EXPECT_LE(w15, 1.5 * (1 + 1e-9));
  EXPECT_GT(winf, 4);
  const MeshGraph g = mesh_graph(m);
  const std::vector<unsigned char> all(static_cast<size_t>(m.num_faces()), 1);
  for (double bad : {0.5, std::nan("")}) {
    GrowOptions o;
    o.max_face_isometric = bad;
    EXPECT_THROW(grow_mesh_piece(g, {0, g.nbr[static_cast<size_t>(g.start[0])]}, all, o), InvalidInput) << bad;
  }
}

// The relaxation in mesh form lowers its stated energy from the development, converges, and leaves the
// piece fold-free (every flat triangle counter-clockwise); on a developable mesh it has nothing to do.
TEST(MeshRelax, LowersTheEnergyOfANonDevelopablePieceWithoutFolding) {
  const SampledGrid g = sample_grid(*make_hemisphere({50, 30}), 13, 7);
  const TriMesh mesh = grid_to_mesh(g);
  const MeshGraph graph = mesh_graph(mesh);
  const MeshPiece dev = mesh_piece_on_grid(g, mesh, graph, InitialCurve::Family::V, 3);
  const MeshPiece rel = relax_mesh_piece(graph, dev);
  const double e0 = mesh_relax_energy(graph, dev), e1 = mesh_relax_energy(graph, rel);
  EXPECT_GT(e0, 0);
  EXPECT_LT(e1, 0.5 * e0);
  EXPECT_TRUE(rel.converged);
  EXPECT_GT(rel.iterations, 0);
  EXPECT_LT(max_edge_error(mesh, rel), max_edge_error(mesh, dev));
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  for (size_t k = 0; k < rel.vertices.size(); ++k) local[static_cast<size_t>(rel.vertices[k])] = static_cast<int>(k);
  for (int f : rel.faces) {
    const Eigen::Vector2d a = rel.P.row(local[static_cast<size_t>(mesh.F(f, 0))]).transpose();
    const Eigen::Vector2d b = rel.P.row(local[static_cast<size_t>(mesh.F(f, 1))]).transpose();
    const Eigen::Vector2d c = rel.P.row(local[static_cast<size_t>(mesh.F(f, 2))]).transpose();
    const Eigen::Vector2d u = b - a, v = c - a;
    EXPECT_GT(u.x() * v.y() - u.y() * v.x(), 0) << "face " << f;
  }
  const SampledGrid cyl = sample_grid(*make_cylinder({50, 120, 180}), 9, 5);
  const TriMesh cm = grid_to_mesh(cyl);
  const MeshGraph cg = mesh_graph(cm);
  const MeshPiece cp = mesh_piece_on_grid(cyl, cm, cg, InitialCurve::Family::U, 4);
  EXPECT_LT(mesh_relax_energy(cg, cp), 1e-20);
  EXPECT_EQ(relax_mesh_piece(cg, cp).iterations, 0);
}

// A face without a plane (here a repeated corner: its first side of length 0) keeps its sides' lengths as the
// relaxation's targets. Its frame was all zeros, so every side of it was pulled towards length 0: on
// assimp-testmodels' 2CylinderEngine.glb relax turned two-face pieces developed exactly (isometric
// distortion 1.00006) into ones of 718, a 233 m side of the good face coming out 0.33 m long.
TEST(MeshRelax, AFaceWithoutAPlaneKeepsItsSidesLengths) {
  TriMesh m;
  m.V.resize(4, 3);
  m.V << 0, 0, 0, 100, 0, 0, 0, 100, 0, 0, 100, 0;  // vertex 3 where vertex 2 is
  m.F.resize(2, 3);
  m.F << 0, 1, 2, 2, 3, 0;  // the second face's first side has length 0
  const MeshGraph g = mesh_graph(m);
  MeshPiece p;
  p.faces = {0, 1};
  p.vertices = {0, 1, 2, 3};
  p.curve = {0, 2};
  p.P.resize(4, 2);
  p.P << 0, 0, 90, 5, 0, 100, 0, 100;  // corner 1 off its place: something to relax
  const MeshPiece r = relax_mesh_piece(g, p);
  EXPECT_TRUE(r.converged);
  EXPECT_GT(r.iterations, 0);
  for (int f = 0; f < 2; ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      const double l3 = (m.V.row(a) - m.V.row(b)).norm(), lf = (r.P.row(a) - r.P.row(b)).norm();
      EXPECT_NEAR(lf, l3, 1e-6 * std::max(l3, 1.0)) << "face " << f << " side " << a << "-" << b;
    }
}

}  // namespace
}  // namespace unfurl
