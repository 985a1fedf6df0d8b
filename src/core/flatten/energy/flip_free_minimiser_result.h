#pragma once
/// What a flip-free minimiser over flat coordinates returns: the flip-free L-BFGS of
/// flip_free_lbfgs.h and the damped Newton of flip_free_newton.h.
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

struct FlipFreeMinimiserResult {
  /// Why the run stopped: Tolerance (the minimiser's own rule met), Floor (E at or below the
  /// energy floor), Stationary (L-BFGS: no decrease along the steepest descent at any step down to
  /// 2^-60 of the first trial, stationary to rounding), Stalled (Newton: no decrease even with the
  /// heaviest damping, or a step the flip-free bound shrank to rounding size: pressed against a
  /// fold), MaxIterations (the limit).
  enum class Stop { Tolerance, Floor, Stationary, Stalled, MaxIterations };
  MatrixX2d U;                 ///< the last iterate (every triangle of F positive)
  std::vector<double> energy;  ///< E of the start and of every iterate
  int iterations = 0;
  int factorizations = 0;  ///< numeric factorisations (Newton: more than iterations where mu had to grow; L-BFGS: 0)
  int capped_steps = 0;    ///< iterations whose first trial step was cut by the flip-free bound
  Stop stop = Stop::MaxIterations;
  /// Tolerance, floor or stationary; Stalled and MaxIterations are not converged.
  bool converged() const { return stop == Stop::Tolerance || stop == Stop::Floor || stop == Stop::Stationary; }
};

}  // namespace unfurl
