#include "core/flatten/mesh/mesh_growth.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/analysis/affine_distortion.h"
#include "core/error.h"
#include "core/flatten/grid/angle_preserver.h"
#include "core/flatten/mesh/mesh_parallels.h"
#include "core/geometry/cross2.h"
#include "core/geometry/flat_triangles_meet.h"

namespace unfurl {

namespace {

constexpr double kMaxStretch = 0.5;  // a face whose flat edge is off by more than half is refused
constexpr int kNoRing = std::numeric_limits<int>::max();

using Tri = FlatTriangle;

std::uint64_t key(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) | static_cast<std::uint32_t>(b);
}

// Whether one of p's sides separates p from q (separating axis theorem for convex polygons).
bool separated(const Tri& p, const Tri& q) {
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector2d e = p[static_cast<size_t>((k + 1) % 3)] - p[static_cast<size_t>(k)];
    const Eigen::Vector2d n(-e.y(), e.x());
    double p0 = INFINITY, p1 = -INFINITY, q0 = INFINITY, q1 = -INFINITY;
    for (int j = 0; j < 3; ++j) {
      const double a = n.dot(p[static_cast<size_t>(j)]), b = n.dot(q[static_cast<size_t>(j)]);
      p0 = std::min(p0, a), p1 = std::max(p1, a), q0 = std::min(q0, b), q1 = std::max(q1, b);
    }
    if (p1 < q0 || q1 < p0) return true;
  }
  return false;
}

class Grower {
 public:
  Grower(const MeshGraph& g, const std::vector<int>& curve, const std::vector<unsigned char>& free_face,
         const GrowOptions& opts, const ParallelsMaker& parallels)
      : g_(g), m_(*g.mesh), c_(curve), free_(free_face), opts_(opts), parallels_(parallels) {}

  MeshPiece run();

 private:
  struct Commit {
    int f;
    int placed;                                                 // vertex placed with the face, or -1
    std::vector<std::pair<std::uint64_t, signed char>> erased;  // boundary half-edges glued
    std::vector<std::uint64_t> inserted;
  };

  bool is_free(int f) const { return f >= 0 && free_[static_cast<size_t>(f)] && !in_piece_[static_cast<size_t>(f)]; }
  int ring_of(int f) const;
  double dmax(int f) const;
  Tri flat(int f) const;
  bool face_ok(int f) const;
  // Whether the flat edge x-y is within `limit` (relative) of its 3D length (always, for a 3D length 0).
  bool edge_within(int x, int y, double limit) const;
  std::vector<std::pair<int, int>> cells_of(int f) const;
  void commit(int f, int side, int placed);
  void rollback(size_t to);
  // unfold: place by unfolding only, and refuse a face closing a fan whose new edge is off by more
  // than `close_limit` (relative).
  bool try_add(int f, int side, bool unfold, double close_limit);
  bool transversal(int v, Eigen::Vector2d& out) const;
  // Faces of log_ kept as one disc: the largest edge-connected part, each vertex in one fan.
  std::vector<unsigned char> disc_faces() const;
  // Grows ring k on `side` (by unfolding only when `unfold`, see try_add); returns whether it was kept and
  // the ring's metric (NaN when it added nothing).
  std::pair<bool, double> stage(int side, int k, bool force, bool unfold = false);

  const MeshGraph& g_;
  const TriMesh& m_;
  std::vector<int> c_;
  const std::vector<unsigned char>& free_;
  GrowOptions opts_;
  const ParallelsMaker& parallels_;
  bool closed_ = false;
  std::vector<int> hop_, parent_, curve_pos_;
  std::vector<double> d_;
  std::vector<unsigned char> placed_, in_piece_;
  MatrixX2d P_;
  std::unordered_map<std::uint64_t, signed char> B_;  // boundary half-edges of the piece, tagged by side
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;
  double cell_ = 1;
  std::vector<Commit> log_;
  std::vector<int> face_ring_;  // per log_ entry
  mutable std::vector<int> stamp_;
  mutable int stamp_now_ = 0;
};

int Grower::ring_of(int f) const {
  int r = 1;
  for (int k = 0; k < 3; ++k) {
    const int h = hop_[static_cast<size_t>(m_.F(f, k))];
    if (h < 0) return kNoRing;
    r = std::max(r, h);
  }
  return r;
}

