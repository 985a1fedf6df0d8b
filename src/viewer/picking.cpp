#include "picking.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "render/glm_eigen.h"

namespace unfurl::viewer {

Ray camera_ray(const render::OrbitCamera& camera, double x, double y, double width, double height) {
  const double h = std::max(height, 1.0), w = std::max(width, 1.0);
  const double ndc_x = 2.0 * x / w - 1.0, ndc_y = 1.0 - 2.0 * y / h;
  const double tan_half = std::tan(0.5 * camera.fov_y);
  const glm::dvec3 d = camera.forward() + ndc_x * tan_half * (w / h) * camera.right() + ndc_y * tan_half * camera.up();
  return Ray{camera.eye(), d / std::sqrt(glm::dot(d, d))};
}

std::optional<std::array<double, 3>> intersect_triangle(const Ray& ray, const glm::dvec3& a, const glm::dvec3& b,
                                                        const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const glm::dvec3 p = glm::cross(ray.dir, e2);
  const double det = glm::dot(e1, p);
  const double scale = glm::length(e1) * glm::length(e2);
  if (!(std::abs(det) > 1e-12 * scale)) return std::nullopt;
  const glm::dvec3 s = ray.origin - a;
  const double beta = glm::dot(s, p) / det;
  if (beta < 0.0 || beta > 1.0) return std::nullopt;
  const glm::dvec3 q = glm::cross(s, e1);
  const double gamma = glm::dot(ray.dir, q) / det;
  if (gamma < 0.0 || beta + gamma > 1.0) return std::nullopt;
  const double t = glm::dot(e2, q) / det;
  if (t < 0.0) return std::nullopt;
  return std::array<double, 3>{t, beta, gamma};
}

std::optional<GridHit> pick_grid(const SampledGrid& g, const Ray& ray) {
  std::optional<GridHit> best;
  // The two triangles of quad (i, j) as in triangulate_grid; each corner carries its (i, j).
  auto test = [&](int ia, int ja, int ib, int jb, int ic, int jc) {
    const auto r = intersect_triangle(ray, render::to_glm(g.point(ia, ja)), render::to_glm(g.point(ib, jb)),
                                      render::to_glm(g.point(ic, jc)));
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
