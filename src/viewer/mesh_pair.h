#pragma once
/// What the viewer shows: one surface with two UV sets on the same V and F (left: Catmull's
/// parameter UVs or a stand-in, right: the flattening), plus its seams.
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"
#include "render/line_buffers.h"

namespace unfurl::viewer {

struct MeshPair {
  TriMesh catmull;                      ///< left of the split view (parameter units)
  TriMesh flat;                         ///< right of the split view (UVs in mm)
  std::vector<render::Segment3> seams;  ///< 3D seam segments
  std::string catmull_label = "Catmull";
  std::string flat_label = "flattened";
  std::string source;  ///< what was loaded, for the panel
};

/// UVs by orthogonal projection onto the plane of the two longest axes of the bounding box (mm),
/// one UV per vertex.
void set_planar_projection_uv(TriMesh& mesh);

/// A pair from an OBJ file: right = the file's vt UVs ("file UVs"; the planar projection if it has
/// none), left = the planar projection ("projection"), standing in for Catmull's parameter UVs, which
/// a mesh from a file does not have. Seams are the 3D edges where the file's UVs are cut. Throws
/// IoError naming the file.
MeshPair mesh_pair_from_obj(const std::string& path);

}  // namespace unfurl::viewer
