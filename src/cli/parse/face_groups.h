#pragma once
/// The value of --join-faces (the command line and the viewer): which faces of a CAD model are
/// joined into one piece each (join_faces.h).
#include <string>
#include <vector>

namespace unfurl::cli {

struct FaceGroups {
  bool all = false;                      ///< "all": every set of faces connected by shared edges
  std::vector<std::vector<int>> groups;  ///< else the groups, as given
};

/// "all", or groups of 0-based face numbers, the numbers of a group separated by commas and the
/// groups by '/': "0,1,2" (one group), "0,1/3,4" (two). Throws UsageError naming --join-faces for any
/// other text, a group of one face, and a face in two groups.
FaceGroups parse_face_groups(const std::string& text);

}  // namespace unfurl::cli