double Grower::dmax(int f) const {
  double d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, d_[static_cast<size_t>(m_.F(f, k))]);
  return d;
}

Tri Grower::flat(int f) const {
  return {P_.row(m_.F(f, 0)).transpose(), P_.row(m_.F(f, 1)).transpose(), P_.row(m_.F(f, 2)).transpose()};
}

std::vector<std::pair<int, int>> Grower::cells_of(int f) const {
  const Tri t = flat(f);
  Eigen::Vector2d lo = t[0], hi = t[0];
  for (const auto& p : t) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  std::vector<std::pair<int, int>> out;
  const int x0 = static_cast<int>(std::floor(lo.x() / cell_)), x1 = static_cast<int>(std::floor(hi.x() / cell_));
  const int y0 = static_cast<int>(std::floor(lo.y() / cell_)), y1 = static_cast<int>(std::floor(hi.y() / cell_));
  for (int x = x0; x <= x1; ++x)
    for (int y = y0; y <= y1; ++y) out.push_back({x, y});
  return out;
}

bool Grower::face_ok(int f) const {
  const Tri t = flat(f);
  double l2 = 0;
  for (int k = 0; k < 3; ++k) {
    const int a = m_.F(f, k), b = m_.F(f, (k + 1) % 3);
    const double l3 = (m_.V.row(a) - m_.V.row(b)).norm(),
                 lf = (t[static_cast<size_t>((k + 1) % 3)] - t[static_cast<size_t>(k)]).norm();
    l2 = std::max(l2, l3 * l3);
    if (l3 > 0 && !(std::abs(lf - l3) <= kMaxStretch * l3)) return false;
  }
  const double A2 = cross2(t[1] - t[0], t[2] - t[0]), A3 = 2 * g_.area[static_cast<size_t>(f)];
  const bool degenerate = !(A3 > 1e-12 * l2);
  if (degenerate) return A2 >= -1e-12 * l2;
  if (!(A2 > 1e-8 * A3)) return false;
  if (Eigen::Matrix2d J; triangle_affine_map(m_.V.row(m_.F(f, 0)).transpose(), m_.V.row(m_.F(f, 1)).transpose(),
                                             m_.V.row(m_.F(f, 2)).transpose(), t[0], t[1], t[2], J)) {
    const Svd2 sv = svd2(J);  // d_p = s1, d_q = |s2| (A2 > 0 above: not mirrored)
    if (!(std::max(sv.s1, 1 / std::abs(sv.s2)) <= opts_.max_face_isometric)) return false;
  }
  const std::array<int, 3> ti{m_.F(f, 0), m_.F(f, 1), m_.F(f, 2)};
  ++stamp_now_;
  for (const auto& [x, y] : cells_of(f)) {
    const auto it = cells_.find(key(x, y));
    if (it == cells_.end()) continue;
    for (int o : it->second) {
      if (stamp_[static_cast<size_t>(o)] == stamp_now_) continue;
      stamp_[static_cast<size_t>(o)] = stamp_now_;
      const Tri to = flat(o);
      if (separated(t, to) || separated(to, t)) continue;
      if (flat_triangles_meet(t, ti, to, {m_.F(o, 0), m_.F(o, 1), m_.F(o, 2)})) return false;
    }
  }
  return true;
}

bool Grower::edge_within(int x, int y, double limit) const {
  const double l3 = (m_.V.row(x) - m_.V.row(y)).norm();
  return !(l3 > 0) || std::abs((P_.row(x) - P_.row(y)).norm() - l3) <= limit * l3;
}

void Grower::commit(int f, int side, int placed) {
  Commit c{f, placed, {}, {}};
  for (int k = 0; k < 3; ++k) {
    const int a = m_.F(f, k), b = m_.F(f, (k + 1) % 3);
    const auto it = B_.find(key(b, a));
    if (it != B_.end()) {
      c.erased.push_back(*it);
      B_.erase(it);
    } else if (B_.emplace(key(a, b), static_cast<signed char>(side)).second) {
      c.inserted.push_back(key(a, b));
    }
  }
  in_piece_[static_cast<size_t>(f)] = 1;
  for (const auto& [x, y] : cells_of(f)) cells_[key(x, y)].push_back(f);
  log_.push_back(std::move(c));
}

