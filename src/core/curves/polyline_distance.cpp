#include "core/curves/polyline_distance.h"

#include <algorithm>
#include <cmath>

#include "core/curves/cell_shell.h"
#include "core/error.h"

namespace unfurl {

namespace {

// The point of segment a -> a + ab (l2 = |ab|^2) nearest to x.
Eigen::Vector3d nearest_on_segment(const Eigen::Vector3d& x, const Eigen::Vector3d& a, const Eigen::Vector3d& ab,
                                   double l2) {
  const double s = l2 > 0 ? std::clamp((x - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + s * ab;
}

// The s with |x0 + s d - c|^2 <= r^2 (an interval; empty as {1, 0}).
std::pair<double, double> ball_interval(const Eigen::Vector3d& x0, const Eigen::Vector3d& d, const Eigen::Vector3d& c, double r) {
  const Eigen::Vector3d w = x0 - c;
  const double A = d.squaredNorm(), B = w.dot(d), C = w.squaredNorm() - r * r;
  if (!(A > 0)) return C <= 0 ? std::pair<double, double>{-INFINITY, INFINITY} : std::pair<double, double>{1.0, 0.0};
  const double disc = B * B - A * C;
  if (disc < 0) return {1.0, 0.0};
  const double q = std::sqrt(disc);
  return {(-B - q) / A, (-B + q) / A};
}

// Whether the intervals cover [0, 1] up to eps (sorts them).
bool cover_unit(std::pair<double, double>* iv, size_t n, double eps) {
  std::sort(iv, iv + n);
  double reach = 0;
  for (size_t k = 0; k < n; ++k) {
    if (iv[k].first > iv[k].second) continue;
    if (iv[k].first > reach + eps) return false;
    reach = std::max(reach, iv[k].second);
    if (reach >= 1 - eps) return true;
  }
  return reach >= 1 - eps;
}

constexpr double kCoverEps = 1e-12;
// segment_within: how far along the polyline from the hint an end outside the hint's window is
// looked for before the grid.
constexpr int kWalk = 32;

// A parameter in [0, 1] that the sorted intervals (as cover_unit leaves them) do not cover, past a
// gap wider than eps: the middle of the first such gap. NaN when they cover [0, 1].
double first_gap(const std::pair<double, double>* iv, size_t n, double eps) {
  double reach = 0;
  for (size_t k = 0; k < n; ++k) {
    if (iv[k].first > iv[k].second) continue;
    if (iv[k].first > reach + eps) return 0.5 * (reach + iv[k].first);
    reach = std::max(reach, iv[k].second);
    if (reach >= 1 - eps) return NAN;
  }
  return reach >= 1 - eps ? NAN : 0.5 * (reach + 1);
}

}  // namespace

PolylineDistance::PolylineDistance(const MatrixX3d& P, bool closed, double cell_size) : P_(P) {
  if (P.rows() == 0) throw InvalidInput(error_message("polyline", "no points"));
  if (!P.allFinite()) throw InvalidInput(error_message("polyline", "non-finite coordinates"));
  const int n = static_cast<int>(P.rows());
  if (n == 1) seg_.push_back({0, 0});
  for (int i = 0; i + 1 < n; ++i) seg_.push_back({i, i + 1});
  if (closed && n > 2) seg_.push_back({n - 1, 0});
  double total = 0;
  for (const auto& s : seg_) total += (P.row(s(1)) - P.row(s(0))).norm();
  sd_.reserve(seg_.size());
  for (const auto& s : seg_) {
    SegmentData d;
    d.a = P.row(s(0)), d.b = P.row(s(1));
    d.ab = d.b - d.a;
    d.l2 = d.ab.squaredNorm();
    d.L = (d.b - d.a).norm();
    d.u = d.L > 0 ? Eigen::Vector3d((d.b - d.a) / d.L) : Eigen::Vector3d::Zero();
    sd_.push_back(d);
  }
  const Eigen::Vector3d lo = P.colwise().minCoeff().transpose(), hi = P.colwise().maxCoeff().transpose();
  const double extent = (hi - lo).maxCoeff();
  h_ = std::max({total / static_cast<double>(seg_.size()), std::isfinite(cell_size) ? cell_size : 0.0, 1e-9});
  // At most about 2^22 cells.
  h_ = std::max(h_, std::cbrt((hi - lo).cwiseMax(h_).prod() / 4194304.0));
  h_ = std::max(h_, extent / 4096);
  origin_ = lo;
  for (int k = 0; k < 3; ++k) n_(k) = std::max(1, static_cast<int>(std::floor((hi(k) - lo(k)) / h_)) + 1);
  start_.assign(static_cast<size_t>(n_.prod()) + 1, 0);
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 0; c + 1 < start_.size(); ++c) start_[c + 1] += start_[c];
      items_.resize(static_cast<size_t>(start_.back()));
      fill.assign(start_.begin(), start_.end() - 1);
    }
    for (int k = 0; k < static_cast<int>(seg_.size()); ++k) {
      const Eigen::Vector3d a = P.row(seg_[static_cast<size_t>(k)](0)), b = P.row(seg_[static_cast<size_t>(k)](1));
      const Eigen::Vector3i ca = cell(a.cwiseMin(b)), cb = cell(a.cwiseMax(b));
      for (int z = ca.z(); z <= cb.z(); ++z)
        for (int y = ca.y(); y <= cb.y(); ++y)
          for (int x = ca.x(); x <= cb.x(); ++x) {
            const size_t c = static_cast<size_t>(index({x, y, z}));
            if (pass == 0)
              ++start_[c + 1];
            else
              items_[static_cast<size_t>(fill[c]++)] = k;
          }
    }
  }
}

