#pragma once
/// A mesh as read from a file, with what the reader has to say about the file.
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct MeshFileContent {
  TriMesh mesh;
  /// The reader's remarks on what it read past rather than refused (a PLY header line with an
  /// unknown keyword, ...), one line each without the file's name; empty for a clean file. Callers
  /// that show a result to a user pass these on (stderr, the report's notes, the viewer).
  std::vector<std::string> notes;
};

}  // namespace unfurl