void Grower::rollback(size_t to) {
  while (log_.size() > to) {
    const Commit& c = log_.back();
    for (const auto& [x, y] : cells_of(c.f)) cells_[key(x, y)].pop_back();
    for (std::uint64_t k : c.inserted) B_.erase(k);
    for (const auto& e : c.erased) B_.insert(e);
    in_piece_[static_cast<size_t>(c.f)] = 0;
    if (c.placed >= 0) placed_[static_cast<size_t>(c.placed)] = 0;
    log_.pop_back();
  }
  face_ring_.resize(log_.size());
}

bool Grower::transversal(int v, Eigen::Vector2d& out) const {
  const int p = parent_[static_cast<size_t>(v)];
  if (p < 0 || !placed_[static_cast<size_t>(p)]) return false;
  int ref = -1;
  if (const int cp = curve_pos_[static_cast<size_t>(p)]; cp >= 0) {  // from the curve: the cross angle
    ref = c_[static_cast<size_t>(cp > 0 ? cp - 1 : cp + 1)];
  } else {
    ref = parent_[static_cast<size_t>(p)];
  }
  if (ref < 0 || !placed_[static_cast<size_t>(ref)]) return false;
  out = angle_preserver(m_.V.row(ref).transpose(), m_.V.row(p).transpose(), m_.V.row(v).transpose(),
                        g_.N.row(p).transpose(), P_.row(ref).transpose(), P_.row(p).transpose());
  return out.allFinite();
}

bool Grower::try_add(int f, int side, bool unfold, double close_limit) {
  int glued = 0, gk = -1;
  bool own_side = false;
  for (int k = 0; k < 3; ++k) {
    const auto it = B_.find(key(m_.F(f, (k + 1) % 3), m_.F(f, k)));
    if (it == B_.end()) continue;
    ++glued;
    gk = k;
    own_side = own_side || it->second == side;
  }
  if (!own_side) return false;
  if (glued == 2) {
    if (!face_ok(f)) return false;
    if (unfold) {  // the side that is not glued is the one new edge: its error is the face's
      for (int k = 0; k < 3; ++k) {
        const int x = m_.F(f, k), y = m_.F(f, (k + 1) % 3);
        if (!B_.count(key(y, x)) && !edge_within(x, y, close_limit)) return false;
      }
    }
    commit(f, side, -1);
    return true;
  }
  if (glued != 1) return false;
  const int a = m_.F(f, gk), b = m_.F(f, (gk + 1) % 3), v = m_.F(f, (gk + 2) % 3);
  if (placed_[static_cast<size_t>(v)]) return false;  // would close a hole: the piece stays a disc
  placed_[static_cast<size_t>(v)] = 1;
  Eigen::Vector2d p;
  if (!unfold && transversal(v, p)) {
    P_.row(v) = p.transpose();
    if (face_ok(f)) {
      commit(f, side, v);
      return true;
    }
  }
  // Unfold across a -> b, both new edge lengths kept.
  const Eigen::Vector2d Pa = P_.row(a).transpose(), Pb = P_.row(b).transpose();
  const Eigen::Vector3d Ma = m_.V.row(a).transpose(), Mb = m_.V.row(b).transpose(), Mv = m_.V.row(v).transpose();
  const double c3 = (Mb - Ma).norm(), la = (Mv - Ma).norm(), lb = (Mv - Mb).norm();
  Eigen::Vector2d e = Pb - Pa;
  e = e.norm() > 0 ? Eigen::Vector2d(e.normalized()) : Eigen::Vector2d(0, 1);
  const double x = c3 > 0 ? (la * la - lb * lb + c3 * c3) / (2 * c3) : 0;
  const double y = std::sqrt(std::max(0.0, la * la - x * x));
  P_.row(v) = (Pa + x * e + y * Eigen::Vector2d(-e.y(), e.x())).transpose();
  // Across a glued edge that is itself off (one closing a fan), the new edge to b is off too: in an
  // unfolded ring it is held to `close_limit` like a closing edge, so the whole ring meets it.
  if ((!unfold || edge_within(v, b, close_limit)) && face_ok(f)) {
    commit(f, side, v);
    return true;
  }
  placed_[static_cast<size_t>(v)] = 0;
  return false;
}

