#include "core/analysis/field_range.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"

namespace unfurl {

namespace {

using Weighted = std::vector<std::pair<double, double>>;  // (value, weight), sorted by value

double weight_at(const Eigen::VectorXd& weights, Eigen::Index i) { return weights.size() ? weights[i] : 1.0; }

void check_sizes(const Eigen::VectorXd& values, const Eigen::VectorXd& weights) {
  if (weights.size() && weights.size() != values.size()) {
    throw InvalidInput(error_message(
        "heat range", std::to_string(weights.size()) + " weights for " + std::to_string(values.size()) + " values"));
  }
}

Weighted finite_sorted(const Eigen::VectorXd& values, const Eigen::VectorXd& weights, bool absolute) {
  Weighted x;
  x.reserve(static_cast<std::size_t>(values.size()));
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double w = weight_at(weights, i);
    if (std::isfinite(values[i]) && w > 0) x.emplace_back(absolute ? std::abs(values[i]) : values[i], w);
  }
  std::sort(x.begin(), x.end());
  return x;
}

// The weighted quantile q of sorted, non-empty x: the least value whose cumulative weight reaches
// q of the total.
double quantile(const Weighted& x, double total, double q) {
  double cumulative = 0.0;
  for (const auto& [v, w] : x) {
    cumulative += w;
    if (cumulative >= q * total) return v;
  }
  return x.back().first;
}

}  // namespace

RangeRule default_range_rule(const FieldInfo& info) {
  RangeRule rule;
  rule.symmetric = info.colormap == FieldColormap::diverging;
  rule.lower_bound = info.lower_bound;
  if (info.categorical) rule.fence = std::numeric_limits<double>::infinity();
  return rule;
}

Eigen::VectorXd field_weights(const TriMesh& mesh, FieldLocation location) {
  Eigen::VectorXd area(mesh.num_faces());
  for (int f = 0; f < mesh.num_faces(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), c = mesh.V.row(mesh.F(f, 2));
    area[f] = 0.5 * (b - a).cross(c - a).norm();
  }
  if (location == FieldLocation::face) return area;
  Eigen::VectorXd w = Eigen::VectorXd::Zero(mesh.num_vertices());
  for (int f = 0; f < mesh.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) w[mesh.F(f, k)] += area[f] / 3.0;
  return w;
}

FieldRange clip_shares(const Eigen::VectorXd& values, const Eigen::VectorXd& weights, double lo, double hi) {
  check_sizes(values, weights);
  // Rounding noise at an end (a conformal ratio of 1 - 1e-15) is not clipping.
  const double eps = 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)});
  double total = 0.0, below = 0.0, above = 0.0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const double v = values[i], w = weight_at(weights, i);
    if (!std::isfinite(v) || !(w > 0)) continue;
    total += w;
    below += v < lo - eps ? w : 0.0;
    above += v > hi + eps ? w : 0.0;
  }
  FieldRange r{lo, hi, 0.0, 0.0};
  if (total > 0) {
    r.below = below / total;
    r.above = above / total;
  }
  return r;
}

FieldRange robust_range(const Eigen::VectorXd& values, const Eigen::VectorXd& weights, const RangeRule& rule) {
  if (!(rule.fence >= 0.0))
    throw InvalidInput(error_message("heat range", "fence " + std::to_string(rule.fence) + " is not >= 0"));
  check_sizes(values, weights);
  const Weighted x = finite_sorted(values, weights, rule.symmetric);
  if (x.empty()) return FieldRange{};
  double total = 0.0;
  for (const auto& p : x) total += p.second;
  const double q1 = quantile(x, total, 0.25), q3 = quantile(x, total, 0.75);
  const double reach = std::isinf(rule.fence) ? std::numeric_limits<double>::infinity() : rule.fence * (q3 - q1);
  const double first = x.front().first, last = x.back().first;
  double lo = 0.0, hi = std::min(last, q3 + reach);
  if (rule.symmetric) {
    lo = -hi;
  } else {
    lo = rule.lower_bound && *rule.lower_bound < hi ? *rule.lower_bound : std::max(first, q1 - reach);
  }
  const auto narrow = [](double a, double b) { return !(b - a > 1e-12 * std::max({1.0, std::abs(a), std::abs(b)})); };
  if (narrow(lo, hi)) {  // the fences meet: show the whole range
    hi = last;
    lo = rule.symmetric ? -last : (rule.lower_bound && *rule.lower_bound < last ? *rule.lower_bound : first);
  }
  if (narrow(lo, hi)) {  // a constant field gets a unit-wide range around its value
    const double mid = 0.5 * (lo + hi);
    lo = rule.symmetric ? -1.0 : mid - 0.5;
    hi = rule.symmetric ? 1.0 : mid + 0.5;
  }
  return clip_shares(values, weights, lo, hi);
}

}  // namespace unfurl
