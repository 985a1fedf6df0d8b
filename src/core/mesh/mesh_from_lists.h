#pragma once
/// A TriMesh from growing lists of vertices and faces, the form mesh builders collect them in.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The mesh with vertex rows V[i] and face rows F[j] (indices as given, not checked).
TriMesh mesh_from_lists(const std::vector<Eigen::Vector3d>& V, const std::vector<Eigen::Vector3i>& F);

}  // namespace unfurl
