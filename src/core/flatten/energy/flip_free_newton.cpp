#include "core/flatten/energy/flip_free_newton.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "core/flatten/energy/flip_free_step.h"
#include "core/flatten/energy/sparse_psd_solver.h"

namespace unfurl {

namespace {

const char* const kWhere = "newton";
constexpr double kLambdaMin = 1e-12, kLambdaMax = 1e8;

// Every triangle positive: the bound keeps them so in exact arithmetic, this in floating point.
bool all_positive(const MatrixX3i& F, const MatrixX2d& U) {
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U.row(F(t, 1)) - U.row(F(t, 0)), b = U.row(F(t, 2)) - U.row(F(t, 0));
    if (!(a.x() * b.y() - a.y() * b.x() > 0)) return false;
  }
  return true;
}

}  // namespace

FlipFreeMinimiserResult minimise_flip_free_newton(const EnergyWithHessian& energy, const MatrixX3i& F, MatrixX2d U0,
                                                  const FlipFreeNewtonOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message(kWhere, "max_iterations must be >= 0"));
  if (!(opts.tolerance >= 0)) throw InvalidInput(error_message(kWhere, "tolerance must be >= 0"));
  if (!(opts.step_fraction > 0 && opts.step_fraction < 1))
    throw InvalidInput(error_message(kWhere, "step_fraction must be in (0, 1)"));
  if (!(opts.lambda > 0)) throw InvalidInput(error_message(kWhere, "lambda must be > 0"));
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U0.row(F(t, 1)) - U0.row(F(t, 0)), b = U0.row(F(t, 2)) - U0.row(F(t, 0));
    if (!(a.x() * b.y() - a.y() * b.x() > 0))
      throw InvalidInput(
          error_message(kWhere, "the start has a flipped or degenerate triangle (face row " + std::to_string(t) + ")"));
  }
  FlipFreeMinimiserResult res;
  MatrixX2d U = std::move(U0), G, P(U.rows(), 2), Utrial;
  Eigen::SparseMatrix<double> H;
  double E = energy(U, &G, &H);
  res.energy.push_back(E);
  if (E <= opts.energy_floor) {
    res.stop = FlipFreeMinimiserResult::Stop::Floor;
    res.U = std::move(U);
    return res;
  }
  const Eigen::Index n = U.size();
  SparsePsdSolver solver;
  solver.analyze(H);
  Eigen::VectorXd g(n), p(n);
  double lambda = opts.lambda;
  for (int it = 0; it < opts.max_iterations; ++it) {
    check_cancel(opts.progress, kWhere);
    if (opts.progress) opts.progress->fraction = static_cast<double>(it) / std::max(1, opts.max_iterations);
    g = Eigen::Map<const Eigen::VectorXd>(G.data(), n);  // row-major: unknown 2v + c
    const double scale = std::max(mean_diagonal(H), 1e-300);
    bool accepted = false, stop = false;
    while (!accepted && !stop) {
      bool solved = false;
      for (; lambda <= kLambdaMax && !solved; lambda = solved ? lambda : lambda * 100) {
        ++res.factorizations;
        solved = solver.factorize(H, lambda * scale) && solver.solve(-g, p);
      }
      if (!solved) throw SolverError(error_message(kWhere, "the damped Newton system could not be factored"));
      const double slope = g.dot(p);
      if (!(slope < 0)) {  // no descent left in floating point
        res.stop = -slope <= 2 * opts.tolerance * E ? FlipFreeMinimiserResult::Stop::Tolerance
                                                    : FlipFreeMinimiserResult::Stop::Stalled;
        stop = true;
        break;
      }
      if (-0.5 * slope <= opts.tolerance * E) {
        res.stop = FlipFreeMinimiserResult::Stop::Tolerance;
        stop = true;
        break;
      }
      Eigen::Map<Eigen::VectorXd>(P.data(), n) = p;
      const double cap = opts.step_fraction * max_flip_free_step(F, U, P);
      if (!(cap * P.cwiseAbs().maxCoeff() > 1e-14 * U.cwiseAbs().maxCoeff())) {  // pressed against a fold
        res.stop = FlipFreeMinimiserResult::Stop::Stalled;
        stop = true;
        break;
      }
      double t = std::min(1.0, cap);
      if (t < 1.0) ++res.capped_steps;
      int halvings = 0;
      double Et = E;
      for (; halvings < 40; ++halvings, t *= 0.5) {
        Utrial = U + t * P;
        Et = energy(Utrial, nullptr, nullptr);
        if (std::isfinite(Et) && Et <= E + 1e-4 * t * slope && all_positive(F, Utrial)) {
          accepted = true;
          break;
        }
      }
      // A full step accepted with room left below the bound: the model (positive semi-definite,
      // so stiffer than E where E's own curvature is negative) may have stopped short; longer steps
      // are tried while E falls.
      for (int k = 0; k < 8 && accepted && halvings == 0 && t >= 1 && 2 * t < cap; ++k) {
        MatrixX2d Ulong = U + 2 * t * P;
        const double El = energy(Ulong, nullptr, nullptr);
        if (!(El < Et) || !all_positive(F, Ulong)) break;
        t *= 2;
        Et = El;
        Utrial = std::move(Ulong);
      }
      if (accepted) {
        // A full (or flip-capped) step taken at once: the model is good, damp less; a long
        // backtracking: damp more.
        if (halvings == 0)
          lambda = std::max(kLambdaMin, lambda / 10);
        else if (halvings > 2)
          lambda = std::min(kLambdaMax, lambda * 10);
      } else if (lambda * 100 <= kLambdaMax) {
        lambda *= 100;  // the model was wrong far out: a shorter, steeper step
      } else {
        res.stop = FlipFreeMinimiserResult::Stop::Stalled;
        stop = true;
      }
      if (accepted) {
        std::swap(U, Utrial);
        E = energy(U, &G, &H);
        res.energy.push_back(E);
        res.iterations = it + 1;
        if (E <= opts.energy_floor) {
          res.stop = FlipFreeMinimiserResult::Stop::Floor;
          stop = true;
        }
      }
    }
    if (stop) break;
  }
  res.U = std::move(U);
  return res;
}

}  // namespace unfurl
