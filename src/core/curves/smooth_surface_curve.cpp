#include "core/curves/smooth_surface_curve.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>

#include "core/curves/curve_local_geometry.h"
#include "core/curves/curve_turning.h"
#include "core/curves/polyline_distance.h"
#include "core/curves/stretch_fixpoint.h"
#include "core/error.h"
#include "core/geometry/cross2.h"

namespace unfurl {

const char* smooth_stop_name(SmoothStop s) {
  switch (s) {
    case SmoothStop::converged:
      return "converged";
    case SmoothStop::target_reached:
      return "target reached";
    case SmoothStop::iteration_limit:
      return "iteration limit";
  }
  return "?";
}

namespace {

using namespace curve_geometry;

// Over-relaxation of step S1 (successive over-relaxation of the Laplacian): the smooth modes of a
// long curve die in O(n) sweeps rather than O(n^2); measured on the plane test, 1.6 halves the
// remaining offset of 1.0 after 500 sweeps.
constexpr double kOmega = 1.6;
constexpr int kPatience = 30;
// The most free sweeps of one compound step (smooth_surface_curve below): the free iteration's
// rises are repaid within this many sweeps on the tests and benchmarks before it reaches its least
// turning (docs/curve_smoothing.md, "Monotone decrease"). After a window whose sweeps were all
// discarded the next one is half as long, down to kLookaheadLeast, and back to kLookahead once a
// free sweep is taken: where the free sweeps do not descend (a balance > 0 pulls them back towards
// the initial curve) fewer are run for nothing.
constexpr int kLookahead = 10;
constexpr int kLookaheadLeast = 3;
// The coarse step (Smoother::coarse) runs after every sweep from this one on. Earlier, while the
// jagged curve's points still split and merge at most vertices, straightening its stretches leads
// to a stationary curve of more turning (the benchmark's sphere at 1 mm: 76.6 rad from sweep 1,
// 74.3 from sweep 20, 74.4 without the coarse step).
constexpr int kCoarseFrom = 20;
// An edge point that moved less than this share of its edge counts as still: its neighbours are not
// revisited for its sake in the next sweep.
constexpr double kStill = 1e-6;
// Checked steps: the change of rounding size (radians per turning term compared) within which a step
// counts as leaving the turning as it is (Smoother::lowers): a term computed from coordinates of
// size X with segments of length l is off by about 2^-52 X / l, 1e-14 rad for X = 100 mm and l = 1
// mm. Without it a step whose exact change is zero (a bend moved along a curve turning one way)
// would be taken or not as the rounding falls.
constexpr double kRounding = 1e-13;
// An edge point within this share of its edge from an end tries to pass that vertex (step C).
constexpr double kNear = 0.05;

bool same_vertex(const SurfacePoint& a, const SurfacePoint& b) {
  return a.kind == SurfacePoint::Kind::Vertex && b.kind == SurfacePoint::Kind::Vertex && a.v0 == b.v0;
}

class Smoother {
 public:
  Smoother(const MeshGraph& g, const MatrixX3d& initial, bool closed, const SmoothCurveOptions& o)
      : g_(g), mesh_(*g.mesh), o_(o), checked_(!o.free), dist_(initial, closed, o.max_deviation) {}

  double deviation(const Eigen::Vector3d& x) const { return dist_.nearest(x).distance; }
  bool inside(const Eigen::Vector3d& x) { return dist_.within(x, o_.max_deviation, hint_); }
  // Whether the segment from p to q stays inside the envelope (every point of it, not only its ends).
  bool inside(const SurfacePoint& p, const SurfacePoint& q) {
    return dist_.segment_within(position(mesh_, p), position(mesh_, q), o_.max_deviation, hint_);
  }
  // The farthest point of the segment from p to q from the initial curve, the distances e_p and e_q
  // of its ends given.
  double segment_deviation(const SurfacePoint& p, const SurfacePoint& q, double e_p, double e_q) const {
    return dist_.segment_deviation(position(mesh_, p), position(mesh_, q), 1e-6 * o_.max_deviation, e_p, e_q);
  }

  // The curve a sweep works on: the points already swept (out_) followed by those still to come
  // (cur[i..]), cyclic when closed. A step replaces the r points at m = out_.size() (cur[i..i+r-1]) by
  // the points of cand_.
  struct State {
    const std::vector<SurfacePoint>& cur;
    const std::vector<SurfacePoint>& out;
    size_t i;
    bool closed;
    size_t size() const { return out.size() + cur.size() - i; }
    const SurfacePoint& at(long k) const {
      const long L = static_cast<long>(size());
      if (closed) k = ((k % L) + L) % L;
      const size_t u = static_cast<size_t>(k);
      return u < out.size() ? out[u] : cur[i + (u - out.size())];
    }
  };

  // Whether replacing the r points at m by cand_ keeps every segment it makes inside the envelope and,
  // in a checked sweep (checked_), does not raise the total turning (raises_turning). refused_by_turning_ says
  // which test refused.
  bool acceptable(const State& q, size_t r) {
    refused_by_turning_ = false;
    const long m = static_cast<long>(q.out.size()), L = static_cast<long>(q.size());
    if (L < static_cast<long>(r) + 2) return false;
    const SurfacePoint& a = q.at(m - 1);
    const SurfacePoint& c = q.at(m + static_cast<long>(r));
    const SurfacePoint* prev = &a;
    for (const SurfacePoint& p : cand_) {
      if (!inside(*prev, p)) return false;
      prev = &p;
    }
    if (!inside(*prev, c)) return false;
    if (!checked_) return true;
    refused_by_turning_ = raises_turning(q, r);
    return !refused_by_turning_;
  }

