#include "core/cad/locate_on_charts.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.h"

namespace unfurl {
namespace {

/// Distance from p to the triangle abc (Ericson 2005, closest point on a triangle).
double point_triangle_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                               const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return ap.norm();
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return bp.norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + ab * (d1 / (d1 - d3)))).norm();
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return cp.norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + ac * (d2 / (d2 - d6)))).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return (p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6))))).norm();
  const double denom = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * denom) + ac * (vc * denom))).norm();
}

/// The image of p under the affine map of triangle t of chart c (its placement applied).
Eigen::Vector2d carry(const Chart& c, Eigen::Index t, const Eigen::Vector3d& p) {
  const Eigen::Vector3d a = c.mesh.V.row(c.mesh.F(t, 0)), b = c.mesh.V.row(c.mesh.F(t, 1)), d = c.mesh.V.row(c.mesh.F(t, 2));
  const Eigen::Vector3d e1 = b - a, e2 = d - a, q = p - a;
  const double g11 = e1.dot(e1), g12 = e1.dot(e2), g22 = e2.dot(e2), det = g11 * g22 - g12 * g12;
  const double r1 = e1.dot(q), r2 = e2.dot(q);
  const double s = (g22 * r1 - g12 * r2) / det, w = (g11 * r2 - g12 * r1) / det;
  const Eigen::Vector2d ua = c.mesh.UV.row(c.mesh.FUV(t, 0)), ub = c.mesh.UV.row(c.mesh.FUV(t, 1)),
                        ud = c.mesh.UV.row(c.mesh.FUV(t, 2));
  return c.placement.apply(Eigen::Vector2d(ua + s * (ub - ua) + w * (ud - ua)));
}

struct Located {
  Eigen::Vector2d flat;
  double gap;
};

/// p carried by the nearest triangle of chart c (ties: the image nearest `previous` when given).
Located locate_in(const Chart& c, const Eigen::Vector3d& p, double tie, const Eigen::Vector2d* previous) {
  double best = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Index> near;
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    const double d = point_triangle_distance(p, c.mesh.V.row(c.mesh.F(t, 0)), c.mesh.V.row(c.mesh.F(t, 1)),
                                             c.mesh.V.row(c.mesh.F(t, 2)));
    if (d > best + tie) continue;
    if (d < best - tie) near.clear();
    best = std::min(best, d);
    near.push_back(t);
  }
  Located out{Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN()), best};
  double score = std::numeric_limits<double>::infinity();
  for (Eigen::Index t : near) {
    const Eigen::Vector2d q = carry(c, t, p);
    const double s = previous ? (q - *previous).norm() : 0;
    if (s < score) {
      score = s;
      out.flat = q;
    }
  }
  return out;
}

}  // namespace

LocatedPolyline locate_on_charts(const std::vector<const Chart*>& charts, const MatrixX3d& points) {
  double diag = 0;
  Eigen::Index triangles = 0;
  for (const Chart* c : charts) {
    triangles += c->mesh.F.rows();
    if (c->mesh.V.rows() > 0) diag = std::max(diag, (c->mesh.V.colwise().maxCoeff() - c->mesh.V.colwise().minCoeff()).norm());
  }
  if (triangles == 0) throw InvalidInput(error_message("locate", "the charts have no triangle"));
  const double tie = 1e-9 * std::max(diag, 1.0);
  LocatedPolyline out;
  out.flat.resize(points.rows(), 2);
  out.chart.assign(static_cast<size_t>(points.rows()), 0);
  for (Eigen::Index k = 0; k < points.rows(); ++k) {
    const Eigen::Vector3d p = points.row(k).transpose();
    const Eigen::Vector2d prev = k > 0 ? Eigen::Vector2d(out.flat.row(k - 1).transpose()) : Eigen::Vector2d::Zero();
    Located best{Eigen::Vector2d::Zero(), std::numeric_limits<double>::infinity()};
    double best_score = std::numeric_limits<double>::infinity();
    for (size_t c = 0; c < charts.size(); ++c) {
      if (charts[c]->mesh.F.rows() == 0) continue;
      const Located l = locate_in(*charts[c], p, tie, k > 0 ? &prev : nullptr);
      const double score = k > 0 ? (l.flat - prev).norm() : 0;
      const bool nearer = l.gap < best.gap - tie, tied = std::abs(l.gap - best.gap) <= tie;
      if (nearer || (tied && score < best_score)) {
        best = l;
        best_score = score;
        out.chart[static_cast<size_t>(k)] = static_cast<int>(c);
      }
    }
    out.flat.row(k) = best.flat.transpose();
    out.max_gap_mm = std::max(out.max_gap_mm, best.gap);
    if (k > 0) {
      const int c0 = out.chart[static_cast<size_t>(k - 1)];
      const Eigen::Vector2d end =
          c0 == out.chart[static_cast<size_t>(k)] ? best.flat : locate_in(*charts[static_cast<size_t>(c0)], p, tie, &prev).flat;
      out.flat_length_mm += (end - prev).norm();
      out.length_mm += (points.row(k) - points.row(k - 1)).norm();
    }
  }
  return out;
}

}  // namespace unfurl