Eigen::Vector3i PolylineDistance::cell(const Eigen::Vector3d& x) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k)
    c(k) = static_cast<int>(std::clamp(std::floor((x(k) - origin_(k)) / h_), 0.0, static_cast<double>(n_(k) - 1)));
  return c;
}

int PolylineDistance::index(const Eigen::Vector3i& c) const { return (c.z() * n_.y() + c.y()) * n_.x() + c.x(); }

bool PolylineDistance::within(const Eigen::Vector3d& x, double radius) const {
  const double r2 = radius * radius;
  const Eigen::Vector3i c0 = cell(x);
  const int rmax = std::min(n_.maxCoeff(), static_cast<int>(std::ceil(radius / h_)) + 1);
  bool found = false;
  for (int r = 0; r <= rmax && !found; ++r)
    for_each_shell_cell(c0, r, Eigen::Vector3i::Zero(), n_ - Eigen::Vector3i::Ones(), [&](const Eigen::Vector3i& c) {
      if (found) return;
      const size_t ci = static_cast<size_t>(index(c));
      for (int j = start_[ci]; j < start_[ci + 1] && !found; ++j) {
        found = segment_dist2(items_[static_cast<size_t>(j)], x) <= r2;
      }
    });
  return found;
}

PolylineNearest PolylineDistance::nearest(const Eigen::Vector3d& x, double radius) const {
  PolylineNearest best;
  double best2 = INFINITY;
  // x's cell clamped into the occupied range: as in surface_projection.cpp, shells around the clamped
  // cell bound the distance to everything not yet visited.
  const Eigen::Vector3i c0 = cell(x);
  const int rmax = n_.maxCoeff();
  const auto visit = [&](const Eigen::Vector3i& c) {
    const size_t ci = static_cast<size_t>(index(c));
    for (int j = start_[ci]; j < start_[ci + 1]; ++j) {
      const int k = items_[static_cast<size_t>(j)];
      const SegmentData& sd = sd_[static_cast<size_t>(k)];
      const Eigen::Vector3d q = nearest_on_segment(x, sd.a, sd.ab, sd.l2);
      const double d2 = (q - x).squaredNorm();
      if (d2 < best2) best2 = d2, best.point = q, best.segment = k;
    }
  };
  for (int r = 0; r <= rmax; ++r) {
    for_each_shell_cell(c0, r, Eigen::Vector3i::Zero(), n_ - Eigen::Vector3i::Ones(), visit);
    const double reach = r * h_;
    if (std::sqrt(best2) <= reach || reach >= radius) break;
  }
  best.distance = std::sqrt(best2);
  if (!(best.distance <= radius)) best = PolylineNearest{};
  return best;
}

}  // namespace unfurl