  // The sum of the turning terms of seq[1 .. size - 2], each between its neighbours in seq, as
  // total_turning counts them (an undefined term: 0, or NaN when `strict`).
  double inner_sum(const std::vector<SurfacePoint>& seq, bool strict) const {
    double sum = 0;
    for (size_t k = 1; k + 1 < seq.size(); ++k) {
      const double t = turning_at(g_, seq[k - 1], seq[k], seq[k + 1]);
      if (std::isnan(t)) {
        if (strict) return NAN;
        continue;
      }
      sum += t;
    }
    return sum;
  }

  // The length of a closed curve given as a list.
  double cyclic_length(const std::vector<SurfacePoint>& seq) const {
    double l = 0;
    for (size_t k = 0; k < seq.size(); ++k)
      l += (position(mesh_, seq[(k + 1) % seq.size()]) - position(mesh_, seq[k])).norm();
    return l;
  }

  // The total turning of a closed curve given as a list (every point between its cyclic neighbours).
  double cyclic_sum(std::vector<SurfacePoint>& seq, bool strict) const {
    if (seq.size() < 3) return strict ? NAN : 0.0;
    const SurfacePoint last = seq.back(), first = seq.front();
    seq.insert(seq.begin(), last);
    seq.push_back(first);
    return inner_sum(seq, strict);
  }

  // Whether replacing the r points at m of the state's curve by cand_ raises its total turning. Only
  // the terms of the points from a = q.at(m - 1) to c = q.at(m + r) change (a term depends on a point
  // and its two neighbours), so those are compared, before and after; every new term must be defined.
  // The terms are the ones total_turning sums, so a sweep changes the history by the sum of these
  // differences (Smoother::lowers decides). The sum before is kept for the next candidate of the
  // same point (the same m, i and r in this sweep).
  bool raises_turning(const State& q, size_t r) {
    const long m = static_cast<long>(q.out.size()), L = static_cast<long>(q.size()), R = static_cast<long>(r);
    if (q.closed && L < R + 4) {  // a short closed curve: the whole curve before and after
      seq_.clear();
      for (long k = 0; k < L; ++k) seq_.push_back(q.at(k));
      const double l0 = cyclic_length(seq_);
      const double before = cyclic_sum(seq_, false);
      seq_.clear();
      for (long k = 0; k < m; ++k) seq_.push_back(q.at(k));
      seq_.insert(seq_.end(), cand_.begin(), cand_.end());
      for (long k = m + R; k < L; ++k) seq_.push_back(q.at(k));
      const double l1 = cyclic_length(seq_);
      const double after = cyclic_sum(seq_, true);
      return !lowers(before, after, l0, l1, seq_.size());
    }
    const bool a_end = !q.closed && m - 1 == 0, c_end = !q.closed && m + R == L - 1;
    const auto fill = [&](bool with_cand) {
      seq_.clear();
      if (!a_end) seq_.push_back(q.at(m - 2));
      seq_.push_back(q.at(m - 1));
      if (with_cand)
        seq_.insert(seq_.end(), cand_.begin(), cand_.end());
      else
        for (long k = 0; k < R; ++k) seq_.push_back(q.at(m + k));
      seq_.push_back(q.at(m + R));
      if (!c_end) seq_.push_back(q.at(m + R + 1));
    };
    // The length of the segments from a to c.
    const auto length = [&] {
      double l = 0;
      for (size_t k = a_end ? 0 : 1, last = seq_.size() - (c_end ? 1 : 2); k < last; ++k)
        l += (position(mesh_, seq_[k + 1]) - position(mesh_, seq_[k])).norm();
      return l;
    };
    const std::array<long, 4> key{sweep_id_, m, static_cast<long>(q.i), R};
    if (key != before_key_) {
      fill(false);
      before_sum_ = inner_sum(seq_, false);
      before_length_ = length();
      before_key_ = key;
    }
    fill(true);
    const double after = inner_sum(seq_, true);
    return !lowers(before_sum_, after, before_length_, length(), seq_.size());
  }

  // Whether a step taking the turning of the terms it changes from `before` to `after` (`terms` of
  // them) and the length of the segments it changes from l0 to l1 is taken: when it lowers the
  // turning by more than rounding (kRounding per term), or leaves it within rounding and shortens
  // the curve (by more than 1e-12 of l0). The second case takes the steps whose exact change is zero
  // (a bend moved along a curve that turns one way), which the rounding would otherwise take or not
  // at random, and the length rules out cycles among them.
  static bool lowers(double before, double after, double l0, double l1, size_t terms) {
    if (std::isnan(after)) return false;
    const double tol = kRounding * static_cast<double>(terms);
    return after <= before - tol || (after <= before + tol && l1 < l0 * (1 - 1e-12));
  }

  // Step S1 for the edge point b between a and c: its target on b's edge, or NaN when the faces do not
  // unfold.
  double edge_target(const SurfacePoint& a, const SurfacePoint& b, const SurfacePoint& c) {
    const int f1 = common_face(g_, a, b), f2 = common_face(g_, b, c);
    if (f1 < 0 || f2 < 0 || f1 == f2) return NAN;
    const Eigen::Vector3d P0 = mesh_.V.row(b.v0), P1 = mesh_.V.row(b.v1);
    const double L = (P1 - P0).norm();
    if (!(L > 0)) return NAN;
    const Eigen::Vector3d e = (P1 - P0) / L;
    const auto unfold = [&](const Eigen::Vector3d& X) {
      const double x = (X - P0).dot(e);
      return Eigen::Vector2d(x, (X - P0 - x * e).norm());
    };
    const Eigen::Vector2d a2 = unfold(position(mesh_, a)), c2 = unfold(position(mesh_, c));
    // a lies on the f1 side (y = -a2.y), c on the f2 side (y = +c2.y).
    const double da = a2.y(), dc = c2.y();
    if (!(da > 1e-12 * L && dc > 1e-12 * L)) return NAN;
    const double t_star = (a2.x() + (c2.x() - a2.x()) * da / (da + dc)) / L;
    if (!(o_.balance > 0)) return t_star;
    const Eigen::Vector3d near = dist_.nearest(position(mesh_, b)).point;
    const double ta = std::clamp((near - P0).dot(e) / L, 0.0, 1.0);
    return (1 - o_.balance) * t_star + o_.balance * ta;
  }

