#pragma once
/// The isolines of a vertex field as surface curves (Lawonn 2014, section 2.5.5 for the crossings;
/// section 3.2 for the curves): each level set becomes curves of points on mesh edges, closed where
/// the level set closes, which the curves file holds and `--cuts`, the smoothing and the viewer read.
#include <Eigen/Core>
#include <vector>

#include "core/curves/surface_curve.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// n values splitting [lo, hi] into n equal bins, one in the middle of each: lo + (k + 1/2)(hi - lo)/n,
/// k = 0..n-1 (none when n < 1 or the range is empty or not finite).
std::vector<double> isoline_levels(double lo, double hi, int n);

/// Where a vertex field's isolines are traced: the triangles of `mesh` on which `phi` is finite at
/// every corner and which are not degenerate (twice their area above 1e-12 of their longest edge
/// squared), over all of mesh's vertices, and phi with its non-finite values replaced by 0.
struct IsolineDomain {
  TriMesh mesh;            ///< mesh.V and the kept faces (none: no isoline)
  Eigen::VectorXd values;  ///< #V
};

/// The isoline domain of phi on mesh (#V values). Throws InvalidInput "isolines: ..." for another
/// number of values or a non-finite level of `levels`.
IsolineDomain isoline_domain(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels);

/// The curves phi = level for each level (in the given order) on the triangles of `mesh` whose three
/// corners have finite values and whose area is not zero (NaN values leave gaps): every crossing of
/// isolines() becomes an edge point (v0 < v1 the edge's ends, t where the linear interpolant is
/// `level`, in (0, 1]), every chain of segments one curve, closed where it closes, named
/// "<name>=<level>" (`name` e.g. the field's). Chains of fewer than 2 points (3 if closed) are left
/// out. The set's vertex_count is mesh's. Throws InvalidInput for phi of the wrong size or a
/// non-finite level.
SurfaceCurveSet isoline_curves(const TriMesh& mesh, const Eigen::VectorXd& phi, const std::vector<double>& levels,
                               const std::string& name = "phi");

}  // namespace unfurl
