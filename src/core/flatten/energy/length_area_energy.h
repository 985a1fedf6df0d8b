#pragma once
/// The modified length-area energy (LAE) of Azariadis and Aspragathos, as Azariadis and Sapidis 2005
/// state it (section 5.1, eqs. 38-40), with its analytic gradient. For flat points m_i (U, #V x 2) of
/// the surface vertices M_i (V, #V x 3, mm),
///
///   E(U)     = a E_length + (1 - a) E_area                                              (eq. 38)
///   E_length = 2 sum_i sum_{j in Omega_i} (|m_i - m_j|^2 - |M_i - M_j|^2)^2 / |M_i - M_j|^2   (eq. 39)
///   E_area   = sum_i sum_{(j,k) in V_i} (det(m_j - m_i, m_k - m_i) - |M_ij x M_ik|)^2 / |M_ij x M_ik|  (eq. 40)
///
/// Omega_i: the vertices joined to i by an edge; V_i: the pairs (j, k) making a triangle with i,
/// ordered as the face (i, j, k) is oriented, so det(m_j - m_i, m_k - m_i) (eq. 40's
/// det(m_i m_j, m_i m_k)) is the signed doubled flat area of the triangle, positive when it keeps the
/// surface's orientation, and |M_ij x M_ik| its doubled surface area: a flipped triangle is penalised
/// by (|det| + |M_ij x M_ik|)^2. Every edge appears twice in eq. 39 (from i and from j) and every
/// triangle three times in eq. 40 (once from each corner, with the same determinant), so
///
///   E_length = 4 sum_edges (l^2 - L^2)^2 / L^2,   E_area = 3 sum_triangles (2a_t - 2A_t)^2 / (2A_t),
///
/// the form computed here (l, a_t flat, L, A_t surface lengths and areas). Both terms are in mm^2;
/// E = 0 exactly for an isometric development of a developable mesh. Triangles of (near) zero surface
/// area (faces_with_area, triangle_frame.h) and edges of zero length are left out.
#include <Eigen/Core>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The surface data of E for one mesh, gathered once: the edges and triangles with their rest
/// lengths and doubled areas.
class LengthAreaEnergy {
 public:
  /// E of `mesh` (V, F; F must index V) with the weight a = `alpha` of eq. 38. Throws InvalidInput
  /// when alpha is outside [0, 1].
  LengthAreaEnergy(const TriMesh& mesh, double alpha);

  /// E(U) for `U` (#V x 2; rows of vertices in no used triangle are ignored).
  double value(const MatrixX2d& U) const;
  /// E(U), with dE/dU written to `grad` (#V x 2, zero for unused vertices).
  double value_and_gradient(const MatrixX2d& U, MatrixX2d& grad) const;
  /// E_length (eq. 39) and E_area (eq. 40) of U, unweighted.
  double length_term(const MatrixX2d& U) const;
  double area_term(const MatrixX2d& U) const;

  double alpha() const { return alpha_; }
  /// The triangles used (#used x 3, rows of F in order), for flip checks of U.
  const MatrixX3i& faces() const { return faces_; }
  /// Their doubled surface areas |M_ij x M_ik| (#used).
  const Eigen::VectorXd& face_area2() const { return face_area2_; }
  /// Their total surface area (mm^2), to make E dimensionless.
  double surface_area() const { return surface_area_; }
  /// The edges of eq. 39 (#edges x 2, each undirected edge of a used triangle once, zero-length
  /// ones left out) and their squared surface lengths |M_i - M_j|^2 (#edges).
  const Eigen::MatrixX2i& edges() const { return edges_; }
  const Eigen::VectorXd& edge_length2() const { return edge_length2_; }
  int num_vertices() const { return num_vertices_; }  ///< rows of the U it takes

 private:
  double evaluate(const MatrixX2d& U, MatrixX2d* grad, double w_length, double w_area) const;

  double alpha_ = 0.5;
  int num_vertices_ = 0;
  Eigen::MatrixX2i edges_;        ///< #edges x 2, each undirected edge of a used triangle once
  Eigen::VectorXd edge_length2_;  ///< |M_i - M_j|^2
  MatrixX3i faces_;               ///< used triangles
  Eigen::VectorXd face_area2_;    ///< |M_ij x M_ik| (twice the surface area)
  double surface_area_ = 0;
};

/// The signed doubled flat area det(u_j - u_i, u_k - u_i) of every row (i, j, k) of F (#F), positive
/// for a triangle oriented as in 3D.
Eigen::VectorXd signed_double_areas(const MatrixX3i& F, const MatrixX2d& U);

}  // namespace unfurl
