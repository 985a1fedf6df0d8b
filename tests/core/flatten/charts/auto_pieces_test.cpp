#include "core/flatten/charts/auto_pieces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/seam_length.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/mesh/validate.h"
#include "support/small_meshes.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

// A closed latitude-longitude sphere of radius r: n rings of m vertices plus two poles.
TriMesh lat_long_sphere(int n, int m, double r = 10) {
  TriMesh s;
  s.V.resize(n * m + 2, 3);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double th = std::numbers::pi * (i + 1) / (n + 1), ph = 2 * std::numbers::pi * j / m;
      s.V.row(i * m + j) << r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th);
    }
  const int north = n * m, south = n * m + 1;
  s.V.row(north) << 0, 0, r;
  s.V.row(south) << 0, 0, -r;
  std::vector<std::array<int, 3>> f;
  for (int j = 0; j < m; ++j) {
    const int j1 = (j + 1) % m;
    f.push_back({north, j, j1});
    f.push_back({south, (n - 1) * m + j1, (n - 1) * m + j});
    for (int i = 0; i + 1 < n; ++i) {
      const int a = i * m + j, b = i * m + j1, c = (i + 1) * m + j, d = (i + 1) * m + j1;
      f.push_back({a, c, d});
      f.push_back({a, d, b});
    }
  }
  s.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (size_t k = 0; k < f.size(); ++k) s.F.row(static_cast<Eigen::Index>(k)) << f[k][0], f[k][1], f[k][2];
  return s;
}

PieceUv lscm_piece(const TriMesh& m) { return {lscm_solve(m).uv, 0, true}; }

// Each face as its corners rotated to start at the least (orientation kept), sorted.
std::vector<std::array<int, 3>> face_multiset(const MatrixX3i& F) {
  std::vector<std::array<int, 3>> out;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    std::array<int, 3> t = {F(f, 0), F(f, 1), F(f, 2)};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    out.push_back(t);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The result passes its own check, covers every input face exactly once, and every piece is a disc.
void expect_clean_cover(const TriMesh& in, const Flattening& f) {
  for (const Problem& p : check_flattening(f)) EXPECT_EQ(p.kind, Problem::Kind::NotConverged) << p.text();
  EXPECT_EQ(face_multiset(assembled_mesh(f).F), face_multiset(in.F))
      << "every face in exactly one piece, orientation kept";
  for (const Chart& c : f.charts) {
    if (c.mesh.num_faces() == 1) continue;
    const ValidationReport r = validate(c.mesh);
    EXPECT_EQ(r.euler_characteristic, 1);
    EXPECT_EQ(r.boundary_loop_lengths.count, 1u);
    EXPECT_TRUE(r.non_manifold_edges.empty() && r.non_manifold_vertices.empty() && r.orientation_conflicts.empty());
  }
}

TEST(AutoPieces, SingleTriangleIsLaidOutIsometricallyAndCounterClockwise) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int trial = 0; trial < 200; ++trial) {
    TriMesh t;
    t.V.resize(3, 3);
    for (int i = 0; i < 3; ++i) t.V.row(i) << u(rng), u(rng), u(rng);
    t.F.resize(1, 3);
    t.F << 0, 1, 2;
    const MatrixX2d uv = exact_triangle_uv(t);
    for (int k = 0; k < 3; ++k) {
      const int a = k, b = (k + 1) % 3;
      EXPECT_NEAR((uv.row(a) - uv.row(b)).norm(), (t.V.row(a) - t.V.row(b)).norm(), 1e-12);
    }
    const Eigen::Vector2d e = uv.row(1) - uv.row(0), g = uv.row(2) - uv.row(0);
    const double flat = 0.5 * (e.x() * g.y() - e.y() * g.x());
    const double surface = 0.5 * (t.V.row(1) - t.V.row(0)).cross(t.V.row(2) - t.V.row(0)).norm();
    EXPECT_GT(flat, 0) << "never flipped";
    EXPECT_NEAR(flat, surface, 1e-9 * (1 + surface));
  }
}