  // Puts the candidate p for the point b = q.at(m) between a and c in cand_ and says whether it is
  // acceptable. A point landing on a vertex passes it in the same move: it is replaced at once by
  // S2's split of that vertex (the chord in the unfolded fan of the side under pi; a landing alone
  // can raise the turning by up to the vertex's angle defect, Gauss-Bonnet), the landing alone being
  // tried when no split is acceptable. A p at a's or c's vertex removes b.
  bool try_point(const State& q, const SurfacePoint& p, const SurfacePoint& a, const SurfacePoint& c) {
    if (same_vertex(p, a) || same_vertex(p, c)) {
      cand_.clear();
      return acceptable(q, 1);
    }
    if (checked_ && p.kind == SurfacePoint::Kind::Vertex && split_vertex(q, a, p.v0, c, 1)) return true;
    cand_.assign(1, p);
    return acceptable(q, 1);
  }

  // Step S1 for the edge point b = q.at(m): the first acceptable of the over-relaxed, the full and the
  // halved steps towards its target, left in cand_ (empty: b is dropped, having reached a or c's
  // vertex; several points: it passed a vertex). False when none is acceptable or b does not move.
  bool move_edge(const State& q) {
    const long m = static_cast<long>(q.out.size());
    const SurfacePoint &a = q.at(m - 1), &b = q.at(m), &c = q.at(m + 1);
    free_ = false;
    const double target = edge_target(a, b, c);
    if (std::isnan(target)) return false;
    const bool removable = q.size() > (q.closed ? 3u : 2u);
    // The candidate of step size k (0: over-relaxed, k >= 1: 2^-(k-1)); reaching an end takes the
    // point to that vertex, short of it the point stops at the snap margin. Null when it does not move.
    const auto candidate = [&](int k, SurfacePoint& p) {
      const double step = k == 0 ? kOmega : 1.0 / static_cast<double>(1 << (k - 1));
      const double t = b.t + step * (target - b.t);
      p = t <= 0   ? SurfacePoint::at_vertex(b.v0)
          : t >= 1 ? SurfacePoint::at_vertex(b.v1)
                   : SurfacePoint::on_edge(b.v0, b.v1, std::clamp(t, o_.snap, 1 - o_.snap));
      return !(p.kind == SurfacePoint::Kind::Edge && std::abs(p.t - b.t) < 1e-15);
    };
    SurfacePoint p;
    const auto usable = [&](const SurfacePoint& x) { return removable || (!same_vertex(x, a) && !same_vertex(x, c)); };
    // The over-relaxed step first.
    if (!candidate(0, p)) {
      free_ = true;  // already at its target
      return false;
    }
    bool envelope_held = true;
    if (usable(p)) {
      if (try_point(q, p, a, c)) {
        free_ = cand_.size() == 1 && cand_[0].kind == SurfacePoint::Kind::Edge;
        return true;
      }
      envelope_held = !refused_by_turning_;
    }
    // Refused for the turning only (the overshoot raises it): the full step, which moves the point
    // onto the chord and cannot raise it (docs/curve_smoothing.md, "Monotone decrease"), then its
    // halvings. Refused by the envelope: first the least step (1/128), so that a point the envelope
    // holds, which no step towards its target keeps inside, costs two tests rather than eight (a
    // fifth of all tests on the benchmark's sphere); then the half step and its halvings, the first
    // that fits, else the least.
    bool least_fits = false;
    if (envelope_held) {
      if (candidate(8, p) && usable(p)) {  // else no test of the least step: the others are tried in turn
        if (!try_point(q, p, a, c)) return false;
        least_fits = true;
        least_ = cand_;
      }
    }
    for (int k = envelope_held ? 2 : 1; k <= (envelope_held ? 7 : 8); ++k) {
      if (!candidate(k, p)) return false;
      if (!usable(p)) continue;
      if (try_point(q, p, a, c)) {
        // Free: neither the envelope nor the turning held it back from its target (the coarse step may
        // move it with its stretch).
        free_ = k == 1 && !envelope_held && cand_.size() == 1 && cand_[0].kind == SurfacePoint::Kind::Edge;
        return true;
      }
    }
    if (!least_fits) return false;
    cand_ = least_;
    return true;
  }

