// The mesh relaxation's step bound (relax_step_bound.h): exact cases of the area bound and the
// outline test, and on corpus meshes the relaxation it makes converge (mesh_relax.h).
#include "core/flatten/mesh/relax_step_bound.h"

#include <gtest/gtest.h>

#include <string>

#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "support/test_paths.h"

namespace unfurl {
namespace {

// One right triangle (0,0), (1,0), (0,1), area 1/2, its apex moving straight down to (0,-1): the
// signed area is (1 - 2s)/2 along the step, so it reaches a floor F at s = (1/2 - F) and the bound is
// 0.9 of that.
TEST(RelaxStepBound, AreaBoundIsTheExactRootOfTheAreaAlongTheStep) {
  MatrixX2d U(3, 2), T(3, 2);
  U << 0, 0, 1, 0, 0, 1;
  T << 0, 0, 1, 0, 0, -1;
  const std::vector<std::array<int, 3>> f{{0, 1, 2}};
  EXPECT_NEAR(fold_free_step(U, T, f, {0.05}), 0.9 * 0.45, 1e-15);
  EXPECT_NEAR(fold_free_step(U, T, f, {0.0}), 0.9 * 0.5, 1e-15);
  // A step that grows the triangle, or a rigid turn of it, is taken whole.
  MatrixX2d G(3, 2), R(3, 2);
  G << 0, 0, 2, 0, 0, 2;
  R << 0, 0, 0, 1, -1, 0;
  EXPECT_EQ(fold_free_step(U, G, f, {0.05}), 1.0);
  EXPECT_EQ(fold_free_step(U, R, f, {0.05}), 1.0);
  // Two corners moving onto the third: area (1 - s)^2 / 2, a floor of 0.08 reached at s = 0.6.
  MatrixX2d Q(3, 2);
  Q << 0, 0, 0, 0, 0, 0;
  EXPECT_NEAR(fold_free_step(U, Q, f, {0.08}), 0.9 * 0.6, 1e-15);
  // Already at its floor: no step that shrinks it.
  EXPECT_EQ(fold_free_step(U, T, f, {0.5}), 0.0);
  // Of two faces the one whose floor comes first limits the step, and is named.
  MatrixX2d U2(4, 2), T2(4, 2);
  U2 << 0, 0, 1, 0, 0, 1, 1, 1;
  T2 << 0, 0, 1, 0, 0, -1, 1, 1;  // corner 2 moves down: face {1, 3, 2} grows, face {0, 1, 2} shrinks
  int limiting = -2;
  EXPECT_NEAR(fold_free_step(U2, T2, {{1, 3, 2}, {0, 1, 2}}, {0.05, 0.05}, &limiting), 0.9 * 0.45, 1e-15);
  EXPECT_EQ(limiting, 1);
  EXPECT_EQ(fold_free_step(U2, U2, {{0, 1, 2}}, {0.05}, &limiting), 1.0);
  EXPECT_EQ(limiting, -1);  // a whole step: no face limits it
  // A face degenerate in the start (collinear corners, a floor of its own zero area) does not stop a
  // step that leaves it be or opens it; it stops one that would turn it over.
  MatrixX2d D(3, 2), Open(3, 2), Over(3, 2);
  D << 0, 0, 1, 0, 2, 0;
  Open << 0, 0, 1, 1, 2, 0;
  Over << 0, 0, 1, -1, 2, 0;
  const std::vector<std::array<int, 3>> flat{{0, 2, 1}};  // counter-clockwise once opened upwards
  EXPECT_EQ(fold_free_step(D, D, flat, {0.0}), 1.0);
  EXPECT_EQ(fold_free_step(D, Open, flat, {0.0}), 1.0);
  EXPECT_EQ(fold_free_step(D, Over, flat, {0.0}, &limiting), 0.0);
  EXPECT_EQ(limiting, 0);
}

// The outline test: a square's outline does not cross itself, a bow tie's does; segments that share
// an end (neighbours on the outline) and segments that only touch are not crossings.
TEST(RelaxStepBound, OutlineCrossingIsAProperCrossingOfNonNeighbours) {
  MatrixX2d U(4, 2);
  U << 0, 0, 1, 0, 1, 1, 0, 1;
  const std::vector<std::array<int, 2>> square{{0, 1}, {1, 2}, {2, 3}, {3, 0}};
  EXPECT_FALSE(outline_crosses(U, square));
  const std::vector<std::array<int, 2>> bow{{0, 1}, {1, 3}, {3, 2}, {2, 0}};  // 1-3 and 2-0 cross at (0.5, 0.5)
  EXPECT_TRUE(outline_crosses(U, bow));
  MatrixX2d T(4, 2);
  T << 0, 0, 2, 0, 1, 0, 1, 1;  // the segment 2-3 stands on 0-1 at (1, 0): touching, not crossing
  EXPECT_FALSE(outline_crosses(T, {{0, 1}, {2, 3}}));
}

// Two triangles, the second slid rigidly onto the first: no area changes, so the area bound lets the
// whole step through, and the outline test halves it to where the outlines are apart; a step that
// flips the second triangle is held by the area bound at 0.9 of its root.
TEST(RelaxStepBound, BoundHalvesAStepThatWouldCrossTheOutline) {
  MatrixX2d U(6, 2);
  U << 0, 0, 1, 0, 0, 1, 3, 0, 4, 0, 3, 1;
  const std::vector<std::array<int, 3>> faces{{0, 1, 2}, {3, 4, 5}};
  RelaxStepBound bound(faces, {0.5, 0.5}, U);
  MatrixX2d W = U;
  for (int r = 3; r < 6; ++r) W.row(r) += Eigen::RowVector2d(-3.5, 0.2);
  EXPECT_EQ(bound(U, W), 0.5);  // at t = 1 the second triangle's left side crosses the first's hypotenuse
  EXPECT_STREQ(bound.last_reason(), "outline");
  EXPECT_EQ(bound(U, U), 1.0);
  MatrixX2d F = U;
  F.row(5) << 3, -1;  // apex of the second through its base: area (1 - 2 s) / 2, floor 0.05
  EXPECT_NEAR(bound(U, F), 0.9 * 0.45, 1e-15);
  EXPECT_STREQ(bound.last_reason(), "area");
  // The face that held it is the contact the relaxation holds next (its corners fixed).
  EXPECT_EQ(bound.last_floor_face(), (std::array<int, 3>{3, 4, 5}));
  EXPECT_EQ(bound.last_contact(), (std::array<int, 4>{3, 4, 5, -1}));
}

// On corpus meshes the relaxation converges by its stopping rule: before the history was kept across
// rejected Anderson mixes, anchor_dense had three pieces stopped at the 1000-iteration limit and
// blade one, and anchor_dense's piece whose relaxed minimum pulled its outline across itself fell back
// to iterate 4. Now every piece of both meets the rule (the folding one with its outline's contact
// held), with no flip, overlap or other problem; the folding piece says so in its note. fandisk_large
// has a piece whose free minimum crosses its outline 98 times: it meets the rule after 66 contacts
// (kMaxContacts), where at 32 it stopped. A folding piece's held run starts from the free run's last
// fold-free iterate 2^k (whose iterations count in the piece's), or from the development when even
// iterate 1 folds.
TEST(MeshRelaxCorpus, EveryPieceOfAnchorDenseBladeAndFandiskLargeMeetsItsStoppingRule) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  int from_iterate = 0;
  for (const char* file : {"anchor_dense.off", "blade.off", "fandisk_large.off"}) {
    SCOPED_TRACE(file);
    const Flattening f = flatten_mesh(read_mesh(dir + "/" + file), "relax");
    for (const Chart& c : f.charts) {
      EXPECT_TRUE(c.figures.converged);
      EXPECT_LT(c.figures.iterations, 1000);
      for (const std::string& n : c.figures.notes) {
        EXPECT_EQ(n.find("max iterations"), std::string::npos) << n;
        EXPECT_EQ(n.find("is kept"), std::string::npos) << n;
        if (n.find("its minimum folds") != std::string::npos) {
          EXPECT_NE(n.find("it met its stopping rule without folding"), std::string::npos) << n;
          // The held run starts where the free run was last fold-free (its iterations counted), or
          // from the development when even iterate 1 folds.
          if (const size_t at = n.find("held from iterate "); at != std::string::npos) {
            ++from_iterate;
            EXPECT_GE(c.figures.iterations, std::stoi(n.substr(at + 18))) << n;
          } else {
            EXPECT_NE(n.find("held from the development"), std::string::npos) << n;
          }
        }
      }
    }
    EXPECT_TRUE(check_flattening(f).empty());
  }
  EXPECT_GE(from_iterate, 1);
}

// mpi.off and u.off (libcgal-demo): a piece's relaxed minimum folds, and under the fold bound a
// triangle reaches a tenth of its area, where the relaxation stopped short of its rule
// (not_converged) while only the outline's contacts were held (and on mpi.off a face degenerate in
// the development stopped every step). With the triangle's corners held as well, every piece meets
// its stopping rule, and the note says what was held.
TEST(MeshRelaxCorpus, ATriangleAtItsAreaFloorIsHeldAndTheRelaxationGoesOn) {
  const std::string dir = test::cgal_mesh_dir();
  if (dir.empty()) GTEST_SKIP() << "libcgal-demo data not installed";
  for (const char* file : {"mpi.off", "u.off"}) {
    SCOPED_TRACE(file);
    const Flattening f = flatten_mesh(read_mesh(dir + "/" + file), "relax");
    int held = 0;
    for (const Chart& c : f.charts) {
      EXPECT_TRUE(c.figures.converged);
      for (const std::string& n : c.figures.notes)
        if (n.find("at a tenth of their area held") != std::string::npos) {
          ++held;
          EXPECT_NE(n.find("it met its stopping rule without folding"), std::string::npos) << n;
        }
    }
    EXPECT_GE(held, 1);
    EXPECT_TRUE(check_flattening(f).empty());
  }
}

}  // namespace
}  // namespace unfurl
