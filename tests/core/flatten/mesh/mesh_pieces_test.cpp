// The mesh piece driver of the first seed (mesh_pieces.h): closed meshes and real scans are covered by
// flip-free, non-overlapping disc pieces; explicit curves in their text forms; developable meshes
// develop isometrically.
#include "core/flatten/mesh/mesh_pieces.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/mesh/mesh_curve.h"
#include "core/flatten/mesh/mesh_growth.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/mesh/topology.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/sampled_grid.h"
#include "core/surface/sphere.h"
#include "core/surface/torus.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

// Every face in exactly one chart, every chart a topological disc (Euler characteristic 1, one
// boundary loop), and no flipped, degenerate or overlapping triangle anywhere.
void expect_clean_disc_cover(const TriMesh& m, const Flattening& f) {
  std::multiset<int> faces;
  for (const Chart& c : f.charts) {
    EXPECT_EQ(euler_characteristic(c.mesh), 1);
    EXPECT_EQ(boundary_loops(c.mesh).size(), 1u);
    EXPECT_EQ(c.figures.metric, "Cr");
    ASSERT_TRUE(std::holds_alternative<VertexPath>(c.figures.initial_curve));
    EXPECT_GE(std::get<VertexPath>(c.figures.initial_curve).vertices.size(), 2u);
    EXPECT_EQ(c.curve_error.size(), c.mesh.num_faces());
  }
  EXPECT_EQ(assembled_mesh(f).num_faces(), m.num_faces());
  // A piece grown around a curve given by the user may stay above its threshold (reported); an
  // automatic piece may not (mesh_pieces.h).
  for (const Problem& p : check_flattening(f))
    EXPECT_TRUE((p.kind == Problem::Kind::OverThreshold && p.piece >= 0 &&
                 !f.charts[static_cast<size_t>(p.piece)].figures.automatic) ||
                p.kind == Problem::Kind::NotConverged)
        << p.text();
}

TriMesh closed_mesh(const ParametricSurface& s, int nu, int nv) { return grid_to_mesh(sample_grid(s, nu, nv)); }

TEST(MeshPieces, CoverTheSphereByFlipFreeDiscs) {
  const TriMesh m = closed_mesh(*make_sphere({50, 90}), 33, 17);
  ASSERT_EQ(euler_characteristic(m), 2);
  for (const char* method : {"geodesic", "relax"}) {
    const Flattening f = flatten_mesh(m, method);
    EXPECT_GE(f.num_pieces, 2) << method;  // a closed surface is never one disc
    expect_clean_disc_cover(m, f);
  }
}

TEST(MeshPieces, CoverTheTorusByFlipFreeDiscs) {
  const TriMesh m = closed_mesh(*make_torus({60, 20}), 41, 17);
  ASSERT_EQ(euler_characteristic(m), 0);
  for (const char* method : {"geodesic", "relax"}) {
    const Flattening f = flatten_mesh(m, method);
    expect_clean_disc_cover(m, f);
  }
}

// A band around the closed cylinder stops before it closes on itself: the curve is a closed circle,
// the piece is a disc, and the faces it left are covered by the next pieces.
TEST(MeshPieces, ClosedCurveOnAClosedCylinderStaysADisc) {
  const SampledGrid g = sample_grid(*make_cylinder({50, 120, 360}), 33, 9);
  const TriMesh m = grid_to_mesh(g);
  const Eigen::VectorXi weld = grid_weld_map(g);
  MeshCurve c;
  for (int i = 0; i < g.nu; ++i) c.vertices.push_back(weld[g.index(i, 4)]);  // the middle circle, closed
  ASSERT_EQ(c.vertices.front(), c.vertices.back());
  FlattenOptions o;
  o.pieces.mesh_curves = {c};
  o.pieces.grow = {1e9, 1e9};
  const Flattening f = flatten_mesh(m, "geodesic", o);
  expect_clean_disc_cover(m, f);
  EXPECT_FALSE(f.charts.front().figures.automatic);
  EXPECT_GT(f.charts.front().mesh.num_faces(), m.num_faces() / 2);
  // Developable: every flat edge as long as in 3D.
  for (const Chart& ch : f.charts)
    for (int t = 0; t < ch.mesh.num_faces(); ++t)
      for (int k = 0; k < 3; ++k) {
        const int a = ch.mesh.F(t, k), b = ch.mesh.F(t, (k + 1) % 3);
        const double l3 = (ch.mesh.V.row(a) - ch.mesh.V.row(b)).norm();
        EXPECT_NEAR((ch.mesh.UV.row(a) - ch.mesh.UV.row(b)).norm(), l3, 1e-9 * l3);
      }
}