  // Step S2 for the vertex point b = w = q.at(m): the chord on the side of w where the neighbours make
  // an angle under pi, left in cand_; false when there is none, it passes within the snap margin of w,
  // or no scale of it is acceptable.
  bool split_vertex(const State& q) {
    const long m = static_cast<long>(q.out.size());
    return split_vertex(q, q.at(m - 1), q.at(m).v0, q.at(m + 1), 1);
  }
  // The same for the r points at m replaced by the split of vertex w between a and c.
  bool split_vertex(const State& q, const SurfacePoint& a, int w, const SurfacePoint& c, size_t r) {
    const VertexFan fan = vertex_fan(g_, w);
    if (fan.face.empty()) return false;
    faces_of(g_, a, fa_);
    faces_of(g_, c, fc_);
    const double pa = fan_position(mesh_, w, fan, position(mesh_, a), fa_),
                 pc = fan_position(mesh_, w, fan, position(mesh_, c), fc_);
    if (std::isnan(pa) || std::isnan(pc)) return false;
    const bool ccw = wedge_angle(fan, pa, pc, true) <= wedge_angle(fan, pa, pc, false);
    const double alpha = wedge_angle(fan, pa, pc, ccw);
    if (!(alpha < M_PI - 1e-9)) return false;
    spokes_.clear();
    for (size_t j = 0; j < fan.spoke.size(); ++j) {
      const double phi = j < fan.cum.size() ? fan.cum[j] : fan.total;
      const double beta = wedge_angle(fan, pa, phi, ccw);
      if (beta > 1e-12 && beta < alpha - 1e-12) spokes_.push_back({beta, fan.spoke[j]});
    }
    if (spokes_.empty()) return false;
    std::sort(spokes_.begin(), spokes_.end());
    const Eigen::Vector3d W = mesh_.V.row(w);
    const Eigen::Vector2d A2((position(mesh_, a) - W).norm(), 0),
        C2 = (position(mesh_, c) - W).norm() * Eigen::Vector2d(std::cos(alpha), std::sin(alpha));
    const Eigen::Vector2d AC = C2 - A2;
    r_.clear();
    double s_min = 0;
    for (const auto& [beta, u] : spokes_) {
      const double r = cross2(A2, AC) / cross2(Eigen::Vector2d(std::cos(beta), std::sin(beta)), AC);
      const double len = (mesh_.V.row(u).transpose() - W).norm();
      if (!(r > 0) || !(len > 0)) return false;
      r_.push_back(r / len);  // the spoke parameter at s = 1
      s_min = std::max(s_min, o_.snap / r_.back());
    }
    const double s_top = 1 - o_.balance;
    if (!(s_min <= s_top)) return false;
    for (int k = 0; k < 8; ++k) {
      const double s = s_min + (s_top - s_min) / static_cast<double>(1 << k);
      cand_.clear();
      // Where the chord leaves the fan (beyond a spoke's end) its point stops at the margin.
      for (size_t j = 0; j < spokes_.size(); ++j)
        cand_.push_back(SurfacePoint::on_edge(w, spokes_[j].second, std::min(s * r_[j], 1 - o_.snap)));
      if (acceptable(q, r)) return true;
    }
    return false;
  }

  // One Gauss-Seidel sweep of steps M, C, S2 and S1 over the points that may move: those that moved in
  // the last sweep or next to one (`dirty`, one flag per point of cur; updated to the new curve). Every
  // step taken keeps the curve's segments in the envelope.
  // src_ (after a sweep): for each point of the new curve the index in cur of the identical point, -1
  // for a point that moved or is new.
  std::vector<SurfacePoint> sweep(const std::vector<SurfacePoint>& cur, bool closed, std::vector<char>& dirty) {
    ++sweep_id_;
    src_.clear();
    free_out_.clear();
    const size_t n = cur.size(), min_count = closed ? 3 : 2;
    std::vector<SurfacePoint> out;
    std::vector<char> od;
    out.reserve(n + 16);
    od.reserve(n + 16);
    // The end of its edge an edge point is near (within kNear of the edge's length; -1: none).
    // (checked sweeps; in free sweeps within the snap margin, the free iteration's C).
    const double near = checked_ ? kNear : o_.snap * (1 + 1e-9);
    const auto near_vertex = [&](const SurfacePoint& p) {
      if (p.kind != SurfacePoint::Kind::Edge) return -1;
      if (p.t <= near) return p.v0;
      if (p.t >= 1 - near) return p.v1;
      return -1;
    };
    bool changed = false;  // the last point handled moved, split, merged or was removed
    size_t at_i = 0;       // the index in cur of the point being handled
    const auto emit = [&](const SurfacePoint& p, bool moved, bool free = false) {
      out.push_back(p);
      free_out_.push_back(free);
      src_.push_back(&p == &cur[at_i] ? static_cast<int>(at_i) : -1);
      od.push_back(moved || changed);
      changed = moved;
    };
    const auto emit_cand = [&] {
      if (cand_.empty()) {
        if (!od.empty()) od.back() = 1;
        changed = true;
        return;
      }
      if (!od.empty()) od.back() = 1;
      for (const SurfacePoint& p : cand_) {
        out.push_back(p);
        free_out_.push_back(0);
        src_.push_back(-1);
        od.push_back(1);
      }
      changed = true;
    };
    for (size_t i = 0; i < n; ++i) {
      const SurfacePoint& b = cur[i];
      at_i = i;
      if (!closed && (i == 0 || i + 1 == n)) {
        emit(b, false);
        continue;
      }
      const bool next_dirty = i + 1 < n ? dirty[i + 1] : (od.empty() ? dirty[0] : od[0]);
      if (!(dirty[i] || changed || next_dirty || dirty[(i + n - 1) % n])) {
        emit(b, false);
        continue;
      }
      const State q{cur, out, i, closed};
      const long m = static_cast<long>(out.size());
      const SurfacePoint a = q.at(m - 1);
      const size_t remaining = out.size() + (n - i - 1);
      // C, the passing of a vertex: an edge point near an end w of its edge (within kNear of the
      // edge) and the points after it on edges of w (the curve's run through w's star) are replaced
      // by S2's split of w between the run's neighbours (the chord in the unfolded fan of the side
      // under pi) when that is acceptable, else by w itself. One move, so a curve hugging a vertex
      // (points creeping towards it along its edges, the chord always just beyond) passes it.
      const int w = near_vertex(b);
      if (w >= 0) {
        size_t j = i + 1;
        const size_t end = closed ? n : n - 1;
        if (checked_)
          while (j < end && cur[j].kind == SurfacePoint::Kind::Edge && (cur[j].v0 == w || cur[j].v1 == w)) ++j;
        else
          while (j < end && near_vertex(cur[j]) == w) ++j;
        const SurfacePoint vw = SurfacePoint::at_vertex(w);
        const SurfacePoint& c = q.at(m + static_cast<long>(j - i));
        if (!same_vertex(a, vw) && !same_vertex(c, vw) && out.size() + 1 + (n - j) >= min_count) {
          const bool split = checked_ && split_vertex(q, a, w, c, j - i);
          if (!split) cand_.assign(1, vw);
          if (split || acceptable(q, j - i)) {
            emit_cand();
            i = j - 1;
            continue;
          }
        }
      }
      const SurfacePoint c = q.at(m + 1);
      if (remaining >= min_count && same_vertex(a, b)) {  // a repeated point
        cand_.clear();
        if (!checked_ || !raises_turning(q, 1)) {
          emit_cand();
          continue;
        }
      }
      if (remaining >= min_count && share_face(g_, a, b, c)) {  // M
        cand_.clear();
        if (acceptable(q, 1)) {
          emit_cand();
          continue;
        }
      }
      if (b.kind == SurfacePoint::Kind::Edge) {
        if (move_edge(q)) {
          if (cand_.size() == 1 && cand_[0].kind == b.kind && cand_[0].v0 == b.v0 && cand_[0].v1 == b.v1 &&
              std::abs(cand_[0].t - b.t) <= kStill) {
            emit(cand_[0], false, free_);
          } else if (cand_.size() == 1) {
            emit(cand_[0], true, free_);
          } else {
            emit_cand();
          }
        } else {
          emit(b, false, free_);
        }
      } else if (b.kind == SurfacePoint::Kind::Vertex && split_vertex(q)) {
        emit_cand();
      } else {
        emit(b, false);
      }
    }
    if (closed) {
      if (changed && !od.empty()) od[0] = 1;
      while (out.size() > 3 && same_vertex(out.back(), out.front())) {
        out.pop_back();
        src_.pop_back();
        free_out_.pop_back();
        od.pop_back();
        od[0] = 1;
      }
    }
    dirty = std::move(od);
    return out;
  }

