// Writes the tests' CAD models into a folder for the command-line test (tests/cli/cad_test.sh):
// cylinder.step, cone.step, half_cylinder.step, patch.step (the trimmed B-spline), cylinder.igs,
// split_cylinder.step (two half faces) and box.step.
// usage: unfurl_cad_fixtures <folder>
#include <filesystem>
#include <iostream>

#include "cad_fixtures.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: unfurl_cad_fixtures <folder>\n";
    return 2;
  }
  const std::string dir = argv[1];
  std::filesystem::create_directories(dir);
  using namespace unfurl::test;
  write_step(cylinder_solid(20, 50), dir + "/cylinder.step");
  write_step(cone_solid(30, 80), dir + "/cone.step");
  write_step(half_cylinder_with_top(25, 40), dir + "/half_cylinder.step");
  write_step(trimmed_bspline_patch(40, 60, 0.3), dir + "/patch.step");
  write_iges(cylinder_solid(20, 50), dir + "/cylinder.igs");
  write_step(split_cylinder(20, 50), dir + "/split_cylinder.step");
  write_step(box_solid(30, 20, 10), dir + "/box.step");
  for (const char* f : {"cylinder.step", "cone.step", "half_cylinder.step", "patch.step", "cylinder.igs",
                        "split_cylinder.step", "box.step"})
    if (!std::filesystem::exists(dir + "/" + f)) {
      std::cerr << "unfurl_cad_fixtures: " << dir << "/" << f << " was not written\n";
      return 1;
    }
  return 0;
}
