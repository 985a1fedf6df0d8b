// Splitting a flattening into its pieces (piece_meshes.h): every face in exactly one piece, each
// piece's own mesh reproducing the whole one's triangles, and the two comparisons the viewer uses
// to keep a piece's GPU buffer (same triangles; a translated copy).
#include "core/flatten/charts/piece_meshes.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

Flattening sphere_pieces() {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 25, 13);
  return flatten_grid(g, "geodesic");
}

TEST(PieceMeshes, EveryFaceIsInOnePieceAndEachPieceRepeatsTheWholeMeshTriangles) {
  const Flattening flat = sphere_pieces();
  ASSERT_GT(flat.num_pieces, 2);
  const std::vector<PieceMesh> parts = split_pieces(flat);
  ASSERT_EQ(static_cast<int>(parts.size()), flat.num_pieces);
  const TriMesh whole = assembled_mesh(flat);
  std::set<int> faces_seen, uvs_seen;
  int shared_vertices = 0;
  std::vector<int> vertex_uses(static_cast<size_t>(whole.num_vertices()), 0);
  for (const PieceMesh& p : parts) {
    ASSERT_EQ(p.mesh.num_faces(), static_cast<int>(p.faces.size()));
    ASSERT_EQ(p.mesh.V.rows(), static_cast<Eigen::Index>(p.vertices.size()));
    ASSERT_EQ(p.mesh.UV.rows(), static_cast<Eigen::Index>(p.uvs.size()));
    EXPECT_TRUE(p.mesh.has_uv());
    for (int lf = 0; lf < p.mesh.num_faces(); ++lf) {
      const int f = p.faces[static_cast<size_t>(lf)];
      EXPECT_EQ(flat.piece[f], p.piece);
      EXPECT_TRUE(faces_seen.insert(f).second) << "face " << f << " in two pieces";
      for (int c = 0; c < 3; ++c) {
        EXPECT_EQ(p.vertices[static_cast<size_t>(p.mesh.F(lf, c))], whole.F(f, c));
        EXPECT_EQ(p.uvs[static_cast<size_t>(p.mesh.FUV(lf, c))], whole.FUV(f, c));
        EXPECT_EQ(p.mesh.V.row(p.mesh.F(lf, c)), whole.V.row(whole.F(f, c)));
        EXPECT_EQ(p.mesh.UV.row(p.mesh.FUV(lf, c)), whole.UV.row(whole.FUV(f, c)));
      }
    }
    for (int t : p.uvs) EXPECT_TRUE(uvs_seen.insert(t).second) << "UV " << t << " in two pieces";
    for (int v : p.vertices) shared_vertices += ++vertex_uses[static_cast<size_t>(v)] == 2;
  }
  EXPECT_EQ(static_cast<int>(faces_seen.size()), whole.num_faces());
  EXPECT_GT(shared_vertices, 0);  // vertices on a seam belong to both pieces
}

TEST(PieceMeshes, TranslatedCopyFindsTheShiftAndRejectsOtherShapes) {
  const Flattening flat = sphere_pieces();
  const std::vector<PieceMesh> parts = split_pieces(flat);
  const PieceMesh& a = parts[1];
  PieceMesh b = a;
  b.mesh.UV.rowwise() += Eigen::RowVector2d(12.5, -3.0);
  Eigen::Vector2d t;
  ASSERT_TRUE(translated_copy(a, b, 1e-9, t));
  EXPECT_NEAR(t.x(), 12.5, 1e-12);
  EXPECT_NEAR(t.y(), -3.0, 1e-12);
  EXPECT_TRUE(same_triangles(a, b));

  PieceMesh bent = b;
  bent.mesh.UV(bent.mesh.UV.rows() - 1, 0) += 1e-6;  // one corner moved on its own
  EXPECT_FALSE(translated_copy(a, bent, 1e-9, t));
  EXPECT_TRUE(same_triangles(a, bent));  // still the same triangles: its UVs can be rewritten in place
  EXPECT_FALSE(same_triangles(a, parts[2]));
  EXPECT_FALSE(translated_copy(a, parts[2], 1e-9, t));
}

TEST(PieceMeshes, BadPieceIdsAreRejected) {
  Flattening flat = sphere_pieces();
  flat.piece[3] = flat.num_pieces;
  EXPECT_THROW(split_pieces(flat), InvalidInput);
  flat.piece.resize(2);
  EXPECT_THROW(split_pieces(flat), InvalidInput);
  try {
    split_pieces(flat);
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("split_pieces"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace unfurl