  // The sum of the turning terms of the points lo..hi of pts (indices mod n, at most n of them; the
  // ends of an open curve count 0). NaN when `strict` and a term is undefined.
  double range_sum(const std::vector<SurfacePoint>& pts, bool closed, size_t lo, size_t hi, bool strict) const {
    const size_t n = pts.size();
    double sum = 0;
    for (size_t s = 0, count = std::min(hi - lo + 1, n); s < count; ++s) {
      const size_t k = (lo + s) % n;
      if (!closed && (k == 0 || k + 1 == n)) continue;
      const double t = turning_at(g_, pts[(k + n - 1) % n], pts[k], pts[(k + 1) % n]);
      if (std::isnan(t)) {
        if (strict) return NAN;
        continue;
      }
      sum += t;
    }
    return sum;
  }

  // The length of the segments from point lo to point hi of pts (indices mod n).
  double range_length(const std::vector<SurfacePoint>& pts, size_t lo, size_t hi) const {
    const size_t n = pts.size();
    double l = 0;
    for (size_t k = lo, count = std::min(hi - lo, n); k < lo + count; ++k)
      l += (position(mesh_, pts[(k + 1) % n]) - position(mesh_, pts[k % n])).norm();
    return l;
  }

  // Applies `swap` (a change of the points strictly between lo and hi, undone by calling it again)
  // when it does not raise the turning of the points lo..hi, the only terms it changes (as lowers
  // decides); says whether it was kept.
  template <class Swap>
  bool keeps_turning(std::vector<SurfacePoint>& pts, bool closed, size_t lo, size_t hi, const Swap& swap) const {
    const double before = range_sum(pts, closed, lo, hi, false), l0 = range_length(pts, lo, hi);
    swap();
    const double after = range_sum(pts, closed, lo, hi, true), l1 = range_length(pts, lo, hi);
    if (lowers(before, after, l0, l1, std::min(hi - lo + 1, pts.size()))) return true;
    swap();
    return false;
  }

