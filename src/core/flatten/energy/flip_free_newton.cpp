#include "core/flatten/energy/flip_free_newton.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/flatten/energy/flip_free_step.h"
#include "core/flatten/energy/sparse_psd_solver.h"

namespace unfurl {

namespace {

const char* const kWhere = "newton";
constexpr double kLambdaMin = 1e-12, kLambdaMax = 1e8;
constexpr double kFoldUp = 10, kFoldDown = 10, kFoldMax = 1e6, kFoldMin = 1e-8;  // relative to the first nu

// Every triangle positive: the bound keeps them so in exact arithmetic, this in floating point.
bool all_positive(const MatrixX3i& F, const MatrixX2d& U) {
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U.row(F(t, 1)) - U.row(F(t, 0)), b = U.row(F(t, 2)) - U.row(F(t, 0));
    if (!(a.x() * b.y() - a.y() * b.x() > 0)) return false;
  }
  return true;
}

// The positions in H (compressed, lower triangle read) of the 21 lower entries (row >= column) of
// every triangle's 6 unknowns 2v + c; InvalidInput when H lacks one.
std::vector<int> triangle_slots(const Eigen::SparseMatrix<double>& H, const MatrixX3i& F) {
  std::vector<int> slots(static_cast<size_t>(F.rows()) * 21);
  const int* outer = H.outerIndexPtr();
  const int* inner = H.innerIndexPtr();
  size_t k = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    int unknown[6];
    for (int j = 0; j < 6; ++j) unknown[j] = 2 * F(t, j / 2) + j % 2;
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c <= r; ++c) {
        const int row = std::max(unknown[r], unknown[c]), col = std::min(unknown[r], unknown[c]);
        const int* at = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
        if (at == inner + outer[col + 1] || *at != row)
          throw InvalidInput(error_message(kWhere, "the Hessian's pattern lacks the unknowns of triangle " +
                                                       std::to_string(t) + " (needed by the fold damping)"));
        slots[k++] = static_cast<int>(at - inner);
      }
  }
  return slots;
}

// Adds nu sum_t w_t grad D_t grad D_t^T / D_t^2 (D_t > 0 the doubled signed area) into H's values.
void add_fold_damping(Eigen::SparseMatrix<double>& H, const std::vector<int>& slots, const MatrixX3i& F,
                      const MatrixX2d& U, const Eigen::VectorXd& w, double nu) {
  double* h = H.valuePtr();
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const int i = F(t, 0), j = F(t, 1), k = F(t, 2);
    const double ax = U(j, 0) - U(i, 0), ay = U(j, 1) - U(i, 1), bx = U(k, 0) - U(i, 0), by = U(k, 1) - U(i, 1);
    const double D = ax * by - ay * bx;
    if (!(D > 0) || w[t] == 0) continue;
    const double c = nu * w[t] / (D * D);
    const double g[6] = {-by + ay, bx - ax, by, -bx, -ay, ax};  // grad D in (i, j, k)
    const int* s = &slots[static_cast<size_t>(t) * 21];
    for (int r = 0; r < 6; ++r)
      for (int q = 0; q <= r; ++q) h[*s++] += c * g[r] * g[q];
  }
}

}  // namespace

FlipFreeMinimiserResult minimise_flip_free_newton(const EnergyWithHessian& energy, const MatrixX3i& F, MatrixX2d U0,
                                                  const FlipFreeNewtonOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message(kWhere, "max_iterations must be >= 0"));
  if (!(opts.tolerance >= 0)) throw InvalidInput(error_message(kWhere, "tolerance must be >= 0"));
  if (!(opts.step_fraction > 0 && opts.step_fraction < 1))
    throw InvalidInput(error_message(kWhere, "step_fraction must be in (0, 1)"));
  if (!(opts.lambda > 0)) throw InvalidInput(error_message(kWhere, "lambda must be > 0"));
  const bool fold = opts.fold_weight.size() > 0;
  if (fold && opts.fold_weight.size() != F.rows())
    throw InvalidInput(error_message(kWhere, "fold_weight has " + std::to_string(opts.fold_weight.size()) +
                                                 " entries for " + std::to_string(F.rows()) + " triangles"));
  if (fold && !(opts.fold_weight.array() >= 0).all())
    throw InvalidInput(error_message(kWhere, "fold_weight must be >= 0"));
  if (!(opts.fold_damping >= 0)) throw InvalidInput(error_message(kWhere, "fold_damping must be >= 0"));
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
  H.makeCompressed();
  const std::vector<int> slots = fold ? triangle_slots(H, F) : std::vector<int>{};
  double nu = fold ? opts.fold_damping : 0;
  const double nu_max = kFoldMax * opts.fold_damping, nu_min = kFoldMin * opts.fold_damping;
  double scale = std::max(mean_diagonal(H), 1e-300);
  if (nu > 0) add_fold_damping(H, slots, F, U, opts.fold_weight, nu);
  SparsePsdSolver solver;
  solver.analyze(H);
  Eigen::VectorXd g(n), p(n);
  double lambda = opts.lambda;
  for (int it = 0; it < opts.max_iterations; ++it) {
    check_cancel(opts.progress, kWhere);
    if (opts.progress) opts.progress->fraction = static_cast<double>(it) / std::max(1, opts.max_iterations);
    g = Eigen::Map<const Eigen::VectorXd>(G.data(), n);  // row-major: unknown 2v + c
    bool accepted = false, stop = false;
    while (!accepted && !stop) {
      bool solved = false;
      for (; lambda <= kLambdaMax && !solved; lambda = solved ? lambda : lambda * 100) {
        ++res.factorizations;
        solved = solver.factorize(H, lambda * scale) && solver.solve(-g, p);
      }
      if (!solved) throw SolverError(error_message(kWhere, "the damped Newton system could not be factored"));
      const double slope = g.dot(p);
      if (nu > 0 && !(-0.5 * slope > opts.tolerance * E)) {
        // The damping shortens the step: the stopping rules are judged on the undamped model.
        add_fold_damping(H, slots, F, U, opts.fold_weight, -nu);
        nu = 0;
        continue;
      }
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
      const bool capped = t < 1.0;
      if (capped) ++res.capped_steps;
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
        // The fold damping's schedule: stiffer after a step the flip-free bound cut, softer after one
        // it did not.
        if (fold && capped)
          nu = std::min(nu_max, std::max(nu, nu_min) * kFoldUp);
        else if (fold)
          nu = nu / kFoldDown < nu_min ? 0 : nu / kFoldDown;
        E = energy(U, &G, &H);
        if (H.nonZeros() > 0) H.makeCompressed();
        scale = std::max(mean_diagonal(H), 1e-300);
        if (nu > 0) add_fold_damping(H, slots, F, U, opts.fold_weight, nu);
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
