#pragma once
/// Per-vertex principal curvatures and directions from per-triangle shape operators (Algorithm 1 of
/// Lawonn 2014, section 2.5, after Rusinkiewicz 2004: the stored seed text begins at
/// Algorithm 1, so eqs. 9-11 follow Rusinkiewicz's paper), and the derivative of the shape
/// operator (its equation 12).
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

using MatrixX4d = Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor>;

/// Tunables of shape_operator.
struct ShapeOperatorOptions {
  /// Unit vertex normals (#V x 3) to differentiate, e.g. exact ones from a parametric surface;
  /// empty: vertex_normals(mesh). Non-unit rows are normalised.
  MatrixX3d normals;
  /// Also estimate the derivative tensor C of equation 12 (a second pass over the faces).
  bool derivative = false;
};

/// Per-vertex result of shape_operator (all #V).
struct ShapeOperatorResult {
  Eigen::VectorXd k1, k2;  ///< principal curvatures, k1 >= k2, 1/mm, signs of fundamental_forms.h
  MatrixX3d d1, d2;        ///< unit principal directions for k1 and k2, tangent to `normal`, d2 = normal x d1
  MatrixX3d normal;        ///< the unit normals used
  /// Equation 12 in the frame (d1, d2), #V x 4 (a, b, c, d): D_d1 S = [a b; b c], D_d2 S = [b c; c d],
  /// 1/mm^2. So a = d k1 / ds along d1 and d = d k2 / ds along d2. Empty unless options.derivative.
  MatrixX4d dcurv;
  std::vector<bool> boundary;  ///< vertex on a boundary edge: fewer faces, a one-sided estimate
};

/// Algorithm 1: for each triangle, the frame x = (p_j - p_i)/|p_j - p_i|, y = n_f x x (eq. 9) and the
/// symmetric 2x2 shape operator S fitted by least squares to S (e.x, e.y) = -(dn.x, dn.y) over its
/// three edges e and the normal differences dn along them (eq. 10); S is rotated into the frame of
/// each of its vertices (the vertex frame turned onto the triangle's plane, eq. 11), weighted by the
/// corner's mixed Voronoi area and averaged; the eigenpairs of the average give k1 >= k2, d1, d2.
/// With options.derivative the same is done one order up (eq. 12): per triangle the symmetric tensor C
/// is fitted to the differences of the vertex shape operators along the edges, and averaged the same
/// way. Sign convention: the seed's S maps e to +dn; here S = -dn/dx (the Weingarten map), so that
/// k1 + k2 = 2H of fundamental_forms.h with the same normal (a sphere with outward normals has
/// k = -1/R). Throws InvalidInput for an empty mesh, non-finite coordinates, an index out of range, a
/// degenerate triangle, or options.normals of the wrong size, non-finite or zero.
ShapeOperatorResult shape_operator(const TriMesh& mesh, const ShapeOperatorOptions& options = {});

}  // namespace unfurl
