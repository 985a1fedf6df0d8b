#pragma once
/// Damped Newton (Levenberg-Marquardt) minimisation over flat coordinates U that never reaches a
/// fold. Each iteration solves (H + mu I) p = -g with H a positive semi-definite stand-in for the
/// Hessian (Gauss-Newton's J^T W J for a sum of squares, a projected Hessian otherwise) or the
/// exact Hessian (then mu grows until H + mu I has a Cholesky factor, below), factored by
/// SparsePsdSolver (sparse_psd_solver.h: symbolic analysis once, numbers each iteration), mu =
/// lambda times the mean diagonal of H (lambda lowered after a full step, raised after a failed
/// one: Nocedal and Wright, Numerical Optimization, 2nd ed., section 10.3), then searches along p
/// with Armijo backtracking (or, after a full step, doubling it while E falls) below `step_fraction`
/// of the largest step before a triangle's signed
/// area reaches zero (max_flip_free_step, flip_free_step.h; Smith and Schaefer 2015). A start with
/// every triangle positive keeps every triangle positive at every iterate (a trial step is also
/// refused where rounding left a triangle without positive area); a step the bound shrinks to
/// rounding size stops the run (Stalled: pressed against a fold).
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <functional>
#include <vector>

#include "core/flatten/energy/flip_free_minimiser_result.h"
#include "core/flatten/progress.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct FlipFreeNewtonOptions {
  int max_iterations = 500;
  /// Converged when the step's predicted decrease -g.p / 2 (the quadratic model's) is at most
  /// tolerance * E, or E <= energy_floor.
  double tolerance = 1e-8;
  double energy_floor = 0;     ///< absolute: E at or below it is converged (roundoff of an exact solution)
  double step_fraction = 0.9;  ///< share of the flip-free step a trial step may take, in (0, 1)
  double lambda = 1e-8;        ///< the first damping, relative to the mean diagonal of H (> 0)
  /// Progress and cancellation (optional): checked before each iteration, fraction n / max_iterations.
  Progress* progress = nullptr;
};

/// E(U); with `grad` given, dE/dU written to it (#V x 2); with `hessian` given, the symmetric model
/// matrix (2 #V x 2 #V, unknown 2v + c, at least its lower triangle with every diagonal entry; the
/// same pattern on every call), positive semi-definite or not. The minimiser asks for `hessian` at
/// the start and at each accepted iterate only (line-search trials pass neither `grad` nor it).
using EnergyWithHessian =
    std::function<double(const MatrixX2d& U, MatrixX2d* grad, Eigen::SparseMatrix<double>* hessian)>;

/// Minimises `energy` from `U0` (#V x 2) keeping every triangle of `F` (rows index U0) positively
/// oriented. Throws InvalidInput naming the first triangle when U0 has one of signed area <= 0, or
/// for options out of range (max_iterations < 0, tolerance < 0, step_fraction outside (0, 1),
/// lambda <= 0); SolverError when the damped system cannot be factored at any damping.
/// Stops as FlipFreeMinimiserResult says (Tolerance, Floor, Stalled or MaxIterations; never Stationary).
FlipFreeMinimiserResult minimise_flip_free_newton(const EnergyWithHessian& energy, const MatrixX3i& F, MatrixX2d U0,
                                                  const FlipFreeNewtonOptions& opts = {});

}  // namespace unfurl
