#pragma once
/// Merging of corners at exactly equal positions into shared vertices (STL, PLY soups).
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The mesh whose vertices are the distinct points of P (#P x 3 as x0 y0 z0 x1 ...), numbered by first
/// occurrence, and whose faces are `corners` (3 indices into P per triangle) mapped onto them. Points
/// are equal when their three coordinates compare equal as doubles (-0 == +0; P must hold no NaN).
/// O(#P log #P).
TriMesh weld_positions(const std::vector<double>& P, const std::vector<int>& corners);

}  // namespace unfurl
