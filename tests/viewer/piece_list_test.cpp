#include "piece_list.h"

#include <gtest/gtest.h>

namespace unfurl::viewer {
namespace {

using Family = InitialCurve::Family;

TEST(PieceList, AddingACurveTwiceIsRefusedAndRemovalKeepsTheOrder) {
  PieceList l;
  EXPECT_EQ(add_piece(l, {Family::U, 3, 0, -1}, {0.01, 0.02}), 0);
  EXPECT_EQ(add_piece(l, {Family::V, 3, 0, -1}, {0.03, 0.04}), 1);  // same index, other family
  EXPECT_EQ(add_piece(l, {Family::U, 9, 0, -1}, {}), 2);
  EXPECT_EQ(add_piece(l, {Family::U, 3, 2, 5}, {}), -1);  // the same isoparametric, another range
  ASSERT_EQ(l.specs.size(), 3u);
  EXPECT_TRUE(remove_piece(l, 1));
  EXPECT_FALSE(remove_piece(l, 2));
  EXPECT_FALSE(remove_piece(l, -1));
  ASSERT_EQ(l.specs.size(), 2u);
  EXPECT_EQ(l.specs[0].curve.index, 3);
  EXPECT_EQ(l.specs[1].curve.index, 9);
}

TEST(PieceList, OptionsCarryEachCurveWithItsOwnThresholdsInOrder) {
  PieceList l;
  l.auto_cover = false;
  l.rule = AutoRule::LeastGeodesicCurvature;
  l.auto_grow = {0.1, 0.2};
  add_piece(l, {Family::V, 4, 0, -1}, {0.01, 0.02});
  add_piece(l, {Family::U, 7, 0, -1}, {0.03, 0.04});
  Progress p;
  const PiecesOptions o = pieces_options(l, &p);
  ASSERT_EQ(o.curves.size(), 2u);
  ASSERT_EQ(o.curve_grow.size(), 2u);
  EXPECT_EQ(o.curves[0].family, Family::V);
  EXPECT_EQ(o.curves[1].index, 7);
  EXPECT_EQ(o.curve_grow[0].threshold_right, 0.02);
  EXPECT_EQ(o.curve_grow[1].threshold_left, 0.03);
  EXPECT_FALSE(o.auto_cover);
  EXPECT_EQ(o.rule, AutoRule::LeastGeodesicCurvature);
  EXPECT_EQ(o.grow.threshold_right, 0.2);
  EXPECT_EQ(o.progress, &p);
}

TEST(PieceList, PinningMakesOnlyAnAutomaticPieceExplicitWithTheAutomaticThresholds) {
  PieceList l;
  l.auto_grow = {0.07, 0.08};
  add_piece(l, {Family::U, 1, 0, -1}, {});
  Flattening result;
  result.charts.resize(3);
  result.charts[0].figures.initial_curve = InitialCurve{Family::U, 1, 0, -1};
  result.charts[1].figures.initial_curve = InitialCurve{Family::V, 5, 0, 12};
  result.charts[2].figures.initial_curve = InitialCurve{Family::U, 8, 0, -1};
  result.charts[1].figures.automatic = result.charts[2].figures.automatic = true;
  EXPECT_FALSE(pin_piece(l, result, 0));  // already explicit
  EXPECT_FALSE(pin_piece(l, result, 3));
  EXPECT_TRUE(pin_piece(l, result, 1));
  ASSERT_EQ(l.specs.size(), 2u);
  EXPECT_EQ(l.specs[1].curve.family, Family::V);
  EXPECT_EQ(l.specs[1].curve.to, 12);
  EXPECT_EQ(l.specs[1].grow.threshold_left, 0.07);
}

TEST(ParseCurveName, AcceptsUAndVWithAnIndexOnly) {
  InitialCurve c;
  ASSERT_TRUE(parse_curve_name("v=12", c));
  EXPECT_EQ(c.family, Family::V);
  EXPECT_EQ(c.index, 12);
  EXPECT_EQ(c.to, -1);
  ASSERT_TRUE(parse_curve_name("u=0", c));
  EXPECT_EQ(c.family, Family::U);
  for (const char* bad : {"", "u=", "w=3", "u=-1", "u=3x", "u3", "U=3"}) EXPECT_FALSE(parse_curve_name(bad, c)) << bad;
}

}  // namespace
}  // namespace unfurl::viewer

namespace unfurl::viewer {
namespace {

TEST(PieceList, MeshCurvesGoToTheMeshPieceDriverWithTheirThresholds) {
  PieceList l;
  const MeshCurve a = parse_mesh_curve("v:1,2,3");
  const MeshCurve b = parse_mesh_curve("p:0,0,0/1,0,0");
  EXPECT_EQ(add_piece(l, a, {0.01, 0.02}), 0);
  EXPECT_EQ(add_piece(l, b, {0.03, 0.04}), 1);
  EXPECT_EQ(add_piece(l, parse_mesh_curve("v:1,2,3"), {}), -1);  // already picked
  EXPECT_EQ(describe_piece_curve(l, 1), "p:0,0,0/1,0,0");
  EXPECT_EQ(describe_piece_curve(l, 2), "");
  const PiecesOptions o = pieces_options(l);
  EXPECT_TRUE(o.curves.empty());
  ASSERT_EQ(o.mesh_curves.size(), 2u);
  EXPECT_EQ(describe_mesh_curve(o.mesh_curves[0]), "v:1,2,3");
  ASSERT_EQ(o.curve_grow.size(), 2u);
  EXPECT_EQ(o.curve_grow[1].threshold_right, 0.04);
}

TEST(PieceList, PinningAnAutomaticMeshPieceMakesItsVertexPathAPick) {
  Flattening flat;
  Chart c;
  c.figures.initial_curve = VertexPath{{4, 5, 6}};
  c.figures.automatic = true;
  flat.charts.push_back(c);
  PieceList l;
  ASSERT_TRUE(pin_piece(l, flat, 0));
  ASSERT_TRUE(l.specs[0].mesh_curve);
  EXPECT_EQ(l.specs[0].mesh_curve->vertices, (std::vector<int>{4, 5, 6}));
}

TEST(ShortCurveText, KeepsShortTextsAndShortensLongPathsToTheirEndsAndCount) {
  EXPECT_EQ(short_curve_text("u=12"), "u=12");
  EXPECT_EQ(short_curve_text("v:1,2,3"), "v:1,2,3");
  std::string path = "v:100";
  for (int v = 101; v < 157; ++v) path.append(",").append(std::to_string(v));
  EXPECT_EQ(short_curve_text(path), "v:100,101,...,156 (57 vertices)");
  EXPECT_EQ(short_curve_text("p:1.5,2.5,3.5/4.5,5.5,6.5/7.5,8.5,9.5/1,2,3"), "p:1.5,2.5,3.5/4.5,5.5,6.5/.../1,2,3 (4 points)");
}

}  // namespace
}  // namespace unfurl::viewer
