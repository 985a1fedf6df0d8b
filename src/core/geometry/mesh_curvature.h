#pragma once
/// Per-vertex Gaussian curvature by angle defect and mean curvature from the cotangent Laplacian of
/// the positions, over mixed Voronoi areas (Lawonn 2014, section 2.5, curvature; Meyer, Desbrun,
/// Schroeder and Barr 2003).
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Per-vertex curvature of a triangle mesh (all #V).
struct MeshCurvatureResult {
  Eigen::VectorXd K;             ///< angle_defect / area, 1/mm^2 (on the boundary: see mesh_curvature)
  Eigen::VectorXd H;             ///< mean curvature, 1/mm, sign of fundamental_forms.h (see mesh_curvature)
  Eigen::VectorXd angle_defect;  ///< 2 pi - sum of angles inside, pi - sum of angles on the boundary, rad
  Eigen::VectorXd area;          ///< mixed Voronoi area A_i, mm^2
  MatrixX3d normal;              ///< unit vertex normals (vertex_normals.h) that sign H, #V x 3
  std::vector<bool> boundary;    ///< vertex on a boundary (or non-manifold) edge
};

/// Discrete Gaussian and mean curvature per vertex.
/// K_i = (2 pi - sum_f theta_f(i)) / A_i with the corner angles theta and the mixed Voronoi area A_i
/// (voronoi_area.h); the defects sum to 2 pi chi (discrete Gauss-Bonnet).
/// H_i = sign(dx_i . n_i) |dx_i| / 2, where dx_i = 1 / (2 A_i) sum_j (cot a_ij + cot b_ij)(x_j - x_i)
/// is the cotangent Laplacian of the positions (laplace_beltrami.h, cotangent weights) and n_i the
/// vertex normal. Signs follow fundamental_forms.h: H = (k1 + k2) / 2 with the normal, so a sphere
/// with outward normals (counter-clockwise faces seen from outside) has H = -1/R and K = 1/R^2.
/// Boundary vertices are not estimated but marked: `boundary` is true there, their angle defect is
/// pi - sum of angles (the turning of the boundary, which keeps Gauss-Bonnet exact), K is that
/// defect over A_i and H uses the one-sided cotangents: neither approximates the surface's curvature,
/// so callers exclude them. A vertex in no face gets K = H = 0 and area 0. Throws InvalidInput for an empty mesh,
/// non-finite coordinates, an index out of range or a degenerate triangle.
MeshCurvatureResult mesh_curvature(const TriMesh& mesh);

}  // namespace unfurl
