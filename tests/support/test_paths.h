#pragma once
/// Paths the tests need: the source tree, the build tree, and Debian's shared test data.
#include <string>

namespace unfurl::test {

/// Absolute path of a file under the source tree, e.g. source_path("assets/x.obj").
std::string source_path(const std::string& rel);
/// A fresh scratch directory under the build tree for this test (created if needed).
std::string scratch_dir(const std::string& name);
/// Directory holding CGAL's demo meshes (data/meshes from libcgal-demo), extracted once into the
/// build tree; empty string if the package is not installed.
std::string cgal_mesh_dir();
/// Directory of assimp-testmodels (/usr/share/assimp/models), empty if absent.
std::string assimp_models_dir();

}  // namespace unfurl::test
