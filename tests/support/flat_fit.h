#pragma once
/// Small geometric fits the flattening tests measure developments with.
#include <Eigen/Core>
#include <vector>

namespace unfurl::test {

struct Circle2 {
  Eigen::Vector2d centre;
  double radius = 0;
  double rms = 0;  ///< RMS distance of the points from the circle
};

/// Least-squares (Kasa) circle through 2D points (at least 3, not collinear).
Circle2 fit_circle(const std::vector<Eigen::Vector2d>& pts);

/// RMS distance between two corresponding 2D point sets after the best rigid motion (Kabsch).
double rigid_rms(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b);

/// Order of convergence log2(e_coarse / e_fine) for errors at steps h and h/2.
double convergence_order(double e_coarse, double e_fine);

}  // namespace unfurl::test
