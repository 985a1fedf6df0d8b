#pragma once
/// The LSCM system (lscm.h; Levy, Petitjean, Ray and Maillot 2002) assembled as a quadratic form and
/// factored once. With z_v = u_v + i v_v the flat point of vertex v as a complex number, the energy
/// E = sum_T |r_T|^2 of lscm.h is the Hermitian form
///
///   E(z) = z^H H z,   H_jk = sum_T conj(w_j^T) w_k^T,   w_k^T = (zeta_{k+2} - zeta_{k+1}) / sqrt(2 A_T),
///
/// with zeta the triangle's corners in its own plane (triangle_frame.h, counter-clockwise). Its real
/// part is twice the cotangent Laplacian on u and on v (Re H_jk = -cot of the angle opposite edge jk,
/// summed over the edge's triangles): 4 times the Dirichlet energy. Its imaginary part is the signed
/// flat area, -4 A(u, v): +-1 per directed triangle side, which cancels on every interior edge of a
/// consistently oriented mesh. So E = 4 (E_D - A), "Dirichlet energy minus flat area" (the
/// conformal energy E_C = E_D - A of Mullen, Tong, Alliez and Desbrun 2008), u and v coupled only
/// along the boundary, and H has exactly the sparsity of the cotangent Laplacian: n complex
/// unknowns instead of the 2n real ones of the normal equations A^T A of the least-squares form,
/// whose pattern couples u and v at every edge (4 times the non-zeros, 8 times the work to factor).
/// The pinned vertices p go to the right-hand side: H_ff z_f = -H_fp z_p, H_ff Hermitian positive
/// definite once every piece has two pins. Its Cholesky factor is kept (CHOLMOD's supernodal LL^H
/// from 10 000 unknowns when the build has CHOLMOD, UNFURL_HAVE_CHOLMOD; Eigen's SimplicialLDLT
/// below and otherwise), so a new solve with the pins elsewhere costs only the back-substitution.
#include <array>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/SparseCore>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The input checks of every LSCM entry point: InvalidInput naming the reason for an empty mesh, a
/// face index outside V or a non-finite vertex.
void check_lscm_input(const TriMesh& mesh);

/// H above over all #V vertices (#V x #V, both triangles stored), triangles of area at most 1e-12 of
/// the mean left out: E(uv) = Re(z^H H z) = lscm_energy(mesh, uv) for z = uv.col(0) + i uv.col(1).
/// Throws InvalidInput as lscm_energy for an empty or broken mesh.
Eigen::SparseMatrix<std::complex<double>> lscm_energy_form(const TriMesh& mesh);

/// The factored LSCM system of one mesh (every connected piece at once), for the pins chosen at
/// construction; solve() places the pins anywhere and returns the minimiser of E.
class LscmSolver {
 public:
  /// Pins: the two farthest-apart boundary vertices of each piece (lscm.h). Validates the mesh as
  /// flatten_lscm does (same InvalidInput messages: empty mesh, index outside V, non-finite vertex,
  /// degenerate component, closed piece, piece that is not a topological disc); SolverError when the
  /// system cannot be factored.
  explicit LscmSolver(const TriMesh& mesh);
  /// The given vertices pinned instead (each in a triangle of positive area, no repeats, at least
  /// two in every piece: InvalidInput otherwise). More than two pins make the result depend on where
  /// they are placed beyond a similarity.
  LscmSolver(const TriMesh& mesh, std::vector<int> pinned);
  /// The checks, pieces and default pins of LscmSolver(mesh) and H_fp, without H_ff or its factor:
  /// right_hand_side works, solve throws SolverError. What ARAP's one-factor start needs (arap.h).
  static LscmSolver unfactored(const TriMesh& mesh);
  ~LscmSolver();
  LscmSolver(LscmSolver&&) noexcept;
  LscmSolver& operator=(LscmSolver&&) noexcept;

  /// The pinned vertices, in the order of the rows of solve()'s argument.
  const std::vector<int>& pinned() const { return pinned_; }
  /// Per piece, its two farthest-apart boundary vertices (the default pins, whatever was pinned).
  const std::vector<std::array<int, 2>>& farthest_pins() const { return farthest_; }
  /// The default pin positions: per piece its first farthest pin at 0 and the second at
  /// (|V_p1 - V_p0|, 0), in the order of pinned() (with the default pins only).
  MatrixX2d default_pin_uv() const;

  const Eigen::VectorXi& piece() const { return piece_; }                ///< #F component of each triangle
  const std::vector<int>& vertex_piece() const { return vertex_piece_; }  ///< #V (-1: in no kept triangle)
  int num_pieces() const { return num_pieces_; }
  int dropped() const { return dropped_; }  ///< zero-area triangles left out of E
  int num_unknowns() const { return n_free_; }  ///< complex unknowns (free vertices)

  /// The minimiser of E with pinned()[i] at pin_uv.row(i): #V x 2, 0 for vertices in no kept
  /// triangle. Back-substitution with the kept factor only. InvalidInput when pin_uv has not
  /// #pinned rows or is not finite; SolverError when the solve fails or nothing was factored
  /// (unfactored()).
  MatrixX2d solve(const MatrixX2d& pin_uv) const;
  /// The right-hand side b = -H_fp z_p of the system H_ff z_f = b for pinned()[i] at pin_uv.row(i),
  /// #V x 2: (Re b_v, Im b_v) in the row of every free vertex v, 0 in the pins' rows and unused
  /// ones. InvalidInput as solve.
  MatrixX2d right_hand_side(const MatrixX2d& pin_uv) const;

 private:
  LscmSolver();
  struct Factor;
  void build(const TriMesh& mesh, const std::vector<int>* pinned, bool factor);
  Eigen::VectorXcd pin_values(const MatrixX2d& pin_uv) const;

  int num_vertices_ = 0;
  std::vector<int> pinned_;
  std::vector<std::array<int, 2>> farthest_;
  std::vector<double> pin_distance_;  ///< per piece, |V_p1 - V_p0| of its farthest pins
  Eigen::VectorXi piece_;
  std::vector<int> vertex_piece_;
  int num_pieces_ = 0;
  int dropped_ = 0;
  int n_free_ = 0;
  std::vector<int> var_;  ///< #V: unknown of a free vertex, -1 otherwise
  Eigen::SparseMatrix<std::complex<double>> H_fp_;  ///< #free x #pinned
  std::unique_ptr<Factor> factor_;
};

}  // namespace unfurl