// The cone mesh (apex cut) develops onto its sector: every ring's Cr and every flat edge length error
// vanish with the grid step (second order: x2.5 at least per halving; the difference is the vertex
// normals', see mesh_growth_test.cpp).
TEST(MeshPieces, ConeMeshDevelopsIsometricallyUpToTheNormals) {
  double previous = 0;
  for (int r : {1, 2}) {
    const SampledGrid g = sample_grid(*make_cone({100, 30, 0.2, 180}), 16 * r + 1, 8 * r + 1);
    const TriMesh m = grid_to_mesh(g);
    const MeshGraph graph = mesh_graph(m);
    const Eigen::VectorXi weld = grid_weld_map(g);
    std::vector<int> path;
    for (int j = 0; j < g.nv; ++j) path.push_back(weld[g.index(g.nu / 2, j)]);
    const MeshPiece p = grow_mesh_piece(graph, path, std::vector<unsigned char>(m.num_faces(), 1), {1e9, 1e9});
    ASSERT_EQ(p.faces.size(), static_cast<size_t>(m.num_faces()));
    double worst = 0;
    for (double cr : p.curve_metric) worst = std::max(worst, cr);
    EXPECT_LT(worst, 2e-3 / r);
    if (r == 2) {
      EXPECT_LT(worst, previous / 2.5);
    }
    previous = worst;
  }
}

TEST(MeshPieces, RealScanIsCoveredCleanly) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  const TriMesh m = read_mesh(dir + "/mushroom.off");
  const Flattening f = flatten_mesh(m, "relax");
  expect_clean_disc_cover(m, f);
  // An explicit curve first, then the rest: faces that met the first piece only at a vertex of its
  // curve (both sides of it, pinched) are left to later pieces, so every piece stays a disc.
  FlattenOptions o;
  o.pieces.mesh_curves = {parse_mesh_curve("v:0,100")};
  o.pieces.auto_cover = true;
  const Flattening g = flatten_mesh(m, "geodesic", o);
  EXPECT_FALSE(g.charts.front().figures.automatic);
  expect_clean_disc_cover(m, g);
}

