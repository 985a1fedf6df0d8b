#include "core/flatten/energy/sparse_psd_solver.h"

#include <Eigen/SparseCholesky>

#include "core/flatten/energy/factor_threads.h"

#ifdef UNFURL_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace unfurl {

struct SparsePsdSolver::Factor {
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower> simplicial;
#ifdef UNFURL_HAVE_CHOLMOD
  Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower> super;
#endif
  bool use_super = false;
  bool analyzed = false;
  bool factored = false;
};

SparsePsdSolver::SparsePsdSolver(Eigen::Index supernodal_from)
    : factor_(std::make_unique<Factor>()), supernodal_from_(supernodal_from) {}
SparsePsdSolver::~SparsePsdSolver() = default;
SparsePsdSolver::SparsePsdSolver(SparsePsdSolver&&) noexcept = default;
SparsePsdSolver& SparsePsdSolver::operator=(SparsePsdSolver&&) noexcept = default;

void SparsePsdSolver::analyze(const Eigen::SparseMatrix<double>& H) {
  Factor& f = *factor_;
  f.factored = false;
#ifdef UNFURL_HAVE_CHOLMOD
  f.use_super = H.rows() >= supernodal_from_;
  if (f.use_super) {
    f.super.cholmod().print = 0;  // failures are reported through factorize()'s value
    f.super.analyzePattern(H);
    f.analyzed = f.super.info() == Eigen::Success;
    return;
  }
#endif
  f.simplicial.analyzePattern(H);
  f.analyzed = f.simplicial.info() == Eigen::Success;
}

bool SparsePsdSolver::factorize(const Eigen::SparseMatrix<double>& H, double shift) {
  Factor& f = *factor_;
  f.factored = false;
  if (!f.analyzed) return false;
#ifdef UNFURL_HAVE_CHOLMOD
  if (f.use_super) {
    f.super.setShift(shift);
    limit_factor_threads();
    f.super.factorize(H);
    f.factored = f.super.info() == Eigen::Success;
    return f.factored;
  }
#endif
  f.simplicial.setShift(shift);
  f.simplicial.factorize(H);
  f.factored = f.simplicial.info() == Eigen::Success;
  return f.factored;
}

bool SparsePsdSolver::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  const Factor& f = *factor_;
  if (!f.factored) return false;
#ifdef UNFURL_HAVE_CHOLMOD
  if (f.use_super) {
    x = f.super.solve(b);
    return f.super.info() == Eigen::Success && x.allFinite();
  }
#endif
  x = f.simplicial.solve(b);
  return f.simplicial.info() == Eigen::Success && x.allFinite();
}

bool SparsePsdSolver::supernodal() const { return factor_->use_super; }

double mean_diagonal(const Eigen::SparseMatrix<double>& H) {
  if (H.rows() == 0) return 0;
  return H.diagonal().sum() / static_cast<double>(H.rows());
}

}  // namespace unfurl
