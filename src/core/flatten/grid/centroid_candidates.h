#pragma once
/// The candidates of a grid point in the relaxation technique of Bennis, Vezien and Igelsias 1991,
/// section 4 (Figures 10-11), as defined in centroid_stencil.h: which (neighbour, reference) pairs
/// give a candidate, and where the angle preserver puts M_ij in the frame of each. Internal to the
/// section 4 files: the stencil (centroid_stencil.cpp) and the section 4.1 development
/// (develop_centroid.cpp) enumerate the same candidates, each with its own set of available points.
#include <Eigen/Core>

namespace unfurl::detail {

/// Coordinates (x1, x2) of M_ij in the angle-preserver frame at M_kl with reference M_r
/// (angle_preserver.h, steps 1-3), n the unit normal at M_kl; false when the reference direction is
/// degenerate (M_r or M_ij within tol of M_kl in the tangent plane). A chord M_kl M_ij not longer
/// than tol gives x = 0 whatever the reference.
bool frame_coords(const Eigen::Vector3d& Mr, const Eigen::Vector3d& Mkl, const Eigen::Vector3d& Mij,
                  const Eigen::Vector3d& n, double tol, double& x1, double& x2);

/// Calls f(kl_i, kl_j, r_i, r_j) for every (neighbour, reference) pair of M_ij (Figure 10 / 11) for
/// which avail() holds on both, in the fixed order: neighbours i-1j, ij+1, i+1j, ij-1; for each the
/// reference beyond it (theta3) then the two across (theta1, theta2).
template <class Avail, class F>
void for_each_candidate(int i, int j, const Avail& avail, const F& f) {
  static constexpr int di[4] = {-1, 0, 1, 0}, dj[4] = {0, 1, 0, -1};
  for (int s = 0; s < 4; ++s) {
    const int ki = i + di[s], kj = j + dj[s];
    if (!avail(ki, kj)) continue;
    const int refs[3][2] = {{ki + di[s], kj + dj[s]}, {ki + dj[s], kj + di[s]}, {ki - dj[s], kj - di[s]}};
    for (const auto& r : refs)
      if (avail(r[0], r[1])) f(ki, kj, r[0], r[1]);
  }
}

}  // namespace unfurl::detail