namespace unfurl {

std::vector<int> PolylineDistance::segments_near(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double r) const {
  const Eigen::Vector3d lo = x0.cwiseMin(x1) - Eigen::Vector3d::Constant(r), hi = x0.cwiseMax(x1) + Eigen::Vector3d::Constant(r);
  const Eigen::Vector3i clo = cell(lo), chi = cell(hi);
  std::vector<int> ks;
  for (int z = clo.z(); z <= chi.z(); ++z)
    for (int y = clo.y(); y <= chi.y(); ++y)
      for (int x = clo.x(); x <= chi.x(); ++x) {
        const size_t ci = static_cast<size_t>(index({x, y, z}));
        for (int j = start_[ci]; j < start_[ci + 1]; ++j) ks.push_back(items_[static_cast<size_t>(j)]);
      }
  std::sort(ks.begin(), ks.end());
  ks.erase(std::unique(ks.begin(), ks.end()), ks.end());
  return ks;
}

bool PolylineDistance::outside(const Eigen::Vector3d& x, double radius) const {
  const double r2 = radius * radius;
  const Eigen::Vector3i clo = cell(x - Eigen::Vector3d::Constant(radius)),
                        chi = cell(x + Eigen::Vector3d::Constant(radius));
  for (int z = clo.z(); z <= chi.z(); ++z)
    for (int y = clo.y(); y <= chi.y(); ++y)
      for (int c = clo.x(); c <= chi.x(); ++c) {
        const size_t ci = static_cast<size_t>(index({c, y, z}));
        for (int j = start_[ci]; j < start_[ci + 1]; ++j)
          if (segment_near(items_[static_cast<size_t>(j)], x, r2)) return false;
      }
  return true;
}

double PolylineDistance::segment_dist2(int k, const Eigen::Vector3d& x) const {
  const SegmentData& sd = sd_[static_cast<size_t>(k)];
  return (nearest_on_segment(x, sd.a, sd.ab, sd.l2) - x).squaredNorm();
}

bool PolylineDistance::segment_near(int k, const Eigen::Vector3d& x, double r2) const {
  return segment_dist2(k, x) <= r2;
}

bool PolylineDistance::within(const Eigen::Vector3d& x, double radius, int& hint) const {
  const int m = static_cast<int>(seg_.size());
  const double r2 = radius * radius;
  if (hint >= 0 && hint < m)
    for (int d = 0; d <= 4; ++d)
      for (int k : {hint - d, hint + d}) {
        if (k < 0 || k >= m || (d == 0 && k != hint)) continue;
        if (segment_near(k, x, r2)) {
          hint = k;
          return true;
        }
      }
  const PolylineNearest q = nearest(x, radius);
  if (!(q.distance <= radius)) return false;
  hint = q.segment;
  return true;
}

std::pair<double, double> PolylineDistance::capsule_interval(int k, const Eigen::Vector3d& x0, const Eigen::Vector3d& d,
                                                             double r) const {
  const SegmentData& sd = sd_[static_cast<size_t>(k)];
  const Eigen::Vector3d &a = sd.a, &b = sd.b;
  std::pair<double, double> out = ball_interval(x0, d, a, r);
  const auto join = [&](std::pair<double, double> iv) {
    if (iv.first > iv.second) return;
    if (out.first > out.second) out = iv;
    else out = {std::min(out.first, iv.first), std::max(out.second, iv.second)};
  };
  const double L = sd.L;
  if (L > 0) {
    join(ball_interval(x0, d, b, r));
    // The cylinder: distance from the axis at most r and the projection inside [0, L].
    const Eigen::Vector3d &u = sd.u, w = x0 - a;
    const Eigen::Vector3d wp = w - w.dot(u) * u, dp = d - d.dot(u) * u;
    std::pair<double, double> cyl;
    const double A = dp.squaredNorm(), B = wp.dot(dp), C = wp.squaredNorm() - r * r;
    if (A > 0) {
      const double disc = B * B - A * C;
      cyl = disc < 0 ? std::pair<double, double>{1.0, 0.0} : std::pair{(-B - std::sqrt(disc)) / A, (-B + std::sqrt(disc)) / A};
    } else {
      cyl = C <= 0 ? std::pair<double, double>{-INFINITY, INFINITY} : std::pair<double, double>{1.0, 0.0};
    }
    // 0 <= (w + s d) . u <= L
    const double p0 = w.dot(u), pd = d.dot(u);
    if (pd != 0) {
      double s0 = -p0 / pd, s1 = (L - p0) / pd;
      if (s0 > s1) std::swap(s0, s1);
      cyl = {std::max(cyl.first, s0), std::min(cyl.second, s1)};
    } else if (p0 < 0 || p0 > L) {
      cyl = {1.0, 0.0};
    }
    join(cyl);
  }
  return {std::max(out.first, 0.0), std::min(out.second, 1.0)};
}

bool PolylineDistance::segment_within(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double radius, int& hint) const {
  const Eigen::Vector3d d = x1 - x0;
  if (!(d.squaredNorm() > 0)) return within(x0, radius, hint);
  const int m = static_cast<int>(seg_.size());
  const double r2 = radius * radius;
  // near0 / near1: an end is known to be within the radius of some polyline segment.
  bool near0 = false, near1 = false;
  // A capsule can hold a point of the segment only when the distances of its polyline segment from
  // the two ends add up to at most 2 radius + |d| (the distance is 1-Lipschitz); the others' intervals
  // are empty and are not computed (the margin keeps rounding out of it).
  const double L = std::sqrt(d.squaredNorm()), reach = (2 * radius + L) * (1 + 1e-9);
  const auto may_hold = [&](double d0_2, double d1_2) { return std::sqrt(d0_2) + std::sqrt(d1_2) <= reach; };
  // The polyline segments out to kWalk on each side of the hint, the nearest in the polyline's order
  // first, searched for one within the radius of x (-1: none).
  const auto walk = [&](const Eigen::Vector3d& x) {
    for (int step = 5; step <= kWalk; ++step)
      for (int k : {hint + step, hint - step})
        if (k >= 0 && k < m && segment_dist2(k, x) <= r2) return k;
    return -1;
  };
  for (int pass = 0; pass < 2 && hint >= 0 && hint < m; ++pass) {
    // A capsule is convex: one holding both ends holds the segment. The hint's, then its neighbours'
    // out to 4 on each side (most segments of a curve walking along the polyline are answered here).
    const int lo = std::max(0, hint - 4), hi = std::min(m - 1, hint + 4);
    double e0[9], e1[9];            // the squared distances of the ends from segments lo..hi
    for (int j = 0; j <= 8; ++j) {  // hint, hint + 1, hint - 1, hint + 2, ...
      const int k = hint + (j % 2 ? (j + 1) / 2 : -(j / 2));
      if (k < lo || k > hi) continue;
      e0[k - lo] = segment_dist2(k, x0), e1[k - lo] = segment_dist2(k, x1);
      const bool n0 = e0[k - lo] <= r2, n1 = e1[k - lo] <= r2;
      near0 = near0 || n0, near1 = near1 || n1;
      if (n0 && n1) {
        hint = k;
        return true;
      }
    }
    if (!near0 && !near1) {
      // The hint is stale (the segment is far along the polyline from the last one tested): the
      // window moves to a segment near x0, once.
      if (pass > 0) break;
      const int k0 = walk(x0);
      if (k0 < 0) {
        if (outside(x0, radius * (1 + 1e-9))) return false;
        break;
      }
      hint = k0;
      continue;
    }
    // The union of the capsules of those segments (a segment crossing from one to the next). Any
    // capsules covering the segment prove it inside, so a cover by a few of them is the answer the
    // cover of all of them below would give.
    std::pair<double, double> local[18];
    size_t n = 0;
    const auto add_window = [&](int from, int to, const double* f0, const double* f1) {
      for (int k = from; k <= to; ++k) {
        const double a0 = f0 ? f0[k - from] : segment_dist2(k, x0), a1 = f1 ? f1[k - from] : segment_dist2(k, x1);
        if (may_hold(a0, a1)) local[n++] = capsule_interval(k, x0, d, radius);
      }
    };
    if (near0 && near1) {
      add_window(lo, hi, e0, e1);
    } else if (near0 != near1) {
      // The end that no capsule of the window holds: the polyline segments out to kWalk on each side
      // of the hint are searched for one holding it (the curve crossing a bend of the polyline), and
      // the capsules about it join the window's.
      const Eigen::Vector3d& xm = near0 ? x1 : x0;
      const int k1 = walk(xm);
      if (k1 < 0) {
        // Then xm is beyond the radius of every segment near it (by more than rounding), or the
        // cover below decides.
        if (outside(xm, radius * (1 + 1e-9))) return false;
      } else {
        add_window(lo, hi, e0, e1);
        const int lo1 = std::max(0, k1 - 4), hi1 = std::min(m - 1, k1 + 4);
        if (lo1 > hi || hi1 < lo) {
          add_window(lo1, hi1, nullptr, nullptr);
        } else if (lo1 < lo) {
          add_window(lo1, lo - 1, nullptr, nullptr);
        } else if (hi1 > hi) {
          add_window(hi + 1, hi1, nullptr, nullptr);
        }
        near0 = near1 = true;
      }
    }
    if (near0 && near1) {
      if (cover_unit(local, n, kCoverEps)) return true;
      // A point of the segment that these capsules miss (most refusals: a step cutting across a
      // bend of the envelope) is tested against every polyline segment near it: beyond the radius
      // (by more than rounding), the segment leaves the envelope, and the cover below would find the
      // same gap (it is wider than its tolerance there: the distance is 1-Lipschitz).
      const double s = first_gap(local, n, kCoverEps);
      if (std::isfinite(s) && outside(x0 + s * d, radius * (1 + 1e-9))) return false;
    }
    break;
  }
  // Every segment in the cells the segment's box (grown by the radius) meets: all those within the
  // radius of any point of it.
  const std::vector<int> ks = segments_near(x0, x1, radius);
  const size_t nk = ks.size();
  // An end outside the envelope (the common rejection of a step that goes too far) is found by the
  // point distances alone.
  constexpr size_t kStack = 64;
  double d0_stack[kStack], d1_stack[kStack];
  std::vector<double> d_heap;
  if (nk > kStack) d_heap.resize(2 * nk);
  double* D0 = nk > kStack ? d_heap.data() : d0_stack;
  double* D1 = nk > kStack ? d_heap.data() + nk : d1_stack;
  int best = -1;
  double best_d = INFINITY;
  for (size_t j = 0; j < nk; ++j) {
    D0[j] = segment_dist2(ks[j], x0), D1[j] = segment_dist2(ks[j], x1);
    if (D0[j] < best_d) best_d = D0[j], best = ks[j];
    near1 = near1 || D1[j] <= r2;
  }
  if (!(best_d <= r2) || !near1) return false;
  std::pair<double, double> iv_stack[kStack];
  std::vector<std::pair<double, double>> iv_heap;
  if (nk > kStack) iv_heap.resize(nk);
  std::pair<double, double>* iv = nk > kStack ? iv_heap.data() : iv_stack;
  size_t n = 0;
  for (size_t j = 0; j < nk; ++j)
    if (may_hold(D0[j], D1[j])) iv[n++] = capsule_interval(ks[j], x0, d, radius);
  if (!cover_unit(iv, n, kCoverEps)) return false;
  hint = best;
  return true;
}

double PolylineDistance::segment_deviation(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double tol) const {
  return segment_deviation(x0, x1, tol, nearest(x0).distance, nearest(x1).distance);
}

double PolylineDistance::segment_deviation(const Eigen::Vector3d& x0, const Eigen::Vector3d& x1, double tol, double e0,
                                           double e1) const {
  const Eigen::Vector3d d = x1 - x0;
  const double L = d.norm();
  // No point of the segment is farther than R (the distance is 1-Lipschitz), so a polyline segment that
  // is the nearest one anywhere along it comes within R of it: the candidates are in the cells of the
  // segment's box grown by R.
  const double R = 0.5 * (e0 + e1 + L);
  const std::vector<int> ks = segments_near(x0, x1, R);
  const size_t nk = ks.size();
  // dk[k]: the distance of x0 + s d from candidate k. Along the segment each is convex (the distance
  // from a point moving on a line to a convex set), so on a piece [s0, s1] candidate k stays below
  // max(dk(s0), dk(s1)): the least of these bounds the piece from above, the true distances at its ends
  // (the least dk) from below. Branch and bound on these two is exact to tol, and a piece running along
  // one polyline segment (a smoothed curve lying against the envelope) is settled at once.
  const auto eval = [&](double s, double* out) {
    const Eigen::Vector3d x = x0 + s * d;
    double m = INFINITY;
    for (size_t j = 0; j < nk; ++j) {
      out[j] = std::sqrt(segment_dist2(ks[j], x));
      m = std::min(m, out[j]);
    }
    return m;
  };
  constexpr int kDepth = 64;
  // A stack of pieces, each with its ends' candidate distances (the right end's shared with the next).
  std::vector<double> buf(static_cast<size_t>(kDepth + 2) * 2 * nk);
  struct Piece {
    double s0, s1, d0, d1;
    size_t b0, b1;  // offsets of the ends' candidate distances in buf
    int depth;
  };
  std::vector<size_t> free_slots;
  for (size_t k = 0; k < static_cast<size_t>(kDepth + 2) * 2; ++k) free_slots.push_back(k * nk);
  const auto take = [&]() {
    const size_t o = free_slots.back();
    free_slots.pop_back();
    return o;
  };
  std::vector<Piece> stack;
  Piece first{0, 1, 0, 0, take(), take(), 0};
  first.d0 = eval(0, buf.data() + first.b0);
  first.d1 = eval(1, buf.data() + first.b1);
  double best = std::max(first.d0, first.d1);
  if (nk == 0) return best;
  stack.push_back(first);
  // Each end slot is referenced by at most two pieces; count them to free the slots.
  std::vector<int> refs(buf.size() / std::max<size_t>(nk, 1) + 1, 0);
  refs[first.b0 / nk] = 1, refs[first.b1 / nk] = 1;
  const auto release = [&](size_t o) {
    if (--refs[o / nk] == 0) free_slots.push_back(o);
  };
  while (!stack.empty()) {
    const Piece p = stack.back();
    stack.pop_back();
    double upper = INFINITY;
    for (size_t j = 0; j < nk; ++j) upper = std::min(upper, std::max(buf[p.b0 + j], buf[p.b1 + j]));
    // Also the Lipschitz bound, which is tighter where the nearest segment changes along a short piece.
    upper = std::min(upper, 0.5 * (p.d0 + p.d1 + (p.s1 - p.s0) * L));
    if (upper <= best + tol || p.depth >= kDepth) {
      release(p.b0), release(p.b1);
      continue;
    }
    const double sm = 0.5 * (p.s0 + p.s1);
    const size_t bm = take();
    refs[bm / nk] = 2;
    const double dm = eval(sm, buf.data() + bm);
    best = std::max(best, dm);
    stack.push_back({p.s0, sm, p.d0, dm, p.b0, bm, p.depth + 1});
    stack.push_back({sm, p.s1, dm, p.d1, bm, p.b1, p.depth + 1});
  }
  return best;
}

}  // namespace unfurl
