#pragma once
/// Limited-memory BFGS (Nocedal and Wright, Numerical Optimization, 2nd ed., Algorithm 7.4 and the
/// two-loop recursion 7.5) over flat coordinates U, with a backtracking Armijo line search whose step
/// never reaches a fold: every trial step is at most `step_fraction` of the largest step before any
/// triangle's signed flat area reaches zero (max_flip_free_step, flip_free_step.h), so a start with
/// every triangle positive keeps every triangle positive at every iterate. This is the
/// "fraction to the boundary" rule of interior-point methods; it is written here rather than taken
/// from LBFGSpp because LBFGSpp's line searches bound the step only by one constant (max_step) fixed
/// before the run, not per iteration and direction, and making the energy infinite beyond a fold would
/// break its interpolating line searches (More-Thuente, bracketing).
#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <vector>

#include "core/flatten/energy/flip_free_minimiser_result.h"
#include "core/flatten/progress.h"
#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct FlipFreeLbfgsOptions {
  int max_iterations = 10000;
  static constexpr size_t kWindow = 10;
  /// Converged when the last kWindow iterations lowered E by at most tolerance * E together (a window,
  /// as LBFGSpp's `past`, because one short step, cut by the flip bound, says little), or
  /// E <= energy_floor.
  double tolerance = 1e-9;
  double energy_floor = 0;     ///< absolute: E at or below it is converged (roundoff of an exact solution)
  int memory = 10;             ///< pairs (s, y) kept
  double step_fraction = 0.9;  ///< share of the flip-free step a trial step may take, in (0, 1)
  /// Progress and cancellation (optional): checked before each iteration, fraction n / max_iterations.
  Progress* progress = nullptr;
};

/// E(U) with its gradient written to the second argument (#V x 2).
using EnergyWithGradient = std::function<double(const MatrixX2d& U, MatrixX2d& grad)>;

/// Minimises `energy` from `U0` (#V x 2) keeping every triangle of `F` (rows index U0) positively
/// oriented. Rows of U0 that no triangle uses and whose gradient is zero do not move. Throws
/// InvalidInput naming the first triangle when U0 has a triangle of signed area <= 0, or for options
/// out of range (max_iterations < 0, tolerance < 0, memory < 1, step_fraction outside (0, 1)).
/// Stops as FlipFreeMinimiserResult says (Tolerance, Floor, Stationary or MaxIterations; factorizations 0).
FlipFreeMinimiserResult minimise_flip_free(const EnergyWithGradient& energy, const MatrixX3i& F, MatrixX2d U0,
                                           const FlipFreeLbfgsOptions& opts = {});

}  // namespace unfurl