// Splitting ends: a flattener that always fails, or always folds, still gives a clean covering,
// down to single triangles, which are laid out exactly.
TEST(AutoPieces, SplittingEndsAtSingleTrianglesWhenEveryFlatteningFails) {
  const TriMesh m = test::torus(8, 5);
  const PieceFlattener throws = [](const TriMesh&) -> PieceUv { throw SolverError("always"); };
  const PieceFlattener mirrors = [](const TriMesh& x) {
    PieceUv p = lscm_piece(x);
    p.uv.col(0) *= -1;  // every triangle flipped
    return p;
  };
  for (const PieceFlattener& bad : {throws, mirrors}) {
    const AutoPiecesResult r = auto_pieces(m, "bad", bad);
    EXPECT_EQ(r.flattening.num_pieces, m.num_faces());
    EXPECT_GT(r.splits, 0);
    EXPECT_EQ(r.merges, 0);
    expect_clean_cover(m, r.flattening);
  }
}

TEST(AutoPieces, ClosedGenusZeroAndGenusOneMeshesAreCutIntoCleanDiscs) {
  for (const TriMesh& m : {lat_long_sphere(12, 24), test::torus(24, 12), test::tetrahedron()}) {
    AutoPiecesResult r = auto_pieces(m, "lscm", lscm_piece);
    EXPECT_GE(r.flattening.num_pieces, 2) << "a closed surface needs at least two discs";
    expect_clean_cover(m, r.flattening);
    measure_charts(r.flattening);
    for (const Chart& c : r.flattening.charts)
      if (c.mesh.num_faces() > 1) {
        EXPECT_LE(c.figures.distortion.isometric.mean, AutoPiecesOptions{}.max_distortion + 1e-12);
      }
    EXPECT_GT(seam_length(r.flattening).total_mm, 0);
  }
}

TEST(AutoPieces, ALowerThresholdGivesMorePiecesAndLessDistortion) {
  const TriMesh m = lat_long_sphere(16, 32);
  AutoPiecesOptions loose, tight;
  loose.max_distortion = 1.2;
  tight.max_distortion = 1.02;
  Flattening a = flatten_auto_pieces(m, "lscm", lscm_piece, loose);
  Flattening b = flatten_auto_pieces(m, "lscm", lscm_piece, tight);
  expect_clean_cover(m, a);
  expect_clean_cover(m, b);
  EXPECT_GT(b.num_pieces, a.num_pieces);
  measure_charts(b);
  for (const Chart& c : b.charts) EXPECT_LE(c.figures.distortion.isometric.mean, 1.02 + 1e-12);
}

TEST(AutoPieces, AFlatDiscStaysOnePieceAndIsometric) {
  const TriMesh m = test::grid_disc(6);
  Flattening f = flatten_auto_pieces(m, "lscm", lscm_piece);
  ASSERT_EQ(f.num_pieces, 1);
  EXPECT_DOUBLE_EQ(seam_length(f).total_mm, 0.0);
  measure_charts(f);
  EXPECT_NEAR(f.charts[0].figures.distortion.isometric.mean, 1.0, 1e-9);
}

TEST(AutoPieces, NonManifoldEdgesAndVerticesBecomeSeamsNotRefusals) {
  for (const TriMesh& m : {test::bowtie_edge(), test::pinched_fans(), test::two_components()}) {
    const Flattening f = flatten_auto_pieces(m, "lscm", lscm_piece);
    expect_clean_cover(m, f);
  }
  // Three triangles on edge 0-1: a non-manifold edge is never crossed, so each is a piece.
  EXPECT_EQ(flatten_auto_pieces(test::bowtie_edge(), "lscm", lscm_piece).num_pieces, 3);
  // Two fans pinched at vertex 0: each its own disc.
  EXPECT_EQ(flatten_auto_pieces(test::pinched_fans(), "lscm", lscm_piece).num_pieces, 2);
}

TEST(AutoPieces, BadInputAndOptionsAreRefusedWithTheReason) {
  EXPECT_THROW(flatten_auto_pieces(TriMesh{}, "lscm", lscm_piece), InvalidInput);
  TriMesh m = test::tetrahedron();
  AutoPiecesOptions o;
  o.max_distortion = 0.9;
  EXPECT_THROW(flatten_auto_pieces(m, "lscm", lscm_piece, o), InvalidInput);
  m.V(2, 1) = NAN;
  try {
    flatten_auto_pieces(m, "lscm", lscm_piece);
    ADD_FAILURE() << "a non-finite vertex was accepted";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("vertex 2"), std::string::npos) << e.what();
  }
}

