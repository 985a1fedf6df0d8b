#include "core/flatten/energy/local_global.h"

#include <Eigen/QR>
#include <Eigen/Sparse>
#include <algorithm>
#include <cmath>
#include <utility>

#ifdef UNFURL_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#else
#include <Eigen/SparseCholesky>
#endif

#include "core/error.h"
#include "core/flatten/energy/factor_threads.h"
#include "core/mesh/disjoint_sets.h"

namespace unfurl {

struct LocalGlobalSolver::Factor {
#ifdef UNFURL_HAVE_CHOLMOD
  // Simplicial LDL^T up to kSupernodalFrom free points, supernodal LL^T above (measured on the
  // cotangent Laplacian of open hemisphere grids, one core: the same factor time at 50k points and
  // solves twice as fast simplicial; at 500k points supernodal factors 4 times faster, 3.8 s
  // against 16 s).
  static constexpr int kSupernodalFrom = 200000;
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
#else
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>, Eigen::Lower> ldlt;
#endif
};

LocalGlobalSolver::~LocalGlobalSolver() = default;
LocalGlobalSolver::LocalGlobalSolver(LocalGlobalSolver&&) noexcept = default;
LocalGlobalSolver& LocalGlobalSolver::operator=(LocalGlobalSolver&&) noexcept = default;

namespace {

// The local step over raw arrays: per group the rotation nearest its cross-covariance
// S = sum_t w_t (u_a - u_b) e_t^T, argmax_R tr(R^T S) over SO(2): R = rot(theta) with
// theta = atan2(S10 - S01, S00 + S11), stored as (cos, sin); returns E with those rotations.
double local_step(const LocalGlobalTerms& terms, const MatrixX2d& U, Eigen::Vector2d* R) {
  const int ng = terms.num_groups();
  const int* gs = terms.group_start.data();
  const int *ta = terms.a.data(), *tb = terms.b.data();
  const double* tw = terms.w.data();
  const Eigen::Vector2d* te = terms.e.data();
  const double* u = U.data();  // row-major: point p at u[2p], u[2p + 1]
  double E = 0;
  for (int g = 0; g < ng; ++g) {
    const int t0 = gs[g], t1 = gs[g + 1];
    double s00 = 0, s01 = 0, s10 = 0, s11 = 0;
    for (int t = t0; t < t1; ++t) {
      const double dx = u[2 * ta[t]] - u[2 * tb[t]], dy = u[2 * ta[t] + 1] - u[2 * tb[t] + 1];
      const double wx = tw[t] * te[t].x(), wy = tw[t] * te[t].y();
      s00 += dx * wx;
      s01 += dx * wy;
      s10 += dy * wx;
      s11 += dy * wy;
    }
    const double p = s00 + s11, q = s10 - s01;
    const double r = std::sqrt(p * p + q * q);
    double c = 1, sn = 0;
    if (r > 0) {
      c = p / r;
      sn = q / r;
    }
    R[g] = {c, sn};
    for (int t = t0; t < t1; ++t) {
      const double ex = c * te[t].x() - sn * te[t].y(), ey = sn * te[t].x() + c * te[t].y();
      const double dx = u[2 * ta[t]] - u[2 * tb[t]] - ex, dy = u[2 * ta[t] + 1] - u[2 * tb[t] + 1] - ey;
      E += tw[t] * (dx * dx + dy * dy);
    }
  }
  return E;
}

}  // namespace

double local_global_energy(const LocalGlobalTerms& terms, const MatrixX2d& U, std::vector<Eigen::Matrix2d>* R) {
  std::vector<Eigen::Vector2d> cs(static_cast<size_t>(std::max(terms.num_groups(), 0)));
  const double E = local_step(terms, U, cs.data());
  if (R) {
    R->resize(cs.size());
    for (size_t g = 0; g < cs.size(); ++g) (*R)[g] << cs[g].x(), -cs[g].y(), cs[g].y(), cs[g].x();
  }
  return E;
}

LocalGlobalSolver::LocalGlobalSolver(LocalGlobalTerms terms, int num_points, const std::vector<bool>& free)
    : terms_(std::move(terms)),
      num_points_(num_points),
      var_(static_cast<size_t>(num_points), -1),
      factor_(std::make_unique<Factor>()) {
  for (int p = 0; p < num_points; ++p)
    if (free[static_cast<size_t>(p)]) var_[static_cast<size_t>(p)] = n_free_++;
  var_a_.resize(terms_.a.size());
  var_b_.resize(terms_.b.size());
  for (size_t t = 0; t < terms_.a.size(); ++t) {
    var_a_[t] = var_[static_cast<size_t>(terms_.a[t])];
    var_b_[t] = var_[static_cast<size_t>(terms_.b[t])];
  }
  // Term |u_a - u_b - R e|^2 adds w to (a,a), (b,b) and -w to (a,b), (b,a); only the lower
  // triangle is stored (all the factorisations read).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(terms_.num_terms()) * 3);
  for (size_t k = 0; k < var_a_.size(); ++k) {
    const int ia = var_a_[k], ib = var_b_[k];
    const double w = terms_.w[k];
    if (ia >= 0 && ia == ib) continue;  // a term of a point with itself adds w + w - w - w = 0
    if (ia >= 0) trip.emplace_back(ia, ia, w);
    if (ib >= 0) trip.emplace_back(ib, ib, w);
    if (ia >= 0 && ib >= 0) trip.emplace_back(std::max(ia, ib), std::min(ia, ib), -w);
  }
  if (n_free_ == 0) {
    factored_ = true;
    return;
  }
  // Structural check first (a rounding-level pivot can hide a singular L from the factorisation):
  // every part of the term graph with a free point must reach a fixed point.
  DisjointSets parts(num_points + 1);  // num_points: every fixed point
  for (int t = 0; t < terms_.num_terms(); ++t) {
    const int a = terms_.a[static_cast<size_t>(t)], b = terms_.b[static_cast<size_t>(t)];
    parts.unite(var_[static_cast<size_t>(a)] < 0 ? num_points : a, var_[static_cast<size_t>(b)] < 0 ? num_points : b);
  }
  for (int p = 0; p < num_points; ++p)
    if (var_[static_cast<size_t>(p)] >= 0 && parts.find(p) != parts.find(num_points)) return;
  Eigen::SparseMatrix<double> L(n_free_, n_free_);
  L.setFromTriplets(trip.begin(), trip.end());
  std::vector<Eigen::Triplet<double>>().swap(trip);  // freed before the factor is made (peak memory)
#ifdef UNFURL_HAVE_CHOLMOD
  factor_->ldlt.setMode(n_free_ >= Factor::kSupernodalFrom ? Eigen::CholmodSupernodalLLt : Eigen::CholmodLDLt);
  factor_->ldlt.cholmod().print = 0;  // failures are reported through factored()
  limit_factor_threads();
#endif
  factor_->ldlt.compute(L);
  factored_ = factor_->ldlt.info() == Eigen::Success;
}

void LocalGlobalSolver::set_targets(std::vector<Eigen::Vector2d> e) {
  if (e.size() != terms_.e.size())
    throw InvalidInput(error_message("local/global solver", std::to_string(e.size()) + " targets for " +
                                                                std::to_string(terms_.e.size()) + " terms"));
  for (const Eigen::Vector2d& x : e)
    if (!x.allFinite()) throw InvalidInput(error_message("local/global solver", "a target edge is not finite"));
  terms_.e = std::move(e);
}

bool LocalGlobalSolver::global_step(const MatrixX2d& U, const std::vector<Eigen::Vector2d>& R, Eigen::MatrixXd& rhs,
                                    Eigen::MatrixXd& X) const {
  // The gradient of E in the free points set to zero with the R_g fixed; fixed points on the right.
  rhs.setZero(n_free_, 2);
  double* r0 = rhs.col(0).data();
  double* r1 = rhs.col(1).data();
  const int *ta = terms_.a.data(), *tb = terms_.b.data(), *gs = terms_.group_start.data();
  const int *va = var_a_.data(), *vb = var_b_.data();
  const double* tw = terms_.w.data();
  const Eigen::Vector2d* te = terms_.e.data();
  const double* u = U.data();
  for (int g = 0; g < terms_.num_groups(); ++g) {
    const double c = R[static_cast<size_t>(g)].x(), sn = R[static_cast<size_t>(g)].y();
    for (int t = gs[g]; t < gs[g + 1]; ++t) {
      const double w = tw[t];
      const double rx = w * (c * te[t].x() - sn * te[t].y()), ry = w * (sn * te[t].x() + c * te[t].y());
      const int ia = va[t], ib = vb[t];
      if (ia >= 0) {
        r0[ia] += rx;
        r1[ia] += ry;
        if (ib < 0) {
          r0[ia] += w * u[2 * tb[t]];
          r1[ia] += w * u[2 * tb[t] + 1];
        }
      }
      if (ib >= 0) {
        r0[ib] -= rx;
        r1[ib] -= ry;
        if (ia < 0) {
          r0[ib] += w * u[2 * ta[t]];
          r1[ib] += w * u[2 * ta[t] + 1];
        }
      }
    }
  }
  X = factor_->ldlt.solve(rhs);
  return factor_->ldlt.info() == Eigen::Success;
}

bool LocalGlobalSolver::solve_laplacian(const MatrixX2d& b, MatrixX2d& U) const {
  if (!factored_ || b.rows() != num_points_ || U.rows() != num_points_) return false;
  if (n_free_ == 0) return true;
  Eigen::MatrixXd rhs(n_free_, 2);
  for (int p = 0; p < num_points_; ++p)
    if (const int c = var_[static_cast<size_t>(p)]; c >= 0) rhs.row(c) = b.row(p);
  const Eigen::MatrixXd X = factor_->ldlt.solve(rhs);
  if (factor_->ldlt.info() != Eigen::Success || !X.allFinite()) return false;
  scatter(X, U);
  return true;
}

void LocalGlobalSolver::scatter(const Eigen::MatrixXd& X, MatrixX2d& U) const {
  for (int p = 0; p < num_points_; ++p) {
    const int c = var_[static_cast<size_t>(p)];
    if (c >= 0) U.row(p) = X.row(c);
  }
}

LocalGlobalResult LocalGlobalSolver::solve(const MatrixX2d& U0, const LocalGlobalOptions& opts) const {
  LocalGlobalResult res;
  res.U = U0;
  std::vector<Eigen::Vector2d> R(static_cast<size_t>(terms_.num_groups())), R_try(R.size());
  double E = local_step(terms_, res.U, R.data());
  res.energy.push_back(E);
  if (opts.max_iterations == 0 || E <= opts.energy_floor || n_free_ == 0) return res;
  if (!factored_) {
    res.stop = LocalGlobalResult::Stop::SolveFailed;
    return res;
  }
  const Eigen::Index nx = 2 * static_cast<Eigen::Index>(n_free_);
  const int window = std::max(0, opts.anderson_window);
  Eigen::MatrixXd rhs, G(n_free_, 2), Xk(n_free_, 2);
  for (int p = 0; p < num_points_; ++p)
    if (const int c = var_[static_cast<size_t>(p)]; c >= 0) Xk.row(c) = U0.row(p);
  // Anderson history: columns are differences of successive f = G(X) - X and of successive G(X).
  Eigen::MatrixXd dF(nx, window), dG(nx, window);
  int hist = 0, next_col = 0;
  Eigen::VectorXd f_prev, g_prev;
  MatrixX2d U = res.U, U_try = res.U;
  auto as_vector = [](const Eigen::MatrixXd& M) { return Eigen::Map<const Eigen::VectorXd>(M.data(), M.size()); };
  // E of the free values X (fixed rows of U as given), with the best rotations in Rout.
  auto energy_of = [&](const Eigen::MatrixXd& X, MatrixX2d& Uout, std::vector<Eigen::Vector2d>& Rout) {
    scatter(X, Uout);
    return local_step(terms_, Uout, Rout.data());
  };
  for (int it = 1;; ++it) {
    if (opts.before_iterate) opts.before_iterate(it);
    // The plain local/global step from X_k.
    if (!global_step(U, R, rhs, G) || !G.allFinite()) {
      res.stop = LocalGlobalResult::Stop::SolveFailed;
      return res;
    }
    const Eigen::VectorXd g = as_vector(G), f = g - as_vector(Xk);
    if (window > 0 && f_prev.size() == nx) {
      dF.col(next_col) = f - f_prev;
      dG.col(next_col) = g - g_prev;
      next_col = (next_col + 1) % window;
      hist = std::min(hist + 1, window);
    }
    f_prev = f;
    g_prev = g;
    // Candidate: the Anderson mix when there is history, else the plain step.
    Eigen::MatrixXd X_try = G;
    bool accelerated = false;
    if (hist > 0) {
      const Eigen::VectorXd theta = dF.leftCols(hist).colPivHouseholderQr().solve(f);
      if (theta.allFinite()) {
        const Eigen::VectorXd x = g - dG.leftCols(hist) * theta;
        X_try = Eigen::Map<const Eigen::MatrixXd>(x.data(), n_free_, 2);
        accelerated = true;
      }
    }
    bool shortened = false;
    // E of the candidate X, shortened first to what opts.step_bound admits from U.
    auto bounded_energy = [&](Eigen::MatrixXd& X) {
      double e = energy_of(X, U_try, R_try);
      shortened = false;
      if (!opts.step_bound) return e;
      const double t = opts.step_bound(U, U_try);
      if (t >= 1) return e;
      X = Xk + std::max(0.0, t) * (X - Xk);
      shortened = true;
      return energy_of(X, U_try, R_try);
    };
    double E_try = bounded_energy(X_try);
    const double E_prev = E;
    auto take_plain = [&]() {
      X_try = G;
      E_try = bounded_energy(X_try);
      if (opts.restart_on_reject) {
        hist = 0;  // restart the history from the current pair
        next_col = 0;
      }
      accelerated = false;
    };
    // The mix did not lower E, or went where the bound would not let it: the plain step.
    if (accelerated && (!(E_try < E_prev) || shortened)) take_plain();
    bool small = E_prev - E_try <= opts.energy_tolerance * E_try;
    if (small && accelerated) {
      // The stopping rule is the plain step's: test it, and keep whichever is lower.
      const Eigen::MatrixXd X_acc = X_try;
      const MatrixX2d U_acc = U_try;
      const std::vector<Eigen::Vector2d> R_acc = R_try;
      const double E_acc = E_try;
      take_plain();
      small = E_prev - E_try <= opts.energy_tolerance * E_try;
      if (E_acc < E_try) {
        X_try = X_acc;
        U_try = U_acc;
        R_try = R_acc;
        E_try = E_acc;
        shortened = false;  // an accepted mix is a whole step
      }
    }
    res.energy.push_back(E_try);
    if (opts.on_iterate) opts.on_iterate(it, U_try, E_try);
    if (!std::isfinite(E_try)) {
      res.stop = LocalGlobalResult::Stop::NonFinite;
      return res;
    }
    Xk = X_try;
    U = U_try;
    std::swap(R, R_try);
    E = E_try;
    res.U = U;
    res.iterations = it;
    res.bounded_steps += shortened ? 1 : 0;
    res.last_bounded = shortened;
    if (E <= opts.energy_floor || small) return res;
    if (it == opts.max_iterations) {
      res.stop = LocalGlobalResult::Stop::MaxIterations;
      return res;
    }
  }
}

}  // namespace unfurl