  // The coarse step (docs/curve_smoothing.md, "The coarse step"): every stretch of free edge points
  // of the last sweep (those whose over-relaxed S1 step the envelope did not hold) between two held
  // points is moved at once to the fixed point of S1 on it (stretch_fixpoint) when all its segments
  // stay in the envelope; else its point farthest from the initial curve is held too and the two
  // halves are solved. Where the straight stretch would pass beyond an end of some point's edge, the
  // point carried farthest out goes to that end's snap margin (if its segments allow) and is held
  // there for the two halves. Updates dirty and src_ for the points it moves; returns how many moved.
  int coarse(std::vector<SurfacePoint>& pts, bool closed, std::vector<char>& dirty) {
    const size_t n = pts.size();
    if (free_out_.size() != n || dirty.size() != n || n < 4) return 0;
    std::vector<size_t> anchors;
    for (size_t i = 0; i < n; ++i)
      if (!free_out_[i] || pts[i].kind != SurfacePoint::Kind::Edge || (!closed && (i == 0 || i + 1 == n)))
        anchors.push_back(i);
    if (anchors.empty()) anchors.push_back(0);
    int moved = 0;
    std::vector<std::pair<size_t, size_t>> todo;  // (a, b): anchors, b > a, indices mod n
    for (size_t k = 0; k < anchors.size(); ++k) {
      if (!closed && k + 1 == anchors.size()) break;
      const size_t a = anchors[k], b = k + 1 < anchors.size() ? anchors[k + 1] : anchors[0] + n;
      if (b - a >= 3) todo.emplace_back(a, b);
    }
    std::vector<SurfacePoint> stretch;
    std::vector<double> ta, t_new;
    while (!todo.empty()) {
      const auto [a, b] = todo.back();
      todo.pop_back();
      stretch.clear();
      for (size_t i = a; i <= b; ++i) stretch.push_back(pts[i % n]);
      const size_t m = stretch.size() - 2;
      ta.clear();
      if (o_.balance > 0)
        for (size_t i = 1; i <= m; ++i) {
          const SurfacePoint& p = stretch[i];
          const Eigen::Vector3d P0 = mesh_.V.row(p.v0), P1 = mesh_.V.row(p.v1);
          const double L2 = (P1 - P0).squaredNorm();
          const Eigen::Vector3d near = dist_.nearest(position(mesh_, p)).point;
          ta.push_back(std::clamp((near - P0).dot(P1 - P0) / L2, 0.0, 1.0));
        }
      const std::optional<std::vector<double>> t = stretch_fixpoint(g_, stretch, o_.balance, ta);
      if (!t) continue;
      // The point that the straight stretch would carry farthest beyond an end of its edge.
      size_t worst = 0;
      double over = 0;
      for (size_t i = 0; i < m; ++i) {
        const double v = std::max(o_.snap - (*t)[i], (*t)[i] - (1 - o_.snap));
        if (v > over) over = v, worst = i + 1;
      }
      if (worst > 0) {
        // That point goes to the snap margin of the end it would pass (C and S2 take it over the
        // vertex in the next sweep), when its two segments stay in the envelope; the halves are
        // solved with it held there.
        const size_t k = (a + worst) % n;
        SurfacePoint p = pts[k];
        p.t = std::clamp((*t)[worst - 1], o_.snap, 1 - o_.snap);
        if (std::abs(p.t - pts[k].t) > kStill && inside(pts[(k + n - 1) % n], p) && inside(p, pts[(k + 1) % n]) &&
            (checked_ ? keeps_turning(pts, closed, k + n - 1, k + n + 1, [&] { std::swap(pts[k], p); })
                      : (std::swap(pts[k], p), true))) {
          src_[k] = -1;
          dirty[k] = dirty[(k + n - 1) % n] = dirty[(k + 1) % n] = 1;
          ++moved;
        }
        if (worst >= 3) todo.emplace_back(a, a + worst);
        if (b - (a + worst) >= 3) todo.emplace_back(a + worst, b);
        continue;
      }
      double change = 0;
      for (size_t i = 0; i < m; ++i) change = std::max(change, std::abs((*t)[i] - stretch[i + 1].t));
      if (!(change > kStill)) continue;
      // The whole way when every segment stays in the envelope; else the point of the solved
      // stretch farthest from the initial curve is held (where it is) and the two halves solved.
      t_new = *t;
      bool ok = true;
      {
        SurfacePoint prev = stretch[0];
        for (size_t i = 1; i <= m + 1 && ok; ++i) {
          SurfacePoint p = stretch[i];
          if (i <= m) p.t = t_new[i - 1];
          ok = inside(prev, p);
          prev = p;
        }
      }
      if (!ok) {
        size_t far = 0;
        double far_d = -1;
        for (size_t i = 1; i <= m; ++i) {
          SurfacePoint p = stretch[i];
          p.t = t_new[i - 1];
          const double d = deviation(position(mesh_, p));
          if (d > far_d) far_d = d, far = i;
        }
        if (far >= 3) todo.emplace_back(a, a + far);
        if (b - (a + far) >= 3) todo.emplace_back(a + far, b);
        continue;
      }
      // Checked: taken only when the turning of the anchors and the stretch does not rise (for
      // balance 0 the straight stretch cannot raise it when the directions of the segments it
      // replaces span less than pi).
      const auto swap_stretch = [&] {
        for (size_t i = 1; i <= m; ++i) std::swap(pts[(a + i) % n].t, t_new[i - 1]);
      };
      if (checked_) {
        if (!keeps_turning(pts, closed, a, b, swap_stretch)) continue;
      } else {  // the free iteration moves only the points that change by more than kStill
        for (size_t i = 1; i <= m; ++i)
          if (std::abs(pts[(a + i) % n].t - t_new[i - 1]) > kStill) std::swap(pts[(a + i) % n].t, t_new[i - 1]);
      }
      for (size_t i = 1; i <= m; ++i) {
        const size_t k = (a + i) % n;
        if (pts[k].t == t_new[i - 1]) continue;  // t_new: the parameters before
        src_[k] = -1;                            // its turning term is computed again
        if (std::abs(pts[k].t - t_new[i - 1]) <= kStill) continue;
        dirty[k] = dirty[(k + n - 1) % n] = dirty[(k + 1) % n] = 1;
        ++moved;
      }
    }
    return moved;
  }

 private:
  const MeshGraph& g_;
  const TriMesh& mesh_;
  const SmoothCurveOptions& o_;
  const bool checked_;  // every step is taken only when it does not raise the turning (not `free`)
  PolylineDistance dist_;
  int hint_ = -1;  // the initial segment of the last envelope query (the sweep walks along the curve)

 public:
  std::vector<int> src_;