std::pair<bool, double> Grower::stage(int side, int k, bool force, bool unfold) {
  const size_t log0 = log_.size();
  const double threshold = side < 0 ? opts_.threshold_left : opts_.threshold_right;
  using Item = std::tuple<int, double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> q;
  auto push = [&](int f) {
    if (!is_free(f)) return;
    const int r = ring_of(f);
    if (r <= k) q.push({r, dmax(f), f});
  };
  for (const auto& [hk, s] : B_) {
    if (s != side) continue;
    const int a = static_cast<int>(hk >> 32), b = static_cast<int>(hk & 0xffffffffu);
    push(g_.face(b, a));
  }
  while (!q.empty()) {
    const int f = std::get<2>(q.top());
    q.pop();
    if (!is_free(f) || !try_add(f, side, unfold, threshold)) continue;
    for (int j = 0; j < 3; ++j) push(g_.across(f, j));
  }
  if (log_.size() == log0) return {false, NAN};
  // Cr of the ring: its edges joining two vertices at hop k (else all its edges).
  double sum = 0, sum_all = 0;
  int n = 0, n_all = 0;
  std::unordered_set<std::uint64_t> seen;
  for (size_t i = log0; i < log_.size(); ++i) {
    const int f = log_[i].f;
    for (int j = 0; j < 3; ++j) {
      const int a = m_.F(f, j), b = m_.F(f, (j + 1) % 3);
      if (!seen.insert(key(std::min(a, b), std::max(a, b))).second) continue;
      const double l3 = (m_.V.row(a) - m_.V.row(b)).norm();
      if (!(l3 > 0)) continue;
      const double err = std::abs((P_.row(a) - P_.row(b)).norm() - l3) / l3;
      sum_all += err, ++n_all;
      if (hop_[static_cast<size_t>(a)] == k && hop_[static_cast<size_t>(b)] == k) sum += err, ++n;
    }
  }
  const double metric = n > 0 ? sum / n : n_all > 0 ? sum_all / n_all : 0.0;
  // An unfolded ring's edges are exact but for the closing ones, each within the threshold: only
  // rounding can put its mean above it.
  if (!force && !(metric <= threshold + (unfold ? 1e-12 : 0.0))) {
    rollback(log0);
    return {false, metric};
  }
  face_ring_.resize(log_.size(), side * k);
  return {true, metric};
}

// Faces glued to the bare initial curve can meet at a curve vertex in two fans that share only that
// vertex (left and right of the curve, or both ends of a side's sector when the face between them was
// refused), or hang on the curve apart from the rest: the piece would be pinched or fall apart. Away
// from the curve every face joins along an edge with a new vertex or closes a fan, which keeps a disc.
// So: keep the largest edge-connected part, drop every fan but the largest at a pinched vertex, and
// repeat until nothing changes. A connected face set with one fan per vertex, laid flat without
// overlap, is a topological disc.
std::vector<unsigned char> Grower::disc_faces() const {
  const size_t n = log_.size();
  std::vector<unsigned char> alive(n, 1);
  std::unordered_map<int, int> index;
  for (size_t i = 0; i < n; ++i) index[log_[i].f] = static_cast<int>(i);
  auto idx = [&](int f) {
    const auto it = f >= 0 ? index.find(f) : index.end();
    return it == index.end() || !alive[static_cast<size_t>(it->second)] ? -1 : it->second;
  };
  std::vector<int> parent(n);
  auto find = [&](int x) {
    while (parent[static_cast<size_t>(x)] != x)
      x = parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
    return x;
  };
  for (bool changed = true; changed;) {
    changed = false;
    // Edge-connected parts: keep the largest.
    for (size_t i = 0; i < n; ++i) parent[i] = static_cast<int>(i);
    for (size_t i = 0; i < n; ++i) {
      if (!alive[i]) continue;
      for (int k = 0; k < 3; ++k)
        if (const int j = idx(g_.across(log_[i].f, k)); j >= 0)
          parent[static_cast<size_t>(find(static_cast<int>(i)))] = find(j);
    }
    std::unordered_map<int, int> size;
    int best = -1;
    for (size_t i = 0; i < n; ++i)
      if (alive[i] && (++size[find(static_cast<int>(i))], best < 0 || size[find(static_cast<int>(i))] > size[best]))
        best = find(static_cast<int>(i));
    for (size_t i = 0; i < n; ++i)
      if (alive[i] && find(static_cast<int>(i)) != best) alive[i] = 0, changed = true;
    // Fans around each vertex: faces around v joined across an edge holding v.
    std::unordered_map<int, std::vector<int>> star;
    for (size_t i = 0; i < n; ++i)
      if (alive[i])
        for (int k = 0; k < 3; ++k) star[m_.F(log_[i].f, k)].push_back(static_cast<int>(i));
    for (const auto& [v, faces] : star) {
      if (faces.size() < 2) continue;
      for (int i : faces) parent[static_cast<size_t>(i)] = i;
      for (int i : faces) {
        const int f = log_[static_cast<size_t>(i)].f;
        for (int k = 0; k < 3; ++k) {
          if (m_.F(f, k) != v && m_.F(f, (k + 1) % 3) != v) continue;
          const int j = idx(g_.across(f, k));
          if (j >= 0) parent[static_cast<size_t>(find(i))] = find(j);
        }
      }
      std::unordered_map<int, int> fan;
      int keep = -1;
      for (int i : faces) {
        const int r = find(i);
        if (++fan[r], keep < 0 || fan[r] > fan[keep]) keep = r;
      }
      if (fan.size() < 2) continue;
      for (int i : faces)
        if (find(i) != keep) alive[static_cast<size_t>(i)] = 0, changed = true;
      break;  // the stars changed: recount from the parts
    }
  }
  return alive;
}

