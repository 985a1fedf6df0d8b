#pragma once
/// One local/global solver for every energy of the as-rigid-as-possible family (Sorkine and Alexa
/// 2007; Liu, Zhang, Xu, Gotsman and Gortler 2008, section 3): flat points u_v and one rotation R_g in
/// SO(2) per group g of terms,
///
///   E(U) = min over R_g of  sum_g sum_{t in g} w_t | (u_{a_t} - u_{b_t}) - R_g e_t |^2,
///
/// with e_t the term's target edge in the group's own frame. ARAP (mesh/arap.h) has one group per
/// triangle and one term per side (w = cot of the opposite angle, e = the side in the triangle's
/// plane); the energy relaxation of a grid piece (energy/relax_energy.h) one group per grid point and
/// one term per grid neighbour (w = 1 / chord^2, e = the angle preserver's tangent-plane chord).
/// The local step fits every R_g in closed form (the rotation nearest the 2x2 cross-covariance
/// S_g = sum_t w_t (u_a - u_b) e_t^T); the global step solves the Laplacian system of E in the free
/// points with the R_g fixed. Each step minimises E exactly in its own variables, so E never increases.
///
/// As libigl's arap_precomputation / arap_solve and geometry-central's BFF object: the constructor
/// assembles and factors the Laplacian once (with CHOLMOD when the build has it, UNFURL_HAVE_CHOLMOD:
/// simplicial LDL^T, as fast to factor as Eigen's SimplicialLDLT and twice as fast to solve at 100k
/// triangles, supernodal LL^T from 200k free points, 4 times faster to factor at 1M triangles,
/// bench/README.md; Eigen::SimplicialLDLT otherwise), `solve` re-uses the factor for
/// every iteration and for every later call (new start, new fixed values, other stopping rule).
/// Other energies with rotation-invariant local fits (the length-area energy, symmetric Dirichlet
/// by reweighting) plug in as new term sets.
///
/// Plain alternation converges linearly and slowly on long thin pieces (thousands of iterations).
/// `solve` therefore accelerates it by Anderson's mixing (Walker and Ni 2011; for local/global
/// solvers Peng, Deng, Zhang and Liu 2018): with G the global step after the local fit and
/// f = G(X) - X, the next iterate is G(X_k) - dG theta, theta the least-squares fit of f_k by the
/// last m differences dF of f. An accelerated iterate is kept only if it lowers E; otherwise the plain
/// step G(X_k) is taken and the history restarts, so E still never increases and the fixed points
/// (the minimisers) are the plain alternation's.
#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// The terms of E, grouped: terms group_start[g] .. group_start[g+1]-1 share the rotation R_g.
struct LocalGlobalTerms {
  std::vector<int> group_start;    ///< #groups + 1, ascending, group_start[0] = 0
  std::vector<int> a, b;           ///< points of each term (rows of U)
  std::vector<double> w;           ///< weight of each term, >= 0
  std::vector<Eigen::Vector2d> e;  ///< target edge of each term in its group's frame
  int num_groups() const { return static_cast<int>(group_start.size()) - 1; }
  int num_terms() const { return static_cast<int>(a.size()); }
};

/// Stopping rule of LocalGlobalSolver::solve.
struct LocalGlobalOptions {
  int max_iterations = 100;        ///< 0: the start is returned (Converged), E evaluated
  double energy_tolerance = 1e-6;  ///< stop when E_(n-1) - E_n <= energy_tolerance * E_n
  double energy_floor = 0;         ///< stop (converged) when E_n <= energy_floor
  /// Anderson window m (previous differences mixed); 0: plain alternation. The stopping rule is
  /// always tested on a plain step, so acceleration changes how fast, not where, it stops.
  int anderson_window = 6;
  /// What a rejected mix does to the history: true (the default) restarts it from the current pair;
  /// false keeps it, as Peng et al. 2018's safeguard does (the plain step replaces the rejected one,
  /// the differences already seen stay valid secants of the map). Restarting leaves only one
  /// difference for the next mix, which on the mesh relaxation's pieces is rejected again and again
  /// (930 of 1000 mixes on an anchor_dense piece that then stopped at its iteration limit); keeping
  /// the history there cuts the iterations by a third to a half and no piece of the corpus walk
  /// reaches 1000 (docs/bennis_on_meshes.md, bench/README.md "The corpus table").
  bool restart_on_reject = true;
  /// Optional bound on each step: given the current iterate U and the candidate U_try (all points),
  /// the largest t in [0, 1] for which U + s (U_try - U), 0 <= s <= t, stays admissible (e.g. no
  /// triangle falls under an area floor). A mix the bound would shorten is rejected for the plain
  /// step; a plain step with t < 1 is shortened to U + t (U_try - U). The plain step's surrogate is
  /// convex along that segment, so a shortened plain step still never raises E. Empty: every step is
  /// taken whole.
  std::function<double(const MatrixX2d&, const MatrixX2d&)> step_bound = {};
  /// Called before iteration n >= 1 starts; may throw (cancellation). Empty: nothing.
  std::function<void(int)> before_iterate = {};
  /// Called after every iterate n >= 1 with (n, U_n, E_n), before its stopping test. Empty: nothing.
  std::function<void(int, const MatrixX2d&, double)> on_iterate = {};
};

