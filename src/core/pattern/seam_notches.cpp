#include "core/pattern/seam_notches.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace unfurl {

SeamNotches seam_notches(const PatternSeam& seam, const std::vector<std::vector<OutlineLoop>>& outlines,
                         double spacing_mm) {
  if (!(spacing_mm > 0)) throw InvalidInput(error_message("notch spacing", "must be positive"));
  SeamNotches out;
  const OutlineLoop* L[2];
  for (int s = 0; s < 2; ++s)
    L[s] = &outlines[static_cast<size_t>(seam.side[s].piece)][static_cast<size_t>(seam.side[s].loop)];
  const std::vector<int>& i0 = seam.side[0].points;
  if (i0.size() < 2) return out;
  std::vector<double> cum3(i0.size(), 0.0);  // surface arc length at each seam point
  for (size_t q = 1; q < i0.size(); ++q) cum3[q] = cum3[q - 1] + (L[0]->X.row(i0[q]) - L[0]->X.row(i0[q - 1])).norm();
  const double total = cum3.back();
  const int n = std::max(1, static_cast<int>(std::lround(total / spacing_mm)));
  const int last = seam.closed ? n - 1 : n;
  for (int k = 0; k <= last; ++k) {
    const double s3 = total * k / n;
    size_t e = static_cast<size_t>(std::upper_bound(cum3.begin(), cum3.end(), s3) - cum3.begin());
    e = std::clamp<size_t>(e, 1, i0.size() - 1) - 1;  // seam edge e .. e + 1 holds s3
    const double len = cum3[e + 1] - cum3[e];
    const double t = len > 0 ? std::clamp((s3 - cum3[e]) / len, 0.0, 1.0) : 0.0;
    out.arc_3d.push_back(s3);
    for (int s = 0; s < 2; ++s) {
      const std::vector<int>& idx = seam.side[s].points;
      const Eigen::Vector2d a = L[s]->P.row(idx[e]), b = L[s]->P.row(idx[e + 1]);
      double arc = 0;
      for (size_t q = 1; q <= e; ++q) arc += (L[s]->P.row(idx[q]) - L[s]->P.row(idx[q - 1])).norm();
      arc += t * (b - a).norm();
      // the piece lies left of its loop's own direction: the loop side a -> b or b -> a
      const int n_loop = static_cast<int>(L[s]->P.rows());
      const bool forward = idx[e + 1] == (idx[e] + 1) % n_loop;
      const Eigen::Vector2d d = (forward ? b - a : a - b).normalized();
      out.at[s].push_back(a + t * (b - a));
      out.inward[s].push_back(Eigen::Vector2d(-d.y(), d.x()));
      out.arc[s].push_back(arc);
    }
  }
  return out;
}

}  // namespace unfurl