 private:
  std::vector<SurfacePoint> cand_, least_;  // least_: the least step's candidate
  bool free_ = false;                       // move_edge: the over-relaxed step was taken (or none was needed)
  std::vector<char> free_out_;              // sweep: per point of its result, whether it moved freely
  std::vector<int> fa_, fc_;
  bool refused_by_turning_ = false;  // acceptable: the envelope allowed the step, the turning did not
  long sweep_id_ = 0;
  std::array<long, 4> before_key_{-1, -1, -1, -1};  // raises_turning: the step before_sum_ belongs to
  double before_sum_ = 0, before_length_ = 0;
  std::vector<SurfacePoint> seq_;
  std::vector<std::pair<double, int>> spokes_;
  std::vector<double> r_;
};

// The total turning of `points` (as surface_curve_turning, the same sum of the same terms), the term
// of a point whose neighbours and itself are those of point src[k] of the last curve (n_old points,
// turning T_old) taken from T_old; T becomes this curve's terms.
double total_turning(const MeshGraph& g, const std::vector<SurfacePoint>& pts, bool closed,
                     const Eigen::VectorXd& T_old, const std::vector<int>& src, Eigen::VectorXd& T) {
  const int n = static_cast<int>(pts.size()), n_old = static_cast<int>(T_old.size());
  T = Eigen::VectorXd::Zero(n);
  const bool reuse = static_cast<int>(src.size()) == n && n_old > 0;
  for (int i = 0; i < n; ++i) {
    const bool end = !closed && (i == 0 || i == n - 1);
    if (end || n < 3) continue;
    const int ip = (i + n - 1) % n, in = (i + 1) % n;
    if (reuse) {
      const int s = src[static_cast<size_t>(i)], sp = src[static_cast<size_t>(ip)], sn = src[static_cast<size_t>(in)];
      if (s >= 0 && sp == (closed ? (s + n_old - 1) % n_old : s - 1) && sn == (closed ? (s + 1) % n_old : s + 1)) {
        T(i) = T_old(s);
        continue;
      }
    }
    const double t =
        turning_at(g, pts[static_cast<size_t>(ip)], pts[static_cast<size_t>(i)], pts[static_cast<size_t>(in)]);
    T(i) = std::isnan(t) ? 0.0 : t;
  }
  return T.sum();
}

// The length of the polyline through the points, as surface_curve_turning sums it.
double curve_length(const TriMesh& mesh, const std::vector<SurfacePoint>& pts, bool closed) {
  const size_t n = pts.size();
  double L = 0;
  for (size_t i = 0; i < n; ++i)
    if (i + 1 < n || closed) L += (position(mesh, pts[(i + 1) % n]) - position(mesh, pts[i])).norm();
  return L;
}

void check_options(const SmoothCurveOptions& o) {
  if (!(o.max_deviation > 0) || !std::isfinite(o.max_deviation))
    throw InvalidInput(error_message("max_deviation", "must be a positive number of mm"));
  if (!(o.balance >= 0 && o.balance < 1)) throw InvalidInput(error_message("balance", "must be in [0, 1)"));
  if (o.max_iterations < 1) throw InvalidInput(error_message("max_iterations", "must be at least 1"));
  if (!(o.min_decrease >= 0) || !std::isfinite(o.min_decrease))
    throw InvalidInput(error_message("min_decrease", "must be >= 0"));
  if (!(o.target_mean_abs_kg >= 0) || !std::isfinite(o.target_mean_abs_kg))
    throw InvalidInput(error_message("target_mean_abs_kg", "must be >= 0"));
  if (!(o.snap > 0 && o.snap < 0.5)) throw InvalidInput(error_message("snap", "must be in (0, 0.5)"));
  if (o.monotone && o.free) throw InvalidInput(error_message("monotone, free", "choose one"));
}

}  // namespace

SmoothCurveResult smooth_surface_curve(const MeshGraph& g, const SurfaceCurve& initial,
                                       const SmoothCurveOptions& opts) {
  check_options(opts);
  const TriMesh& mesh = *g.mesh;
  check_surface_curves(mesh, SurfaceCurveSet{mesh.num_vertices(), {initial}}, "curve");
  const MatrixX3d X0 = positions(mesh, initial);
  Smoother sm(g, X0, initial.closed, opts);
  SmoothCurveResult res;
  const CurveTurning before = surface_curve_turning(g, initial);
  res.turning_before = before.total;
  res.bending_before = before.bending;
  res.mean_kg_before = before.mean_abs_kg;
  res.length_before = before.length;

  // Points near an end of their edge go to that vertex, so every edge point keeps the snap margin.
  std::vector<SurfacePoint> cur;
  const size_t n0 = initial.points.size();
  bool snapped = false;  // some point was snapped or dropped
  for (size_t i = 0; i < n0; ++i) {
    SurfacePoint p = initial.points[i];
    const bool end = !initial.closed && (i == 0 || i + 1 == n0);
    if (!end && p.kind == SurfacePoint::Kind::Edge && (p.t < opts.snap || p.t > 1 - opts.snap)) {
      // Snapped only where both segments to its neighbours stay in the envelope.
      const SurfacePoint v = SurfacePoint::at_vertex(p.t < 0.5 ? p.v0 : p.v1);
      const SurfacePoint& before = cur.empty() ? initial.points[n0 - 1] : cur.back();
      const SurfacePoint& after = initial.points[(i + 1) % n0];
      if (sm.inside(before, v) && sm.inside(v, after)) p = v, snapped = true;
    }
    if (!cur.empty() && same_vertex(cur.back(), p)) {
      snapped = true;
      continue;
    }
    cur.push_back(p);
  }
  if (initial.closed)
    while (cur.size() > 3 && same_vertex(cur.back(), cur.front())) cur.pop_back(), snapped = true;
  if (cur.size() < (initial.closed ? 3u : 2u)) cur = initial.points, snapped = false;

  SurfaceCurve work = initial;
  work.points = cur;
  // The turning of each point (the input's when nothing was snapped).
  Eigen::VectorXd T = snapped ? surface_curve_turning(g, work).turning : before.turning, T_next;
  const double t_prev = T.sum();
  res.turning_history.push_back(t_prev);
  // Every step is taken only when it does not raise the total turning, so the history does not rise
  // but by rounding (with `free`: every sweep is taken). A step is a compound step (up to lookahead
  // free sweeps, the first whose total does not exceed the last step's; with `monotone` one free
  // sweep) or, when none of them does, a checked sweep from the last step's curve, every step of
  // which keeps the turning. The sweep returned is the one of least turning: the last, or where the
  // last steps only moved the turning by rounding, one of them within that rounding.
  res.stop = SmoothStop::iteration_limit;
  SurfaceCurve best = work;
  double best_t = t_prev;
  int since = 0, best_it = 0;
  std::vector<char> dirty(work.points.size(), 1);
  SmoothCurveOptions free_opts = opts;
  free_opts.monotone = false;
  free_opts.free = true;
  std::optional<Smoother> free_sm;
  if (!opts.free) free_sm.emplace(g, X0, initial.closed, free_opts);
  const int max_lookahead = opts.monotone ? 1 : kLookahead;
  int lookahead = max_lookahead;
  // The free sweeps' curve, its flags and turning terms; pos: the index of the last step's curve on
  // the free sweeps' path (the sweep count that starts the coarse step: the free iteration's, as long
  // as no window of free sweeps failed).
  std::vector<SurfacePoint> trial;
  std::vector<char> trial_dirty;
  Eigen::VectorXd T_trial;
  int pos = 0;
  double t_last = t_prev;
  for (int it = 1; it <= opts.max_iterations; ++it) {
    double total = INFINITY;
    int spent = 0;  // sweeps run for this step
    if (free_sm) {
      trial = work.points;
      trial_dirty = dirty;
      T_trial = T;
      for (int k = 1; k <= lookahead; ++k) {
        std::vector<SurfacePoint> next = free_sm->sweep(trial, initial.closed, trial_dirty);
        if (pos + k >= kCoarseFrom) free_sm->coarse(next, initial.closed, trial_dirty);
        const double t = total_turning(g, next, initial.closed, T_trial, free_sm->src_, T_next);
        ++spent;
        trial.swap(next);
        std::swap(T_trial, T_next);
        if (t <= t_last) {
          work.points.swap(trial);
          dirty.swap(trial_dirty);
          std::swap(T, T_trial);
          total = t;
          pos += k;
          res.free_sweeps += k;
          if (k > 1) ++res.compound_steps;
          lookahead = max_lookahead;
          break;
        }
        if (std::none_of(trial_dirty.begin(), trial_dirty.end(), [](char d) { return d != 0; })) break;
      }
      if (!(total <= t_last)) {
        res.discarded_sweeps += spent;
        lookahead = std::min(max_lookahead, std::max(kLookaheadLeast, lookahead / 2));
      }
    }
    if (!(total <= t_last)) {
      work.points = sm.sweep(work.points, initial.closed, dirty);
      if (pos + 1 >= kCoarseFrom) sm.coarse(work.points, initial.closed, dirty);
      // Only the terms of points that moved or whose neighbours did are computed again.
      total = total_turning(g, work.points, initial.closed, T, sm.src_, T_next);
      std::swap(T, T_next);
      ++pos;
      ++spent;
      if (!opts.free) ++res.checked_sweeps;
    }
    res.sweeps += spent;
    t_last = total;
    res.turning_history.push_back(total);
    if (total < best_t - opts.min_decrease * res.turning_history[0])
      since = 0;
    else
      since += opts.monotone ? 1 : spent;
    if (total < best_t || (!opts.free && total == best_t)) best = work, best_t = total, best_it = it;
    const auto mean_abs_kg = [&] {
      const double L = curve_length(mesh, work.points, initial.closed);
      return L > 0 ? total / L : 0.0;
    };
    if (opts.target_mean_abs_kg > 0 && mean_abs_kg() <= opts.target_mean_abs_kg) {
      best = work, best_t = total, best_it = it;
      res.stop = SmoothStop::target_reached;
      break;
    }
    const bool still = std::none_of(dirty.begin(), dirty.end(), [](char d) { return d != 0; });
    if (still || (opts.min_decrease > 0 && since >= kPatience)) {
      res.stop = SmoothStop::converged;
      break;
    }
  }
  res.iterations = static_cast<int>(res.turning_history.size()) - 1;
  res.best_iteration = best_it;
  res.curve = std::move(best);
  // The self-check of the monotone decrease: a rise beyond rounding would be a defect of the steps.
  double rise = 0;
  int rise_at = 0;
  for (size_t k = 1; k < res.turning_history.size(); ++k)
    if (res.turning_history[k] - res.turning_history[k - 1] > rise)
      rise = res.turning_history[k] - res.turning_history[k - 1], rise_at = static_cast<int>(k);
  const CurveTurning after = surface_curve_turning(g, res.curve);
  res.turning_after = after.total;
  res.bending_after = after.bending;
  res.mean_kg_after = after.mean_abs_kg;
  res.length_after = after.length;
  const size_t nr = res.curve.points.size();
  std::vector<double> e(nr);  // each point's distance from the initial curve
  for (size_t i = 0; i < nr; ++i) {
    e[i] = sm.deviation(position(mesh, res.curve.points[i]));
    res.max_deviation = std::max(res.max_deviation, e[i]);
  }
  for (size_t i = 0; i + 1 < nr || (res.curve.closed && i < nr); ++i) {
    const size_t j = (i + 1) % nr;
    res.max_segment_deviation =
        std::max(res.max_segment_deviation, sm.segment_deviation(res.curve.points[i], res.curve.points[j], e[i], e[j]));
  }

  char buf[160];
  try {
    check_surface_curves(mesh, SurfaceCurveSet{mesh.num_vertices(), {res.curve}}, "smoothed curve");
  } catch (const InvalidInput& e) {
    res.problems.push_back(std::string("left the surface: ") + e.what());
  }
  if (res.max_deviation > opts.max_deviation * (1 + 1e-9)) {
    std::snprintf(buf, sizeof buf, "a point is %.6g mm from the initial curve, beyond max_deviation %.6g mm",
                  res.max_deviation, opts.max_deviation);
    res.problems.push_back(buf);
  }
  if (res.max_segment_deviation > opts.max_deviation * (1 + 1e-9)) {
    std::snprintf(buf, sizeof buf, "a segment passes %.6g mm from the initial curve, beyond max_deviation %.6g mm",
                  res.max_segment_deviation, opts.max_deviation);
    res.problems.push_back(buf);
  }
  if (!opts.free && rise > kTurningRiseAllowed * res.turning_history[0]) {
    std::snprintf(buf, sizeof buf, "the total turning rose by %.3g rad in sweep %d (beyond rounding)", rise, rise_at);
    res.problems.push_back(buf);
  }
  if (res.stop == SmoothStop::iteration_limit) {
    std::snprintf(buf, sizeof buf, "stopped at the iteration limit (%d) while the turning still fell",
                  opts.max_iterations);
    res.problems.push_back(buf);
  }
  return res;
}

}  // namespace unfurl
