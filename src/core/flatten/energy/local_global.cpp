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

double local_global_energy(const LocalGlobalTerms& terms, const MatrixX2d& U, std::vector<Eigen::Matrix2d>* R) {
  double E = 0;
  const int ng = terms.num_groups();
  if (R) R->resize(static_cast<size_t>(std::max(ng, 0)));
  for (int g = 0; g < ng; ++g) {
    const int t0 = terms.group_start[static_cast<size_t>(g)], t1 = terms.group_start[static_cast<size_t>(g) + 1];
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (int t = t0; t < t1; ++t) {
      const size_t k = static_cast<size_t>(t);
      S += terms.w[k] * (U.row(terms.a[k]) - U.row(terms.b[k])).transpose() * terms.e[k].transpose();
    }
    // argmax_R tr(R^T S) over SO(2): R = rot(theta), theta = atan2(S10 - S01, S00 + S11).
    const double p = S(0, 0) + S(1, 1), q = S(1, 0) - S(0, 1);
    const double r = std::hypot(p, q);
    Eigen::Matrix2d Rg = Eigen::Matrix2d::Identity();
    if (r > 0) Rg << p / r, -q / r, q / r, p / r;
    if (R) (*R)[static_cast<size_t>(g)] = Rg;
    for (int t = t0; t < t1; ++t) {
      const size_t k = static_cast<size_t>(t);
      E += terms.w[k] * ((U.row(terms.a[k]) - U.row(terms.b[k])).transpose() - Rg * terms.e[k]).squaredNorm();
    }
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
  // Term |u_a - u_b - R e|^2 adds w to (a,a), (b,b) and -w to (a,b), (b,a).
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(static_cast<size_t>(terms_.num_terms()) * 4);
  for (int t = 0; t < terms_.num_terms(); ++t) {
    const size_t k = static_cast<size_t>(t);
    const int ia = var_[static_cast<size_t>(terms_.a[k])], ib = var_[static_cast<size_t>(terms_.b[k])];
    const double w = terms_.w[k];
    if (ia >= 0) trip.emplace_back(ia, ia, w);
    if (ib >= 0) trip.emplace_back(ib, ib, w);
    if (ia >= 0 && ib >= 0) {
      trip.emplace_back(ia, ib, -w);
      trip.emplace_back(ib, ia, -w);
    }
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
#ifdef UNFURL_HAVE_CHOLMOD
  factor_->ldlt.setMode(n_free_ >= Factor::kSupernodalFrom ? Eigen::CholmodSupernodalLLt : Eigen::CholmodLDLt);
  factor_->ldlt.cholmod().print = 0;  // failures are reported through factored()
#endif
  factor_->ldlt.compute(L);
  factored_ = factor_->ldlt.info() == Eigen::Success;
}

bool LocalGlobalSolver::global_step(const MatrixX2d& U, const std::vector<Eigen::Matrix2d>& R,
                                    Eigen::MatrixXd& rhs, Eigen::MatrixXd& X) const {
  // The gradient of E in the free points set to zero with the R_g fixed; fixed points on the right.
  rhs.setZero(n_free_, 2);
  for (int g = 0; g < terms_.num_groups(); ++g)
    for (int t = terms_.group_start[static_cast<size_t>(g)]; t < terms_.group_start[static_cast<size_t>(g) + 1]; ++t) {
      const size_t k = static_cast<size_t>(t);
      const int a = terms_.a[k], b = terms_.b[k];
      const double w = terms_.w[k];
      const Eigen::Vector2d re = w * (R[static_cast<size_t>(g)] * terms_.e[k]);
      const int ia = var_[static_cast<size_t>(a)], ib = var_[static_cast<size_t>(b)];
      if (ia >= 0) {
        rhs.row(ia) += re.transpose();
        if (ib < 0) rhs.row(ia) += w * U.row(b);
      }
      if (ib >= 0) {
        rhs.row(ib) -= re.transpose();
        if (ia < 0) rhs.row(ib) += w * U.row(a);
      }
    }
  X = factor_->ldlt.solve(rhs);
  return factor_->ldlt.info() == Eigen::Success;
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
  std::vector<Eigen::Matrix2d> R, R_try;
  double E = local_global_energy(terms_, res.U, &R);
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
  auto energy_of = [&](const Eigen::MatrixXd& X, MatrixX2d& Uout, std::vector<Eigen::Matrix2d>& Rout) {
    scatter(X, Uout);
    return local_global_energy(terms_, Uout, &Rout);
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
    double E_try = energy_of(X_try, U_try, R_try);
    const double E_prev = E;
    auto take_plain = [&]() {
      X_try = G;
      E_try = energy_of(X_try, U_try, R_try);
      hist = 0;  // restart the history from the current pair
      next_col = 0;
      accelerated = false;
    };
    if (accelerated && !(E_try < E_prev)) take_plain();  // the mix did not lower E: the plain step
    bool small = E_prev - E_try <= opts.energy_tolerance * E_try;
    if (small && accelerated) {
      // The stopping rule is the plain step's: test it, and keep whichever is lower.
      const Eigen::MatrixXd X_acc = X_try;
      const MatrixX2d U_acc = U_try;
      const std::vector<Eigen::Matrix2d> R_acc = R_try;
      const double E_acc = E_try;
      take_plain();
      small = E_prev - E_try <= opts.energy_tolerance * E_try;
      if (E_acc < E_try) {
        X_try = X_acc;
        U_try = U_acc;
        R_try = R_acc;
        E_try = E_acc;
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
    if (E <= opts.energy_floor || small) return res;
    if (it == opts.max_iterations) {
      res.stop = LocalGlobalResult::Stop::MaxIterations;
      return res;
    }
  }
}

}  // namespace unfurl