MeshPiece Grower::run() {
  const int nv = m_.num_vertices(), nf = m_.num_faces();
  if (!(opts_.threshold_left >= 0) || !(opts_.threshold_right >= 0))
    throw InvalidInput(error_message("threshold", "must be a non-negative number"));
  if (!(opts_.max_face_isometric >= 1))
    throw InvalidInput(error_message("max_face_isometric", "must be a number >= 1 (inf: no bound)"));
  const std::string where = "curve " + std::to_string(c_.empty() ? -1 : c_.front()) + "..";
  if (c_.size() < 2) throw InvalidInput(error_message(where, "needs two vertices or more"));
  for (size_t k = 0; k < c_.size(); ++k) {
    if (c_[k] < 0 || c_[k] >= nv) throw InvalidInput(error_message(where, "vertex outside the mesh"));
    if (k > 0 && g_.entry(c_[k - 1], c_[k]) < 0)
      throw InvalidInput(error_message(
          where, "vertices " + std::to_string(c_[k - 1]) + " and " + std::to_string(c_[k]) + " are not neighbours"));
  }
  MeshPiece piece;
  piece.curve = c_;
  closed_ = c_.size() > 3 && c_.front() == c_.back();
  if (closed_) c_.pop_back();

  curve_pos_.assign(static_cast<size_t>(nv), -1);
  for (size_t k = 0; k < c_.size(); ++k) {
    const int v = c_[k];
    if (curve_pos_[static_cast<size_t>(v)] >= 0)
      throw InvalidInput(error_message(where, "the path passes vertex " + std::to_string(v) + " twice"));
    curve_pos_[static_cast<size_t>(v)] = static_cast<int>(k);
  }
  // The parallels (bands), the distance ordering faces within a band and the transversals' parents.
  {
    MeshParallels par = parallels_(g_, c_, free_);
    hop_ = std::move(par.band);
    parent_ = std::move(par.parent);
    d_ = std::move(par.distance);
    for (std::string& n : par.notes) piece.notes.push_back(std::move(n));
  }

  // The initial curve, its geodesic curvature and chord lengths kept.
  P_ = MatrixX2d::Zero(nv, 2);
  placed_.assign(static_cast<size_t>(nv), 0);
  in_piece_.assign(static_cast<size_t>(nf), 0);
  stamp_.assign(static_cast<size_t>(nf), 0);
  cell_ = 2 * g_.mean_edge;
  P_.row(c_[1]) << 0, (m_.V.row(c_[1]) - m_.V.row(c_[0])).norm();
  for (size_t k = 2; k < c_.size(); ++k) {
    const int a = c_[k - 2], b = c_[k - 1], c = c_[k];
    P_.row(c) = angle_preserver(m_.V.row(a).transpose(), m_.V.row(b).transpose(), m_.V.row(c).transpose(),
                                g_.N.row(b).transpose(), P_.row(a).transpose(), P_.row(b).transpose())
                    .transpose();
  }
  for (int v : c_) placed_[static_cast<size_t>(v)] = 1;
  for (size_t k = 0; k + 1 < c_.size(); ++k) {
    B_[key(c_[k], c_[k + 1])] = +1;  // the right side's faces hold c_k+1 -> c_k
    B_[key(c_[k + 1], c_[k])] = -1;  // the left side's faces hold c_k -> c_k+1
  }

  std::vector<double> left, right;
  double first[2] = {NAN, NAN};
  for (int side : {-1, +1}) {
    std::vector<double>& metrics = side < 0 ? left : right;
    for (int k = 1;; ++k) {
      const auto [kept, m] = stage(side, k, false);
      if (k == 1) first[side > 0] = m;
      if (!kept) break;
      metrics.push_back(m);
    }
  }
  if (log_.empty()) {
    // Neither first ring met its threshold under the angle preserver: each is grown again by unfolding
    // (both new edges of each face kept; a face closing a fan is refused where its one new edge is off
    // by more than the threshold, and left to another piece), which meets the threshold by
    // construction; the side then grows on as usual.
    for (int side : {-1, +1}) {
      std::vector<double>& metrics = side < 0 ? left : right;
      const auto [kept, m1] = stage(side, 1, false, true);
      if (!kept) continue;
      metrics.push_back(m1);
      std::ostringstream os;
      os << (side < 0 ? "left" : "right") << " ring 1 developed by unfolding: under the angle preserver its Cr "
         << first[side > 0] << " exceeded the threshold";
      piece.notes.push_back(os.str());
      for (int k = 2;; ++k) {
        const auto [kept, m] = stage(side, k, false);
        if (!kept) break;
        metrics.push_back(m);
      }
    }
  }
  if (log_.empty()) {
    const double ml = std::isnan(first[0]) ? INFINITY : first[0], mr = std::isnan(first[1]) ? INFINITY : first[1];
    if (std::isfinite(ml) || std::isfinite(mr)) {
      const int side = ml <= mr ? -1 : +1;
      const auto [kept, m] = stage(side, 1, true);
      if (kept) {
        (side < 0 ? left : right).push_back(m);
        piece.over_threshold = true;
        std::ostringstream os;
        os << "minimum ring kept although its metric " << m << " exceeds the threshold";
        piece.notes.push_back(os.str());
      }
    }
  }

  piece.left_rings = static_cast<int>(left.size());
  piece.right_rings = static_cast<int>(right.size());
  piece.curve_metric.assign(left.rbegin(), left.rend());
  piece.curve_metric.push_back(0);
  piece.curve_metric.insert(piece.curve_metric.end(), right.begin(), right.end());
  std::vector<unsigned char> used(static_cast<size_t>(nv), 0);
  const std::vector<unsigned char> alive = disc_faces();
  size_t dropped = 0;
  for (size_t i = 0; i < log_.size(); ++i) {
    if (!alive[i]) {
      ++dropped;
      continue;
    }
    piece.faces.push_back(log_[i].f);
    piece.ring.push_back(face_ring_[i]);
    for (int j = 0; j < 3; ++j) used[static_cast<size_t>(m_.F(log_[i].f, j))] = 1;
  }
  if (dropped > 0)
    piece.notes.push_back(std::to_string(dropped) +
                          " face(s) left to other pieces: they met the piece only at a vertex of the initial curve");
  for (int v = 0; v < nv; ++v)
    if (used[static_cast<size_t>(v)]) piece.vertices.push_back(v);
  piece.P.resize(static_cast<Eigen::Index>(piece.vertices.size()), 2);
  for (size_t i = 0; i < piece.vertices.size(); ++i)
    piece.P.row(static_cast<Eigen::Index>(i)) = P_.row(piece.vertices[i]);
  return piece;
}

}  // namespace

MeshPiece grow_mesh_piece(const MeshGraph& g, const std::vector<int>& curve,
                          const std::vector<unsigned char>& free_face, const GrowOptions& opts,
                          const ParallelsMaker& parallels) {
  return Grower(g, curve, free_face, opts, parallels).run();
}

MeshPiece grow_mesh_piece(const MeshGraph& g, const std::vector<int>& curve,
                          const std::vector<unsigned char>& free_face, const GrowOptions& opts, ParallelsRule rule) {
  return grow_mesh_piece(g, curve, free_face, opts, ParallelsMaker(rule));
}

}  // namespace unfurl
