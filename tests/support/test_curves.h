#pragma once
/// Surface curves built in code for the curve and cut tests.
#include <Eigen/Core>

#include "core/curves/surface_curve.h"

namespace unfurl::test {

/// The closed curve where the plane n.x = c meets a convex mesh: the vertices on the plane (exactly)
/// and the crossings of the edges whose ends lie on either side, in order of angle around n.
SurfaceCurve plane_section(const TriMesh& m, const Eigen::Vector3d& n, double c);

}  // namespace unfurl::test
