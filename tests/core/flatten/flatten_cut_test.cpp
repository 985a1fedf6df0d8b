#include "core/flatten/flatten_cut.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "core/flatten/charts/check_flattening.h"
#include "support/small_meshes.h"
#include "support/test_curves.h"

namespace unfurl {
namespace {

// The cut piece of every face of every chart of f (faces found among the refined faces by their
// vertices); each chart must lie inside one piece.
std::vector<std::set<int>> pieces_of_charts(const CutResult& cut, const Flattening& f) {
  std::map<std::array<int, 3>, int> face_of;
  for (int r = 0; r < cut.refined.num_faces(); ++r) {
    std::array<int, 3> k = {cut.refined.F(r, 0), cut.refined.F(r, 1), cut.refined.F(r, 2)};
    std::sort(k.begin(), k.end());
    face_of[k] = r;
  }
  std::vector<std::set<int>> out(static_cast<size_t>(f.num_pieces));
  const TriMesh fm = assembled_mesh(f);
  for (int g = 0; g < fm.num_faces(); ++g) {
    std::array<int, 3> k = {fm.F(g, 0), fm.F(g, 1), fm.F(g, 2)};
    std::sort(k.begin(), k.end());
    const auto it = face_of.find(k);
    EXPECT_NE(it, face_of.end()) << "face " << g << " is no face of the refined mesh";
    if (it != face_of.end())
      out[static_cast<size_t>(f.piece(g))].insert(cut.piece_of_face[static_cast<size_t>(it->second)]);
  }
  return out;
}

TEST(FlattenCut, TheHemispheresOfACutSphereFlattenAsPiecesWhoseSeamsAreTheCurve) {
  const TriMesh m = test::icosphere(3);
  const CutResult cut = cut_along_curves(m, {m.num_vertices(), {test::plane_section(m, {0, 0, 1}, 0.1)}}, "c.json");
  ASSERT_EQ(cut.pieces.size(), 2u);
  for (const std::string method : {"lscm", "arap"}) {
    FlattenOptions one;
    one.charts.mode = AutoPiecesOptions::Mode::One;
    const Flattening f = flatten_cut(cut, method, one);
    EXPECT_EQ(f.num_pieces, 2) << method;  // one chart per piece: each is a disc
    EXPECT_TRUE(check_flattening(f).empty()) << method;
    const TriMesh fm = assembled_mesh(f);
    EXPECT_EQ(fm.V, cut.refined.V);  // the result lies on the refined mesh, seam vertices shared
    EXPECT_EQ(fm.num_faces(), cut.refined.num_faces());
    for (const std::set<int>& p : pieces_of_charts(cut, f)) EXPECT_EQ(p.size(), 1u) << method;
    const CutSeams s = cut_seams(cut, f);
    EXPECT_EQ(s.edges, static_cast<int>(cut.seams.size()));
    EXPECT_EQ(s.open, s.edges);
    // The seam is the section: a polygon of about the circle's length 2 pi sqrt(1 - 0.1^2).
    EXPECT_NEAR(s.length_mm, 2 * M_PI * std::sqrt(0.99), 0.05 * 2 * M_PI);
  }
  // Automatic pieces may split a piece further, never join two: every chart inside one piece.
  const Flattening a = flatten_cut(cut, "lscm");
  EXPECT_GE(a.num_pieces, 2);
  EXPECT_TRUE(check_flattening(a).empty());
  for (const std::set<int>& p : pieces_of_charts(cut, a)) EXPECT_EQ(p.size(), 1u);
  EXPECT_EQ(cut_seams(cut, a).open, static_cast<int>(cut.seams.size()));
}

TEST(FlattenCut, BennisPiecesOnMeshesGrowInsideTheCutPieces) {
  const TriMesh m = test::icosphere(2);
  const CutResult cut = cut_along_curves(m, {m.num_vertices(), {test::plane_section(m, {0, 0, 1}, 0.0)}}, "c.json");
  const Flattening f = flatten_cut(cut, "geodesic");
  ASSERT_GE(f.num_pieces, 2);
  for (const std::set<int>& p : pieces_of_charts(cut, f)) EXPECT_EQ(p.size(), 1u);
  EXPECT_EQ(cut_seams(cut, f).open, static_cast<int>(cut.seams.size()));
}

}  // namespace
}  // namespace unfurl