TEST(AutoPieces, RegistryMeshMethodsCutClosedMeshesUnlessOnePieceIsAsked) {
  const TriMesh m = test::torus(16, 8);
  for (const char* method : {"lscm", "arap"}) {
    FlattenOptions o;
    const Flattening f = flatten_mesh(m, method, o);
    EXPECT_EQ(f.method, method);
    expect_clean_cover(m, f);
    set_method_option(find_method(method), "pieces", "one", o);
    EXPECT_THROW(flatten_mesh(m, method, o), InvalidInput) << "--pieces one keeps the old refusal";
  }
}

TEST(SeamLength, CountsEachCutEdgeOnceAtItsThreeDimensionalLength) {
  const TriMesh sq = test::unit_square();
  MatrixX2d uv(4, 2);
  uv << 0, 0, 1, 0, 1, 1, 0, 1;
  Eigen::VectorXi two(2), one(2);
  two << 0, 1;
  one << 0, 0;
  const SeamLength cut = seam_length(vertex_uv_flattening("x", sq, uv, two, 2));
  EXPECT_NEAR(cut.total_mm, std::sqrt(2.0), 1e-12);  // the diagonal; the square's own boundary is no seam
  ASSERT_EQ(cut.per_piece_mm.size(), 2u);
  EXPECT_NEAR(cut.per_piece_mm[0], std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(cut.per_piece_mm[1], std::sqrt(2.0), 1e-12);
  EXPECT_DOUBLE_EQ(seam_length(vertex_uv_flattening("x", sq, uv, one, 1)).total_mm, 0.0);
}

// The corpus sample (bench/walk_corpus.py walks all of it): a closed mesh, one with holes, genus 2,
// several components, and a disc whose one-piece ARAP result folds.
TEST(AutoPiecesCorpus, SampleOfCgalMeshesIsCoveredWithoutFlipsOrOverlaps) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  struct Case {
    const char* file;
    const char* method;
  };
  for (const Case& c :
       {Case{"cow.off", "lscm"}, Case{"elephant-with-holes.off", "lscm"}, Case{"double-torus-example.off", "arap"},
        Case{"blobby_3cc.off", "lscm"}, Case{"mannequin-devil.off", "lscm"}}) {
    SCOPED_TRACE(c.file);
    const TriMesh m = read_mesh(dir + "/" + c.file);
    const Flattening f = flatten_mesh(m, c.method);
    expect_clean_cover(m, f);
  }
}

// The flip-free method's automatic pieces on the scanner formats (bench/walk_corpus.py walks every
// file): a sphere with a hole from STL, a closed sphere from PLY (libcgal-demo), a binary PLY cube, and
// an inconsistently oriented closed mesh; each cut into clean discs whose flat maps have no flip.
TEST(AutoPiecesCorpus, StlAndPlyMeshesAreCoveredByFlipfreeWithoutFlipsOrOverlaps) {
  const std::string cgal = test::cgal_mesh_dir(), assimp = test::assimp_models_dir();
  if (cgal.empty() || assimp.empty()) GTEST_SKIP() << "libcgal-demo data or assimp-testmodels not installed";
  for (const std::string& file : {assimp + "/STL/sphereWithHole.stl", cgal + "/sphere.ply",
                                  assimp + "/PLY/cube_binary.ply", cgal + "/oblong-shuffled.off"}) {
    SCOPED_TRACE(file);
    const TriMesh m = read_mesh(file);
    const Flattening f = flatten_mesh(m, "flipfree");
    EXPECT_GT(f.num_pieces, 1);  // closed, or (the holed sphere) a disc far above the 1.04 threshold in one piece
    EXPECT_EQ(summarize_distortion(assembled_mesh(f)).flipped, 0);
    if (!file.ends_with("oblong-shuffled.off")) {
      expect_clean_cover(m, f);
      continue;
    }
    // Its faces are reoriented first, so the cover is compared against the consistent faces.
    for (const Problem& p : check_flattening(f)) EXPECT_EQ(p.kind, Problem::Kind::NotConverged) << p.text();
    EXPECT_EQ(assembled_mesh(f).num_faces(), m.num_faces());
  }
}

}  // namespace
}  // namespace unfurl
