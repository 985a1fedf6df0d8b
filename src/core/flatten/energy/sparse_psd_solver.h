#pragma once
/// A sparse symmetric positive (semi-)definite system factored many times with one pattern: the
/// Newton and Gauss-Newton steps of the flip-free minimisers (flip_free_newton.h, mesh/flip_free.h).
/// The symbolic analysis (fill-reducing ordering, elimination tree) is made once by analyze(); each
/// factorize() redoes only the numbers, of H + shift I. CHOLMOD's supernodal LL^T (Chen, Davis, Hager
/// and Rajamanickam 2008) from kSupernodalFrom unknowns when the build has CHOLMOD
/// (UNFURL_HAVE_CHOLMOD), Eigen's SimplicialLLT below and otherwise: the same factor up to round-off.
/// The threshold: flipfree's Newton systems factored both ways on one core (OpenBLAS, serial), the
/// supernodal factor 0.6-0.8 times the simplicial one's CPU time from about 8 000 unknowns (the 8k-vertex
/// head scan's 16.7k included), 0.8-1.5 times it between 1 000 and 5 000 (bench/README.md, "The 8k-vertex
/// head scan against SLIM").
#include <Eigen/Core>
#include <Eigen/SparseCore>
#include <memory>

namespace unfurl {

class SparsePsdSolver {
 public:
  /// Unknowns from which the supernodal factor is used by default (when the build has CHOLMOD).
  static constexpr Eigen::Index kSupernodalFrom = 8000;
  /// A solver that takes the supernodal factor from `supernodal_from` unknowns (a benchmark's choice:
  /// 0 always, a huge value never).
  explicit SparsePsdSolver(Eigen::Index supernodal_from = kSupernodalFrom);
  ~SparsePsdSolver();
  SparsePsdSolver(SparsePsdSolver&&) noexcept;
  SparsePsdSolver& operator=(SparsePsdSolver&&) noexcept;

  /// The symbolic analysis of `H` (square; only its lower triangle, diagonal included, is read, so
  /// a full symmetric matrix or its lower half may be given). Every later factorize() must pass a
  /// matrix with the same pattern.
  void analyze(const Eigen::SparseMatrix<double>& H);
  /// Factors H + shift I (lower triangle read); false when it is not positive definite in floating
  /// point (or analyze was not called).
  bool factorize(const Eigen::SparseMatrix<double>& H, double shift);
  /// x with (H + shift I) x = b for the last successful factorize(); false when it failed.
  bool solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const;
  /// Whether the supernodal CHOLMOD factor is in use (for the notes and the benchmarks).
  bool supernodal() const;

 private:
  struct Factor;
  std::unique_ptr<Factor> factor_;
  [[maybe_unused]] Eigen::Index supernodal_from_ = kSupernodalFrom;  // read only with CHOLMOD
};

/// The mean of the diagonal of `H` (0 for an empty matrix): the scale of a relative shift.
double mean_diagonal(const Eigen::SparseMatrix<double>& H);

}  // namespace unfurl