// No automatic piece is kept above its threshold. On these meshes the free regions left between
// pieces include lone triangles and fans of two or three faces whose diameter is a path of two edges:
// its development (the angle preserver at the middle vertex) closes the faces around it far off, so
// every ring was above the threshold and the best was kept, reported as over_threshold (under both
// methods on each of these meshes). Such a region is now grown from the path's first edge alone,
// whose faces unfold exactly, or from a side of its first face, or laid out face by face.
TEST(MeshPieces, NoAutomaticPieceIsKeptAboveItsThreshold) {
  const std::string cgal = test::cgal_mesh_dir(), assimp = test::assimp_models_dir();
  if (cgal.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  std::vector<std::string> files = {cgal + "/bones.off", cgal + "/turbine.off"};
  if (!assimp.empty()) files.push_back(assimp + "/STL/3DSMaxExport.STL");
  for (const std::string& file : files)
    for (const char* method : {"geodesic", "relax"}) {
      SCOPED_TRACE(file + " " + method);
      const TriMesh m = read_mesh(file);
      const Flattening f = flatten_mesh(m, method);
      expect_clean_disc_cover(m, f);
      for (const Chart& c : f.charts) {
        EXPECT_FALSE(c.figures.over_threshold);
        for (double cr : c.figures.curve_metric) EXPECT_LE(cr, 0.05 + 1e-12);
      }
    }
}

// A mesh piece's grain (ChartFigures::curve_direction, the pattern's default grain line) follows its
// initial curve: on a half cylinder grown around its middle generator, the development is exact, so
// the flat generator is straight and perpendicular to the flat rings; the direction is the
// generator's, pointing from its first point to its last, and not the piece's principal axis (the
// unrolled half circle is 157 mm wide, the generator 120 mm long).
TEST(MeshPieces, GrainFollowsTheInitialCurveNotThePrincipalAxis) {
  const SampledGrid g = sample_grid(*make_cylinder({50, 120, 180}), 33, 9);
  const TriMesh m = grid_to_mesh(g);
  const Eigen::VectorXi weld = grid_weld_map(g);
  MeshCurve c;
  for (int j = 0; j < g.nv; ++j) c.vertices.push_back(weld[g.index(16, j)]);
  FlattenOptions o;
  o.pieces.mesh_curves = {c};
  o.pieces.grow = {1e9, 1e9};
  const Flattening f = flatten_mesh(m, "geodesic", o);
  const Chart& ch = f.charts.front();
  ASSERT_FALSE(ch.figures.automatic);
  ASSERT_EQ(ch.mesh.num_faces(), m.num_faces());
  std::map<int, int> local;
  for (size_t l = 0; l < ch.source_vertex.size(); ++l) local[ch.source_vertex[l]] = static_cast<int>(l);
  auto flat = [&](int i, int j) -> Eigen::Vector2d {
    return ch.mesh.UV.row(local.at(weld[g.index(i, j)])).transpose();
  };
  const Eigen::Vector2d d = ch.figures.curve_direction;
  EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  const Eigen::Vector2d chord = (flat(16, g.nv - 1) - flat(16, 0)).normalized();
  EXPECT_NEAR(d.dot(chord), 1.0, 1e-9);
  for (int j : {0, g.nv / 2, g.nv - 1}) {
    const Eigen::Vector2d ring = (flat(24, j) - flat(8, j)).normalized();
    EXPECT_NEAR(d.dot(ring), 0.0, 1e-9) << "ring " << j;
  }
  // The principal axis of the piece's flat points runs along the rings.
  const Eigen::RowVector2d mean = ch.mesh.UV.colwise().mean();
  const MatrixX2d D = ch.mesh.UV.rowwise() - mean;
  const Eigen::Matrix2d C = D.transpose() * D;
  EXPECT_GT((flat(32, 0) - flat(0, 0)).norm(), 150.0);
  EXPECT_LT(d.dot(C * d), 0.5 * (C.trace()));  // across the piece's longer extent
}

TEST(MeshCurve, ParsesAndDescribesBothForms) {
  const MeshCurve v = parse_mesh_curve("v:12,40,77");
  EXPECT_EQ(v.kind, MeshCurve::Kind::Vertices);
  EXPECT_EQ(v.vertices, (std::vector<int>{12, 40, 77}));
  EXPECT_EQ(describe_mesh_curve(v), "v:12,40,77");
  const MeshCurve p = parse_mesh_curve("p:1,2,3/4.5,5,-6");
  EXPECT_EQ(p.kind, MeshCurve::Kind::Points);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[1], Eigen::Vector3d(4.5, 5, -6));
  EXPECT_EQ(describe_mesh_curve(p), "p:1,2,3/4.5,5,-6");
  for (const char* bad : {"v:", "v:3", "v:1,x", "v:1,-2", "v:1.5,2", "p:1,2/3,4,5", "p:1,2,3", "q:1,2"})
    EXPECT_THROW(parse_mesh_curve(bad), InvalidInput) << bad;
}

TEST(MeshCurve, JoinsPicksByShortestEdgePaths) {
  const SampledGrid g = sample_grid(*make_cylinder({50, 120, 180}), 9, 5);
  const TriMesh m = grid_to_mesh(g);
  const MeshGraph graph = mesh_graph(m);
  // Two ends of a grid column: the path is the column (its edges are the shortest way).
  MeshCurve c;
  c.vertices = {g.index(4, 0), g.index(4, 4)};
  const std::vector<int> path = resolve_mesh_curve(graph, c);
  EXPECT_EQ(path, (std::vector<int>{g.index(4, 0), g.index(4, 1), g.index(4, 2), g.index(4, 3), g.index(4, 4)}));
  // Points snap to their nearest vertex.
  MeshCurve q;
  q.kind = MeshCurve::Kind::Points;
  q.points = {m.V.row(g.index(4, 0)).transpose() + Eigen::Vector3d(0.1, 0, 0), m.V.row(g.index(4, 4)).transpose()};
  EXPECT_EQ(resolve_mesh_curve(graph, q), path);
  c.vertices = {0, m.num_vertices()};
  EXPECT_THROW(resolve_mesh_curve(graph, c), InvalidInput);
}

