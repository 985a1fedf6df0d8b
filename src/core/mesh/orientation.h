#pragma once
/// Consistent orientation of a triangle mesh: two faces across an interior manifold edge must run
/// along it in opposite directions, or their normals disagree and every flattening folds one of them
/// over (LSCM and ARAP read the orientation of each triangle). Scanned and exported meshes often mix
/// orientations; the fix is local, since orientability is a property of each connected part.
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// What orient_consistently did.
struct OrientationFix {
  int flipped = 0;     ///< faces whose corner order was reversed
  int components = 0;  ///< connected parts (through manifold edges) that were oriented
};

/// Reverses faces of `mesh` (corners 1 and 2 swapped in F, and in FUV when present) so that the faces
/// of every part connected through manifold edges (two face sides) agree; in each part the orientation
/// that most faces already have is kept (ties: that of the part's first face). Non-manifold edges (3
/// or more sides) do not connect. Throws InvalidInput naming `where` and a face when a part is not
/// orientable (a Möbius strip: walking around it brings a face back reversed).
OrientationFix orient_consistently(TriMesh& mesh, const std::string& where = "mesh");
/// The faces orient_consistently would reverse, in ascending order, without changing the mesh (empty
/// when it is consistent); throws as it does.
std::vector<int> faces_to_reorient(const TriMesh& mesh, const std::string& where = "mesh");

}  // namespace unfurl
