#include "core/surface/builtin_surfaces.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/surface/sampled_grid.h"

namespace unfurl {
namespace {

TEST(BuiltinSurfaces, AllSevenNamesAreAvailable) {
  for (const char* n : {"cylinder", "cone", "hemisphere", "sphere", "torus", "landscape", "shoe-last"}) {
    EXPECT_TRUE(is_builtin_surface(n)) << n;
    EXPECT_EQ(make_builtin_surface(n)->name(), n);
    EXPECT_FALSE(builtin_surface_doc(n).empty());
  }
  EXPECT_FALSE(is_builtin_surface("teapot"));
}

TEST(BuiltinSurfaces, ParametersOverrideDefaults) {
  const SurfacePtr a = make_builtin_surface("sphere", {{"radius", 10}});
  EXPECT_NEAR(a->position(0, 0).norm(), 10, 1e-12);
  const SurfacePtr t = make_builtin_surface("torus", {{"radius", 30}, {"tube", 5}});
  EXPECT_NEAR(t->position(0, 0).x(), 35, 1e-12);
  const SurfacePtr c = make_builtin_surface("cylinder", {{"radius", 7}, {"height", 3}});
  EXPECT_NEAR(c->position(0, 3).z(), 3, 1e-12);
}

TEST(BuiltinSurfaces, UnknownNamesAndBadValuesAreNamedInTheError) {
  try {
    make_builtin_surface("teapot");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("teapot"), std::string::npos);
  }
  try {
    make_builtin_surface("cone", {{"radius", 3}});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'radius'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("half_angle"), std::string::npos);
  }
  EXPECT_THROW(make_builtin_surface("cone", {{"half_angle", 95}}), InvalidInput);
  EXPECT_THROW(make_builtin_surface("sphere", {{"radius", -1}}), InvalidInput);
  EXPECT_THROW(make_builtin_surface("sphere", {{"radius", std::nan("")}}), InvalidInput);
  EXPECT_THROW(make_builtin_surface("torus", {{"tube", 80}}), InvalidInput);
}

}  // namespace
}  // namespace unfurl
