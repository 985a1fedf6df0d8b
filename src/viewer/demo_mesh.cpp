#include "demo_mesh.h"

#include <cmath>
#include <numbers>

namespace unfurl::viewer {

MeshPair make_demo_cone(double half_angle, double slant_min, double slant_max, int n_around, int n_up) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double sa = std::sin(half_angle), ca = std::cos(half_angle);
  MeshPair pair;
  TriMesh& m = pair.catmull;
  // 3D vertices: rings of n_around (the seam column is shared); UVs: n_around + 1 columns.
  m.V.resize(n_around * (n_up + 1), 3);
  m.UV.resize((n_around + 1) * (n_up + 1), 2);
  MatrixX2d flat_uv((n_around + 1) * (n_up + 1), 2);
  // Centre the top of the lampshade at the origin, opening downwards like a shade.
  const double z_top = slant_min * ca;
  for (int j = 0; j <= n_up; ++j) {
    const double t = static_cast<double>(j) / n_up;
    const double s = slant_min + (slant_max - slant_min) * t;
    for (int k = 0; k <= n_around; ++k) {
      const double theta = two_pi * k / n_around;
      if (k < n_around) {
        m.V.row(k + n_around * j) << s * sa * std::cos(theta), s * sa * std::sin(theta), z_top - s * ca;
      }
      const int t_index = k + (n_around + 1) * j;
      m.UV.row(t_index) << static_cast<double>(k) / n_around, t;
      const double phi = theta * sa;  // the unrolled angle
      flat_uv.row(t_index) << s * std::cos(phi), s * std::sin(phi);
    }
  }
  m.F.resize(2 * n_around * n_up, 3);
  m.FUV.resize(2 * n_around * n_up, 3);
  int f = 0;
  for (int j = 0; j < n_up; ++j) {
    for (int k = 0; k < n_around; ++k) {
      const int a = k + n_around * j, b = (k + 1) % n_around + n_around * j;
      const int c = b + n_around, d = a + n_around;
      const int ta = k + (n_around + 1) * j, tb = ta + 1, tc = tb + (n_around + 1), td = ta + (n_around + 1);
      // Counter-clockwise seen from outside (the shade opens downwards, so rings go down with j).
      m.F.row(f) << a, c, b;
      m.FUV.row(f++) << ta, tc, tb;
      m.F.row(f) << a, d, c;
      m.FUV.row(f++) << ta, td, tc;
    }
  }
  pair.flat = m;
  pair.flat.UV = flat_uv;
  for (int j = 0; j < n_up; ++j) {
    pair.seams.push_back(
        {Eigen::Vector3d(m.V.row(n_around * j).transpose()), Eigen::Vector3d(m.V.row(n_around * (j + 1)).transpose())});
  }
  pair.source = "built-in demo: conical lampshade";
  return pair;
}

}  // namespace unfurl::viewer
