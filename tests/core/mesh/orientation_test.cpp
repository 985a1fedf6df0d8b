// Consistent orientation (orientation.h): faces reversed on purpose are found and turned back, the
// majority's orientation is kept, a Moebius strip is refused, and a mesh method given a mixed mesh
// no longer folds the reversed faces (LSCM left 214 flipped triangles on such a mesh).
#include "core/mesh/orientation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/registry.h"
#include "core/mesh/validate.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

TriMesh landscape_disc() { return grid_to_mesh(sample_grid(*make_builtin_surface("landscape"), 21, 21)); }

TEST(Orientation, ReversedFacesAreTurnedBackAndTheMajorityKept) {
  const TriMesh good = landscape_disc();
  TriMesh mixed = good;
  int reversed = 0;
  for (int f = 0; f < mixed.num_faces(); f += 5) {
    std::swap(mixed.F(f, 1), mixed.F(f, 2));
    ++reversed;
  }
  ASSERT_GT(validate(mixed).orientation_conflicts.count, 0u);
  // The plan names exactly the reversed faces and leaves the mesh as it is.
  const std::vector<int> plan = faces_to_reorient(mixed);
  ASSERT_EQ(static_cast<int>(plan.size()), reversed);
  for (size_t k = 0; k < plan.size(); ++k) EXPECT_EQ(plan[k], 5 * static_cast<int>(k));
  EXPECT_TRUE(faces_to_reorient(good).empty());
  const OrientationFix fix = orient_consistently(mixed);
  EXPECT_EQ(fix.flipped, reversed);
  EXPECT_EQ(fix.components, 1);
  EXPECT_EQ(validate(mixed).orientation_conflicts.count, 0u);
  EXPECT_EQ(mixed.F, good.F) << "the majority's orientation, face for face";
  // Consistent input is left alone.
  TriMesh same = good;
  EXPECT_EQ(orient_consistently(same).flipped, 0);
  EXPECT_EQ(same.F, good.F);
}

TEST(Orientation, AMoebiusStripIsRefusedNamingTheMesh) {
  // A strip of n quads whose ends are glued with a half twist.
  const int n = 24;
  TriMesh m;
  m.V.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    for (int s = 0; s < 2; ++s) {
      const double w = s == 0 ? -5 : 5;
      const double r = 40 + w * std::cos(t / 2);
      m.V.row(2 * i + s) << r * std::cos(t), r * std::sin(t), w * std::sin(t / 2);
    }
  }
  m.F.resize(2 * n, 3);
  for (int i = 0; i < n; ++i) {
    const int a = 2 * i, b = 2 * i + 1;
    int c = 2 * ((i + 1) % n), d = c + 1;
    if (i == n - 1) std::swap(c, d);  // the half twist
    m.F.row(2 * i) << a, c, b;
    m.F.row(2 * i + 1) << b, c, d;
  }
  try {
    orient_consistently(m, "moebius.obj");
    FAIL() << "a Moebius strip was oriented";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("moebius.obj: not orientable"), std::string::npos) << e.what();
  }
  EXPECT_THROW(flatten_mesh(m, "lscm"), InvalidInput);
}

TEST(Orientation, MeshMethodsOnAMixedMeshNoLongerFoldTheReversedFaces) {
  TriMesh mixed = landscape_disc();
  for (int f = 0; f < mixed.num_faces(); f += 7) std::swap(mixed.F(f, 1), mixed.F(f, 2));
  for (const char* method : {"lscm", "arap"}) {
    const Flattening f = flatten_mesh(mixed, method);
    EXPECT_EQ(summarize_distortion(assembled_mesh(f), {.normalise_area = true}).flipped, 0) << method;
    for (const Problem& p : check_flattening(f)) ADD_FAILURE() << method << ": " << p.text();
    bool noted = false;
    for (const std::string& n : f.notes) noted = noted || n.find("re-oriented") != std::string::npos;
    EXPECT_TRUE(noted) << method;
  }
}

}  // namespace
}  // namespace unfurl
