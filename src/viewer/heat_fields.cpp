#include "heat_fields.h"

#include <cmath>
#include <limits>

#include "core/analysis/affine_distortion.h"
#include "core/analysis/distortion.h"

namespace unfurl::viewer {

Eigen::VectorXd log_area_ratio(const TriMesh& mesh) {
  // d_p d_q of the affine map (Azariadis, Remark 3) after the area-normalising scale is the ratio of
  // a face's share of the flat area to its share of the surface area.
  const AffineDistortion d = affine_distortion(mesh, area_normalising_scale(mesh));
  Eigen::VectorXd r(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f)
    r[f] = d.flag[f] == 2 ? std::numeric_limits<double>::quiet_NaN() : std::log2(d.dp[f] * d.dq[f]);
  return r;
}

}  // namespace unfurl::viewer
