#include "picking.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace unfurl::viewer {

Ray camera_ray(const render::OrbitCamera& camera, double x, double y, double width, double height) {
  const double h = std::max(height, 1.0), w = std::max(width, 1.0);
  const double ndc_x = 2.0 * x / w - 1.0, ndc_y = 1.0 - 2.0 * y / h;
  const double tan_half = std::tan(0.5 * camera.fov_y);
  const Eigen::Vector3d d =
      camera.forward() + ndc_x * tan_half * (w / h) * camera.right() + ndc_y * tan_half * camera.up();
  return Ray{camera.eye(), d.normalized()};
}

std::optional<std::array<double, 3>> intersect_triangle(const Ray& ray, const Eigen::Vector3d& a,
                                                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d e1 = b - a, e2 = c - a;
  const Eigen::Vector3d p = ray.dir.cross(e2);
  const double det = e1.dot(p);
  const double scale = e1.norm() * e2.norm();
  if (!(std::abs(det) > 1e-12 * scale)) return std::nullopt;
  const Eigen::Vector3d s = ray.origin - a;
  const double beta = s.dot(p) / det;
  if (beta < 0.0 || beta > 1.0) return std::nullopt;
  const Eigen::Vector3d q = s.cross(e1);
  const double gamma = ray.dir.dot(q) / det;
  if (gamma < 0.0 || beta + gamma > 1.0) return std::nullopt;
  const double t = e2.dot(q) / det;
  if (t < 0.0) return std::nullopt;
  return std::array<double, 3>{t, beta, gamma};
}

std::optional<GridHit> pick_grid(const SampledGrid& g, const Ray& ray) {
  std::optional<GridHit> best;
  // The two triangles of quad (i, j) as in triangulate_grid; each corner carries its (i, j).
  auto test = [&](int ia, int ja, int ib, int jb, int ic, int jc) {
    const auto r = intersect_triangle(ray, g.point(ia, ja), g.point(ib, jb), g.point(ic, jc));
    if (!r || (best && (*r)[0] >= best->t)) return;
    const double wb = (*r)[1], wc = (*r)[2], wa = 1.0 - wb - wc;
    best = GridHit{(*r)[0], wa * ia + wb * ib + wc * ic, wa * ja + wb * jb + wc * jc};
  };
  for (int i = 1; i < g.nu; ++i)
    for (int j = 1; j < g.nv; ++j) {
      test(i - 1, j - 1, i, j - 1, i - 1, j);
      test(i - 1, j, i, j - 1, i, j);
    }
  return best;
}

InitialCurve nearest_isoparametric(const GridHit& hit, const SampledGrid& g) {
  const double ri = std::round(hit.i), rj = std::round(hit.j);
  InitialCurve c;
  if (std::abs(hit.i - ri) <= std::abs(hit.j - rj)) {
    c.family = InitialCurve::Family::U;
    c.index = std::clamp(static_cast<int>(ri), 0, g.nu - 1);
  } else {
    c.family = InitialCurve::Family::V;
    c.index = std::clamp(static_cast<int>(rj), 0, g.nv - 1);
  }
  c.from = 0;
  c.to = -1;
  return c;
}

std::vector<std::array<Eigen::Vector3d, 2>> curve_segments(const SampledGrid& g, const InitialCurve& c) {
  const bool u = c.family == InitialCurve::Family::U;
  const int n_across = u ? g.nu : g.nv, n_along = u ? g.nv : g.nu;
  if (c.index < 0 || c.index >= n_across)
    throw InvalidInput(error_message(std::string(u ? "u=" : "v=") + std::to_string(c.index), "outside the grid"));
  const int from = std::clamp(c.from, 0, n_along - 1);
  const int to = c.to < 0 ? n_along - 1 : std::clamp(c.to, from, n_along - 1);
  const double tol = coincidence_tolerance(g);
  std::vector<std::array<Eigen::Vector3d, 2>> out;
  for (int k = from; k < to; ++k) {
    const Eigen::Vector3d a = u ? g.point(c.index, k) : g.point(k, c.index);
    const Eigen::Vector3d b = u ? g.point(c.index, k + 1) : g.point(k + 1, c.index);
    if ((b - a).norm() > tol) out.push_back({a, b});
  }
  return out;
}

}  // namespace unfurl::viewer
