#include "core/flatten/energy/flip_free_lbfgs.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/flatten/energy/flip_free_step.h"

namespace unfurl {

namespace {

using Vec = Eigen::Map<Eigen::VectorXd>;

Vec flat(MatrixX2d& M) { return Vec(M.data(), M.size()); }

}  // namespace

constexpr size_t kWindow = FlipFreeLbfgsOptions::kWindow;

FlipFreeMinimiserResult minimise_flip_free(const EnergyWithGradient& energy, const MatrixX3i& F, MatrixX2d U0,
                                           const FlipFreeLbfgsOptions& opts) {
  const char* where = "lbfgs";
  if (opts.max_iterations < 0) throw InvalidInput(error_message(where, "max_iterations must be >= 0"));
  if (!(opts.tolerance >= 0)) throw InvalidInput(error_message(where, "tolerance must be >= 0"));
  if (opts.memory < 1) throw InvalidInput(error_message(where, "memory must be >= 1"));
  if (!(opts.step_fraction > 0 && opts.step_fraction < 1))
    throw InvalidInput(error_message(where, "step_fraction must be in (0, 1)"));
  for (Eigen::Index t = 0; t < F.rows(); ++t) {
    const Eigen::Vector2d a = U0.row(F(t, 1)) - U0.row(F(t, 0)), b = U0.row(F(t, 2)) - U0.row(F(t, 0));
    if (!(a.x() * b.y() - a.y() * b.x() > 0))
      throw InvalidInput(
          error_message(where, "the start has a flipped or degenerate triangle (face row " + std::to_string(t) + ")"));
  }

  FlipFreeMinimiserResult res;
  MatrixX2d U = std::move(U0), G, Utrial, Gtrial, D(U.rows(), 2);
  double E = energy(U, G);
  res.energy.push_back(E);
  // Length scale of the first (steepest descent) trial step: a tenth of the mean flat edge length.
  double h = 0;
  for (Eigen::Index t = 0; t < F.rows(); ++t) h += (U.row(F(t, 1)) - U.row(F(t, 0))).norm();
  h = F.rows() > 0 ? 0.1 * h / static_cast<double>(F.rows()) : 1;

  std::deque<Eigen::VectorXd> S, Y;
  std::deque<double> rho;
  const int n = static_cast<int>(U.size());
  Eigen::VectorXd q(n), alpha_k(opts.memory);
  auto stop_by_value = [&](const std::vector<double>& e) {
    const size_t n = e.size() - 1;
    if (e[n] <= opts.energy_floor) return FlipFreeMinimiserResult::Stop::Floor;
    if (n >= kWindow && e[n - kWindow] - e[n] <= opts.tolerance * e[n]) return FlipFreeMinimiserResult::Stop::Tolerance;
    return FlipFreeMinimiserResult::Stop::MaxIterations;  // not stopped
  };
  if (E <= opts.energy_floor) {
    res.stop = FlipFreeMinimiserResult::Stop::Floor;
    res.U = std::move(U);
    return res;
  }

  for (int it = 0; it < opts.max_iterations; ++it) {
    check_cancel(opts.progress, "lae");
    if (opts.progress) opts.progress->fraction = static_cast<double>(it) / std::max(1, opts.max_iterations);
    bool accepted = false;
    for (int attempt = 0; attempt < 2 && !accepted; ++attempt) {
      const bool steepest = S.empty();
      // Two-loop recursion: D = -H G, H0 = (s'y / y'y) I from the newest pair.
      q = -flat(G);
      if (!steepest) {
        for (int k = static_cast<int>(S.size()) - 1; k >= 0; --k) {
          alpha_k[k] = rho[static_cast<size_t>(k)] * S[static_cast<size_t>(k)].dot(q);
          q -= alpha_k[k] * Y[static_cast<size_t>(k)];
        }
        q *= S.back().dot(Y.back()) / Y.back().squaredNorm();
        for (size_t k = 0; k < S.size(); ++k) {
          const double beta = rho[k] * Y[k].dot(q);
          q += (alpha_k[static_cast<Eigen::Index>(k)] - beta) * S[k];
        }
      } else {
        double gmax = 0;
        for (Eigen::Index r = 0; r < G.rows(); ++r) gmax = std::max(gmax, G.row(r).norm());
        if (!(gmax > 0)) break;  // stationary
        q *= h / gmax;
      }
      double slope = flat(G).dot(q);
      if (!(slope < 0)) {  // not a descent direction: forget the pairs and go down the gradient
        S.clear(), Y.clear(), rho.clear();
        continue;
      }
      flat(D) = q;
      const double cap = opts.step_fraction * max_flip_free_step(F, U, D);
      double t = std::min(1.0, cap);
      if (t < 1.0) ++res.capped_steps;
      for (int halving = 0; halving < 60; ++halving, t *= 0.5) {
        Utrial = U + t * D;
        const double Et = energy(Utrial, Gtrial);
        if (std::isfinite(Et) && Et <= E + 1e-4 * t * slope) {
          accepted = true;
          // Curvature pair, kept only when s'y > 0 (the BFGS update stays positive definite).
          Eigen::VectorXd s = flat(Utrial) - flat(U), y = flat(Gtrial) - flat(G);
          const double sy = s.dot(y);
          if (sy > 1e-12 * std::sqrt(s.squaredNorm() * y.squaredNorm())) {
            S.push_back(std::move(s));
            Y.push_back(std::move(y));
            rho.push_back(1 / sy);
            if (static_cast<int>(S.size()) > opts.memory) S.pop_front(), Y.pop_front(), rho.pop_front();
          }
          std::swap(U, Utrial);
          std::swap(G, Gtrial);
          E = Et;
          res.energy.push_back(E);
          res.iterations = it + 1;
          res.stop = stop_by_value(res.energy);
          break;
        }
      }
      if (!accepted) S.clear(), Y.clear(), rho.clear();  // retry once down the gradient
      if (!accepted && steepest) break;
    }
    if (!accepted) {
      res.stop = FlipFreeMinimiserResult::Stop::Stationary;
      break;
    }
    if (res.stop != FlipFreeMinimiserResult::Stop::MaxIterations) break;
  }
  res.U = std::move(U);
  return res;
}

}  // namespace unfurl