TEST(MeshPieces, ExplicitCurveIsTheFirstPieceAndGridCurvesAreRefused) {
  const SampledGrid g = sample_grid(*make_cylinder({50, 120, 180}), 9, 5);
  const TriMesh m = grid_to_mesh(g);
  FlattenOptions o;
  o.pieces.mesh_curves = {parse_mesh_curve("v:" + std::to_string(g.index(4, 0)) + "," + std::to_string(g.index(4, 4)))};
  const Flattening f = flatten_mesh(m, "geodesic", o);
  EXPECT_EQ(f.charts.front().figures.initial_curve,
            ChartCurve(VertexPath{{g.index(4, 0), g.index(4, 1), g.index(4, 2), g.index(4, 3), g.index(4, 4)}}));
  EXPECT_EQ(describe_chart_curve(f.charts.front().figures.initial_curve),
            "v:" + std::to_string(g.index(4, 0)) + "," + std::to_string(g.index(4, 1)) + "," +
                std::to_string(g.index(4, 2)) + "," + std::to_string(g.index(4, 3)) + "," +
                std::to_string(g.index(4, 4)));
  EXPECT_EQ(f.num_pieces, 1);  // a developable patch is one piece
  FlattenOptions grid_curve;
  grid_curve.pieces.curves = {{InitialCurve::Family::U, 2, 0, -1}};
  EXPECT_THROW(flatten_mesh(m, "geodesic", grid_curve), InvalidInput);
  EXPECT_THROW(flatten_grid(g, "geodesic", o), InvalidInput);
  EXPECT_THROW(flatten_mesh(m, "revolution"), InvalidInput);
}

}  // namespace
}  // namespace unfurl

namespace unfurl {
namespace {

// Meshes with degenerate faces (a repeated corner, or zero area after fanning a polygon), from
// assimp-testmodels: lscm flattened them, geodesic and relax refused them ("automatic cover made no
// progress"). A degenerate face no growth takes becomes a piece of its own, laid out exactly.
TEST(MeshPieces, DegenerateFacesBecomePiecesOfTheirOwn) {
  const std::string dir = test::assimp_models_dir();
  if (dir.empty()) GTEST_SKIP() << "assimp-testmodels not installed";
  for (const std::string file : {"/OBJ/box_longline.obj", "/STL/Spider_ascii.stl"}) {
    SCOPED_TRACE(file);
    const TriMesh m = read_mesh(dir + file);
    for (const std::string method : {"geodesic", "relax"}) {
      SCOPED_TRACE(method);
      const Flattening f = flatten_mesh(m, method);
      int faces = 0;
      for (const Chart& c : f.charts) faces += c.mesh.num_faces();
      EXPECT_EQ(faces, m.num_faces());  // every face in exactly one piece
      for (const Problem& p : check_flattening(f))
        EXPECT_TRUE(p.kind == Problem::Kind::OverThreshold || p.kind == Problem::Kind::NotConverged) << p.text();
    }
  }
}

// A flat 10 x 10 mm sheet slit from its left side to its middle, the slit's upper side moved 1e-7 mm
// down and left, so that the sides overlap by a sliver (as CAD exports leave unwelded seams:
// 2CylinderEngine.glb of assimp-testmodels had 21 pieces so grown under geodesic). A piece grown
// round the slit's end must refuse the faces that would overlap, not only those overlapping by more
// than a rounding share of their size: the sliver crosses the outline by 1e-7 of an edge, far above
// check_flattening's 1e-12.
TEST(MeshPieces, ASlitWhoseSidesOverlapByASliverIsNotGrownOverItself) {
  constexpr int n = 11, slit_row = 5, tip = 5;
  constexpr double sliver = 1e-7;
  TriMesh m;
  m.V.resize(n * n + tip, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) m.V.row(j * n + i) << i, j, 0;
  for (int i = 0; i < tip; ++i) m.V.row(n * n + i) << i - sliver, slit_row - sliver, 0;  // the slit's upper side
  auto at = [&](int i, int j, bool upper) { return upper && j == slit_row && i < tip ? n * n + i : j * n + i; };
  m.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const bool upper = j >= slit_row;  // the faces above the slit hold its upper side
      const int a = at(i, j, upper), b = at(i + 1, j, upper), c = at(i + 1, j + 1, upper), d = at(i, j + 1, upper);
      m.F.row(f++) << a, b, c;
      m.F.row(f++) << a, c, d;
    }
  for (const char* method : {"geodesic", "relax"}) {
    SCOPED_TRACE(method);
    const Flattening fl = flatten_mesh(m, method);
    expect_clean_disc_cover(m, fl);
  }
}

}  // namespace
}  // namespace unfurl