struct LocalGlobalResult {
  enum class Stop { Converged, MaxIterations, NonFinite, SolveFailed };
  MatrixX2d U;                 ///< #points x 2: the last finite iterate (the start when none)
  std::vector<double> energy;  ///< E of the start and of every iterate done (as E(U) above)
  int iterations = 0;          ///< iterates done
  Stop stop = Stop::Converged;
  int bounded_steps = 0;      ///< steps step_bound shortened
  bool last_bounded = false;  ///< the last step was shortened: a stop there is the bound's, not E's
  bool converged() const { return stop == Stop::Converged; }
};

/// E(U) of `terms` with the best rotations (the local step), without a factorisation; fills `R`
/// (#groups) when given. A group whose cross-covariance vanishes gets the identity.
double local_global_energy(const LocalGlobalTerms& terms, const MatrixX2d& U,
                           std::vector<Eigen::Matrix2d>* R = nullptr);

class LocalGlobalSolver {
 public:
  /// Precomputation: the Laplacian L of E over the free points (those with free[p] true; the others
  /// keep their values in U during solve) assembled from `terms` and factored. num_points = #rows of
  /// U. factored() is false when L is singular: a free point in no term, or a connected part of the
  /// term graph without a fixed point (checked on the graph, then by the factorisation).
  LocalGlobalSolver(LocalGlobalTerms terms, int num_points, const std::vector<bool>& free);
  ~LocalGlobalSolver();
  LocalGlobalSolver(LocalGlobalSolver&&) noexcept;
  LocalGlobalSolver& operator=(LocalGlobalSolver&&) noexcept;

  bool factored() const { return factored_; }
  int num_free() const { return n_free_; }
  const LocalGlobalTerms& terms() const { return terms_; }
  /// Replaces every term's target edge e_t (#terms, as terms().e) and keeps the factor: L depends on
  /// the weights and the points of the terms only, the targets enter the right-hand side and the
  /// local step (an augmented Lagrangian's rounds move targets alone, charts/match_seams.h). Throws
  /// InvalidInput for another count or a non-finite target.
  void set_targets(std::vector<Eigen::Vector2d> e);

  /// Alternates global and local steps from U0 (fixed points keep their U0 rows) until opts' rule
  /// stops it: E_0 <= energy_floor, max_iterations 0 or no free point return the start as Converged.
  /// Needs factored() (else Stop::SolveFailed at once). Stop::NonFinite when an iterate's E is not finite (U is then
  /// the last finite iterate); Stop::SolveFailed when the solve fails or gives non-finite points.
  LocalGlobalResult solve(const MatrixX2d& U0, const LocalGlobalOptions& opts = {}) const;

  /// One solve with the kept factor, L X = b over the free points: each free point p's row of U
  /// (#points x 2) becomes X's, from b's row p (#points x 2; fixed points' rows of b are not read,
  /// their rows of U are left as they are). ARAP's one-factor start (mesh/arap.h). False, with U
  /// unchanged, when nothing was factored, b has not #points rows, or the solve fails or is not finite.
  bool solve_laplacian(const MatrixX2d& b, MatrixX2d& U) const;

 private:
  struct Factor;
  /// X (#free x 2) = the global step's solution for the rotations R (per group (cos, sin)), from
  /// U's fixed rows; false when the solve failed.
  bool global_step(const MatrixX2d& U, const std::vector<Eigen::Vector2d>& R, Eigen::MatrixXd& rhs,
                   Eigen::MatrixXd& X) const;
  /// Writes the free values X into their rows of U.
  void scatter(const Eigen::MatrixXd& X, MatrixX2d& U) const;

  LocalGlobalTerms terms_;
  int num_points_ = 0;
  int n_free_ = 0;
  std::vector<int> var_;            ///< #points: column of a free point, -1 for a fixed one
  std::vector<int> var_a_, var_b_;  ///< #terms: var_ of each term's a and b
  std::unique_ptr<Factor> factor_;  ///< the Cholesky factor of the Laplacian over the free points
  bool factored_ = false;
};

}  // namespace unfurl
