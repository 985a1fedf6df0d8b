#include "core/curves/cut_along_curves.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <tuple>
#include <unordered_map>

#include "core/error.h"
#include "core/geometry/cross2.h"
#include "core/mesh/disjoint_sets.h"
#include "core/mesh/mesh_from_lists.h"
#include "core/mesh/topology.h"

namespace unfurl {

namespace {

using Key = std::uint64_t;
Key key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b)), hi = static_cast<std::uint64_t>(std::max(a, b));
  return lo << 32 | hi;
}

// An original face laid isometrically in the plane: corner k at C[k], counter-clockwise.
struct Frame {
  Eigen::Vector2d C[3];
  double h = 0;  // longest edge
  bool degenerate = false;
};

std::string curve_where(const std::string& where, const SurfaceCurveSet& set, int k) {
  std::string s = where + ": curve " + std::to_string(k);
  const std::string& name = set.curves[static_cast<size_t>(k)].name;
  if (!name.empty()) s += " (" + name + ")";
  return s;
}

class Refiner {
 public:
  Refiner(const TriMesh& m, double snap) : in_(m), snap_(snap) {
    const int nv = m.num_vertices(), nf = m.num_faces();
    V_.reserve(static_cast<size_t>(nv));
    for (int v = 0; v < nv; ++v) {
      V_.push_back(m.V.row(v).transpose());
      origin_.push_back(SurfacePoint::at_vertex(v));
    }
    vfaces_.resize(static_cast<size_t>(nv));
    orig_vfaces_.resize(static_cast<size_t>(nv));
    children_.resize(static_cast<size_t>(nf));
    for (int f = 0; f < nf; ++f) {
      F_.push_back(m.F.row(f).transpose());
      parent_.push_back(f);
      children_[static_cast<size_t>(f)].push_back(f);
      for (int k = 0; k < 3; ++k) {
        auto& l = vfaces_[static_cast<size_t>(m.F(f, k))];
        if (l.empty() || l.back() != f) l.push_back(f);
      }
    }
    for (int v = 0; v < nv; ++v) orig_vfaces_[static_cast<size_t>(v)] = vfaces_[static_cast<size_t>(v)];
  }

  int snapped = 0;

  // The vertex a curve point becomes.
  int insert(const SurfacePoint& p, const std::string& at) {
    switch (p.kind) {
      case SurfacePoint::Kind::Vertex:
        return p.v0;
      case SurfacePoint::Kind::Edge:
        return p.v0 < p.v1 ? insert_on_edge(p.v0, p.v1, p.t) : insert_on_edge(p.v1, p.v0, 1 - p.t);
      case SurfacePoint::Kind::Face:
        break;
    }
    const Frame fr = frame(p.face);
    if (fr.degenerate)
      throw InvalidInput(at + ": face " + std::to_string(p.face) + " has zero area: a curve cannot pass inside it");
    return insert_in_face(p.face, fr, p.bary);
  }

  // Makes the straight segment a-b (two vertices in original face f) a chain of edges, each marked
  // as a seam of `ref`.
  void trace(int a, int b, int f, CurveSegmentRef ref, const std::string& at) {
    if (a == b) return;
    const Frame fr = frame(f);
    if (fr.degenerate)
      throw InvalidInput(at + ": the segment runs inside face " + std::to_string(f) + ", which has zero area");
    const double eps = snap_ * fr.h;
    const double tiny = 1e-12 * fr.h;
    const Eigen::Vector2d pb = plane(b, f, fr);
    int c = a;
    for (int guard = 0; c != b; ++guard) {
      if (guard > 4 * static_cast<int>(F_.size()) + 16)
        throw SolverError(at + ": the segment could not be traced through face " + std::to_string(f) + " (rounding)");
      const Eigen::Vector2d pc = plane(c, f, fr), d = pb - pc;
      const double L = d.norm();
      std::vector<int> around;
      for (int fi : vfaces_[static_cast<size_t>(c)])
        if (parent_[static_cast<size_t>(fi)] == f) around.push_back(fi);
      // The end itself, or a vertex within eps of the segment (the sliver rule): go through it.
      int next = -1;
      double next_along = INFINITY, next_perp = 0;
      for (int fi : around)
        for (int k = 0; k < 3; ++k) {
          const int w = F_[static_cast<size_t>(fi)](k);
          if (w == c) continue;
          if (w == b) {
            next = b;
            next_along = -INFINITY;
            next_perp = 0;
            continue;
          }
          const Eigen::Vector2d r = plane(w, f, fr) - pc;
          const double along = r.dot(d) / L, perp = std::abs(cross2(d, r)) / L;
          if (along > 0 && along < L && perp <= eps && along < next_along) {
            next = w;
            next_along = along;
            next_perp = perp;
          }
        }
      if (next >= 0) {
        if (next_perp > tiny) ++snapped;
        seam(c, next, ref);
        c = next;
        continue;
      }
      // The face whose corner at c the segment leaves through; it crosses the opposite edge x-y.
      int best = -1, bx = -1, by = -1;
      double best_score = -INFINITY;
      for (int fi : around) {
        const Eigen::Vector3i t = F_[static_cast<size_t>(fi)];
        int k = 0;
        while (t(k) != c) ++k;
        const int x = t((k + 1) % 3), y = t((k + 2) % 3);
        const Eigen::Vector2d rx = (plane(x, f, fr) - pc).normalized(), ry = (plane(y, f, fr) - pc).normalized();
        const double score = std::min(cross2(rx, d / L), cross2(d / L, ry));
        if (score > best_score) {
          best_score = score;
          best = fi;
          bx = x;
          by = y;
        }
      }
      if (best < 0 || best_score < -1e-9)
        throw SolverError(at + ": the segment could not be traced through face " + std::to_string(f) + " (rounding)");
      const Eigen::Vector2d px = plane(bx, f, fr), py = plane(by, f, fr), e = py - px;
      const double den = cross2(e, d);
      double u = std::abs(den) > 0 ? cross2(pc - px, d) / den : 0.5;
      u = std::clamp(u, 0.0, 1.0);
      const Eigen::Vector2d s = px + u * e;
      int w = -1;
      if ((s - px).norm() <= eps)
        w = bx;
      else if ((s - py).norm() <= eps)
        w = by;
      if (w >= 0) {
        ++snapped;
      } else {
        w = split_edge(bx, by, u);
      }
      seam(c, w, ref);
      c = w;
    }
  }

  // The faces of the input that contain refined vertex v (sorted).
  std::vector<int> original_faces(int v) const {
    const SurfacePoint& o = origin_[static_cast<size_t>(v)];
    std::vector<int> out;
    switch (o.kind) {
      case SurfacePoint::Kind::Vertex:
        out = orig_vfaces_[static_cast<size_t>(o.v0)];
        break;
      case SurfacePoint::Kind::Edge:
        for (int f : orig_vfaces_[static_cast<size_t>(o.v0)])
          for (int k = 0; k < 3; ++k)
            if (in_.F(f, k) == o.v1) {
              out.push_back(f);
              break;
            }
        break;
      case SurfacePoint::Kind::Face:
        out.push_back(o.face);
        break;
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  Frame frame(int f) const {
    Frame fr;
    const Eigen::Vector3d p0 = in_.V.row(in_.F(f, 0)).transpose(), p1 = in_.V.row(in_.F(f, 1)).transpose(),
                          p2 = in_.V.row(in_.F(f, 2)).transpose();
    const Eigen::Vector3d e1 = p1 - p0, e2 = p2 - p0;
    fr.h = std::max({e1.norm(), e2.norm(), (p2 - p1).norm()});
    const double l1 = e1.norm(), area2 = e1.cross(e2).norm();
    fr.degenerate = !(fr.h > 0) || !(area2 > 1e-12 * fr.h * fr.h) || in_.F(f, 0) == in_.F(f, 1) ||
                    in_.F(f, 1) == in_.F(f, 2) || in_.F(f, 0) == in_.F(f, 2);
    if (fr.degenerate) return fr;
    fr.C[0] = Eigen::Vector2d::Zero();
    fr.C[1] = Eigen::Vector2d(l1, 0);
    fr.C[2] = Eigen::Vector2d(e2.dot(e1) / l1, area2 / l1);
    return fr;
  }

  TriMesh mesh() const { return mesh_from_lists(V_, F_); }
  const std::vector<SurfacePoint>& origins() const { return origin_; }
  const std::map<Key, std::vector<CurveSegmentRef>>& seams() const { return seams_; }
  const std::vector<std::vector<int>>& vertex_faces() const { return vfaces_; }

 private:
  void seam(int a, int b, CurveSegmentRef ref) {
    auto& l = seams_[key(a, b)];
    if (std::find(l.begin(), l.end(), ref) == l.end()) l.push_back(ref);
  }

  // The barycentric coordinates of refined vertex v in original face f (v lies in f).
  Eigen::Vector3d bary(int v, int f) const {
    const SurfacePoint& o = origin_[static_cast<size_t>(v)];
    const auto corner = [&](int u) {
      for (int k = 0; k < 3; ++k)
        if (in_.F(f, k) == u) return k;
      throw std::logic_error("cut_along_curves: a vertex outside its face");
    };
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    switch (o.kind) {
      case SurfacePoint::Kind::Vertex:
        b(corner(o.v0)) = 1;
        return b;
      case SurfacePoint::Kind::Edge:
        b(corner(o.v0)) = 1 - o.t;
        b(corner(o.v1)) += o.t;
        return b;
      case SurfacePoint::Kind::Face:
        break;
    }
    if (o.face != f) throw std::logic_error("cut_along_curves: a face point outside its face");
    return o.bary;
  }

  Eigen::Vector2d plane(int v, int f, const Frame& fr) const {
    const Eigen::Vector3d b = bary(v, f);
    return b(0) * fr.C[0] + b(1) * fr.C[1] + b(2) * fr.C[2];
  }

  // The parameter of refined vertex v along the input edge lo-hi (lo < hi), or NaN if v is not on it.
  double param(int v, int lo, int hi) const {
    const SurfacePoint& o = origin_[static_cast<size_t>(v)];
    if (o.kind == SurfacePoint::Kind::Vertex) return o.v0 == lo ? 0.0 : o.v0 == hi ? 1.0 : NAN;
    if (o.kind == SurfacePoint::Kind::Edge && o.v0 == lo && o.v1 == hi) return o.t;
    return NAN;
  }

  std::vector<std::pair<double, int>>& edge_points(int lo, int hi) {
    auto it = edge_points_.find(key(lo, hi));
    if (it == edge_points_.end())
      it = edge_points_.emplace(key(lo, hi), std::vector<std::pair<double, int>>{{0.0, lo}, {1.0, hi}}).first;
    return it->second;
  }

  int insert_on_edge(int lo, int hi, double t) {
    const double len = (in_.V.row(lo) - in_.V.row(hi)).norm();
    const double eps = snap_ * len;
    const auto& pts = edge_points(lo, hi);
    size_t i = 0;
    while (i + 2 < pts.size() && pts[i + 1].first <= t) ++i;
    const auto [t0, a] = pts[i];
    const auto [t1, b] = pts[i + 1];
    if ((t - t0) * len <= eps || (t1 - t) * len <= eps) {
      const bool first = t - t0 <= t1 - t;
      if ((first ? t - t0 : t1 - t) > 0) ++snapped;
      return first ? a : b;
    }
    return split_edge(a, b, (t - t0) / (t1 - t0));
  }

  int insert_in_face(int f, const Frame& fr, const Eigen::Vector3d& b) {
    const double eps = snap_ * fr.h;
    const Eigen::Vector2d p = b(0) * fr.C[0] + b(1) * fr.C[1] + b(2) * fr.C[2];
    int near = -1;
    double near_d = INFINITY;
    for (int fi : children_[static_cast<size_t>(f)])
      for (int k = 0; k < 3; ++k) {
        const int w = F_[static_cast<size_t>(fi)](k);
        const double dist = (plane(w, f, fr) - p).norm();
        if (dist < near_d) {
          near_d = dist;
          near = w;
        }
      }
    if (near_d <= eps) {
      if (near_d > 1e-12 * fr.h) ++snapped;
      return near;
    }
    // The child containing p (the one it is most inside of), then the nearest of its edges.
    int inside = -1;
    double inside_score = -INFINITY;
    for (int fi : children_[static_cast<size_t>(f)]) {
      const Eigen::Vector3i t = F_[static_cast<size_t>(fi)];
      const Eigen::Vector2d q0 = plane(t(0), f, fr), q1 = plane(t(1), f, fr), q2 = plane(t(2), f, fr);
      const double area = cross2(q1 - q0, q2 - q0);
      if (!(area > 0)) continue;
      const double score = std::min({cross2(q1 - q0, p - q0), cross2(q2 - q1, p - q1), cross2(q0 - q2, p - q2)}) / area;
      if (score > inside_score) {
        inside_score = score;
        inside = fi;
      }
    }
    if (inside < 0)
      throw SolverError("cut_along_curves: no sub-triangle of face " + std::to_string(f) + " holds the point");
    const Eigen::Vector3i t = F_[static_cast<size_t>(inside)];
    int ea = -1, eb = -1;
    double ed = INFINITY, eu = 0;
    for (int k = 0; k < 3; ++k) {
      const int x = t(k), y = t((k + 1) % 3);
      const Eigen::Vector2d px = plane(x, f, fr), e = plane(y, f, fr) - px;
      const double u = std::clamp((p - px).dot(e) / e.squaredNorm(), 0.0, 1.0);
      const double dist = (px + u * e - p).norm();
      if (dist < ed) {
        ed = dist;
        ea = x;
        eb = y;
        eu = u;
      }
    }
    if (ed <= eps) {
      if (ed > 1e-12 * fr.h) ++snapped;
      return split_edge(ea, eb, eu);
    }
    return split_face(inside, SurfacePoint::in_face(f, b));
  }

  int add_vertex(const SurfacePoint& o) {
    const int s = static_cast<int>(V_.size());
    V_.push_back(position(in_, o));
    origin_.push_back(o);
    vfaces_.emplace_back();
    return s;
  }

  int add_face(const Eigen::Vector3i& t, int parent) {
    const int n = static_cast<int>(F_.size());
    F_.push_back(t);
    parent_.push_back(parent);
    children_[static_cast<size_t>(parent)].push_back(n);
    return n;
  }

  static void replace(std::vector<int>& l, int from, int to) { std::replace(l.begin(), l.end(), from, to); }

  // Splits the edge a-b at (1-u) a + u b: its faces are split in two.
  int split_edge(int a, int b, double u) {
    // Where the new vertex lies on the input: on an input edge when a and b both are, else in the face.
    SurfacePoint o;
    bool on_edge = false;
    const SurfacePoint &oa = origin_[static_cast<size_t>(a)], &ob = origin_[static_cast<size_t>(b)];
    int lo = -1, hi = -1;
    if (oa.kind == SurfacePoint::Kind::Edge) {
      lo = oa.v0;
      hi = oa.v1;
    } else if (ob.kind == SurfacePoint::Kind::Edge) {
      lo = ob.v0;
      hi = ob.v1;
    } else if (oa.kind == SurfacePoint::Kind::Vertex && ob.kind == SurfacePoint::Kind::Vertex) {
      lo = std::min(oa.v0, ob.v0);
      hi = std::max(oa.v0, ob.v0);
    }
    if (lo >= 0) {
      const double ta = param(a, lo, hi), tb = param(b, lo, hi);
      if (!std::isnan(ta) && !std::isnan(tb)) {
        o = SurfacePoint::on_edge(lo, hi, (1 - u) * ta + u * tb);
        on_edge = true;
      }
    }
    std::vector<int> faces;
    for (int fi : vfaces_[static_cast<size_t>(a)]) {
      const Eigen::Vector3i& t = F_[static_cast<size_t>(fi)];
      if (t(0) == b || t(1) == b || t(2) == b) faces.push_back(fi);
    }
    if (faces.empty()) throw std::logic_error("cut_along_curves: splitting an edge without faces");
    if (!on_edge) {
      const int f = parent_[static_cast<size_t>(faces.front())];
      Eigen::Vector3d w = (1 - u) * bary(a, f) + u * bary(b, f);
      w = w.cwiseMax(0.0);
      o = SurfacePoint::in_face(f, w / w.sum());
    }
    const int s = add_vertex(o);
    for (int fi : faces) {
      const Eigen::Vector3i t = F_[static_cast<size_t>(fi)];
      int k = 0;
      while (!((t(k) == a && t((k + 1) % 3) == b) || (t(k) == b && t((k + 1) % 3) == a))) ++k;
      const int p = t(k), q = t((k + 1) % 3), r = t((k + 2) % 3);
      F_[static_cast<size_t>(fi)] = Eigen::Vector3i(p, s, r);
      const int n = add_face(Eigen::Vector3i(s, q, r), parent_[static_cast<size_t>(fi)]);
      replace(vfaces_[static_cast<size_t>(q)], fi, n);
      vfaces_[static_cast<size_t>(s)].push_back(fi);
      vfaces_[static_cast<size_t>(s)].push_back(n);
      vfaces_[static_cast<size_t>(r)].push_back(n);
    }
    if (auto it = seams_.find(key(a, b)); it != seams_.end()) {
      const std::vector<CurveSegmentRef> refs = it->second;
      seams_.erase(it);
      for (const CurveSegmentRef& r : refs) {
        seam(a, s, r);
        seam(s, b, r);
      }
    }
    if (on_edge) {
      auto& pts = edge_points(lo, hi);
      pts.insert(std::upper_bound(pts.begin(), pts.end(), std::make_pair(o.t, s)), {o.t, s});
    }
    return s;
  }

  // Splits face fi at a point inside it into three.
  int split_face(int fi, const SurfacePoint& o) {
    const int s = add_vertex(o);
    const Eigen::Vector3i t = F_[static_cast<size_t>(fi)];
    const int parent = parent_[static_cast<size_t>(fi)];
    F_[static_cast<size_t>(fi)] = Eigen::Vector3i(t(0), t(1), s);
    const int n1 = add_face(Eigen::Vector3i(t(1), t(2), s), parent);
    const int n2 = add_face(Eigen::Vector3i(t(2), t(0), s), parent);
    vfaces_[static_cast<size_t>(t(1))].push_back(n1);
    vfaces_[static_cast<size_t>(t(2))].push_back(n2);
    replace(vfaces_[static_cast<size_t>(t(2))], fi, n1);
    vfaces_[static_cast<size_t>(t(0))].push_back(n2);
    vfaces_[static_cast<size_t>(s)] = {fi, n1, n2};
    return s;
  }

  const TriMesh& in_;
  double snap_;
  std::vector<Eigen::Vector3d> V_;
  std::vector<Eigen::Vector3i> F_;
  std::vector<int> parent_;                    // per face: the input face it lies in
  std::vector<std::vector<int>> children_;     // per input face: the faces inside it
  std::vector<std::vector<int>> vfaces_;       // per vertex: its faces
  std::vector<std::vector<int>> orig_vfaces_;  // per input vertex: its input faces
  std::vector<SurfacePoint> origin_;
  std::unordered_map<Key, std::vector<std::pair<double, int>>> edge_points_;  // input edge: (t, vertex), sorted
  std::map<Key, std::vector<CurveSegmentRef>> seams_;
};

}  // namespace

CutResult cut_along_curves(const TriMesh& mesh, const SurfaceCurveSet& set, const std::string& where,
                           const CutOptions& opts) {
  if (!(opts.snap >= 0 && opts.snap <= 0.25))
    throw InvalidInput(error_message(where, "snap " + std::to_string(opts.snap) + " is outside [0, 0.25]"));
  check_surface_curves(mesh, set, where);
  Refiner r(mesh, opts.snap);
  CutResult out;
  // Every point first (so a later segment never crosses a point's place), then every segment.
  for (size_t k = 0; k < set.curves.size(); ++k) {
    const SurfaceCurve& c = set.curves[k];
    std::vector<int>& vs = out.curve_vertices.emplace_back();
    for (size_t i = 0; i < c.points.size(); ++i)
      vs.push_back(r.insert(c.points[i], curve_where(where, set, static_cast<int>(k)) + " point " + std::to_string(i)));
  }
  for (size_t k = 0; k < set.curves.size(); ++k) {
    const SurfaceCurve& c = set.curves[k];
    const std::vector<int>& vs = out.curve_vertices[k];
    const size_t segments = c.closed ? vs.size() : vs.size() - 1;
    for (size_t i = 0; i < segments; ++i) {
      const int a = vs[i], b = vs[(i + 1) % vs.size()];
      const std::string at = curve_where(where, set, static_cast<int>(k)) + " segment " + std::to_string(i);
      if (a == b) continue;
      const std::vector<int> fa = r.original_faces(a), fb = r.original_faces(b);
      std::vector<int> common;
      std::set_intersection(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(common));
      if (common.empty())
        throw InvalidInput(at + ": its ends share no triangle after snapping (points closer than the snap threshold)");
      int f = common.front();
      for (int g : common)
        if (!r.frame(g).degenerate) {
          f = g;
          break;
        }
      r.trace(a, b, f, {static_cast<int>(k), static_cast<int>(i)}, at);
    }
  }
  out.refined = r.mesh();
  out.origin = r.origins();
  out.snapped = r.snapped;
  for (const auto& [k, refs] : r.seams())
    for (const CurveSegmentRef& ref : refs)
      out.seams.push_back({static_cast<int>(k >> 32), static_cast<int>(k & 0xffffffffu), ref});
  std::sort(out.seams.begin(), out.seams.end(), [](const SeamEdge& a, const SeamEdge& b) {
    return std::tie(a.v0, a.v1, a.on) < std::tie(b.v0, b.v1, b.on);
  });

  // Pieces: faces joined across non-seam edges.
  const TriMesh& R = out.refined;
  const int nf = R.num_faces(), nv = R.num_vertices();
  const EdgeTopology topo = edge_topology(R);
  const auto is_seam = [&](int a, int b) { return r.seams().count(key(a, b)) > 0; };
  DisjointSets pieces(nf);
  for (int e = 0; e < topo.num_edges(); ++e) {
    if (is_seam(topo.E(e, 0), topo.E(e, 1))) continue;
    const int h0 = topo.edge_halfedges[static_cast<size_t>(topo.edge_start[static_cast<size_t>(e)])];
    for (int i = topo.edge_start[static_cast<size_t>(e)] + 1; i < topo.edge_start[static_cast<size_t>(e) + 1]; ++i)
      pieces.unite(h0 / 3, topo.edge_halfedges[static_cast<size_t>(i)] / 3);
  }
  out.piece_of_face.assign(static_cast<size_t>(nf), -1);
  std::vector<int> id_of_root(static_cast<size_t>(nf), -1);
  for (int f = 0; f < nf; ++f) {
    int& id = id_of_root[static_cast<size_t>(pieces.find(f))];
    if (id < 0) {
      id = static_cast<int>(out.pieces.size());
      out.pieces.emplace_back();
    }
    out.piece_of_face[static_cast<size_t>(f)] = id;
    out.pieces[static_cast<size_t>(id)].faces.push_back(f);
  }
  for (const SeamEdge& s : out.seams) {
    const int e = topo.find_edge(s.v0, s.v1);  // a seam is an edge of R: it is found
    for (int i = topo.edge_start[static_cast<size_t>(e)]; i < topo.edge_start[static_cast<size_t>(e) + 1]; ++i)
      out.pieces[static_cast<size_t>(
                     out.piece_of_face[static_cast<size_t>(topo.edge_halfedges[static_cast<size_t>(i)] / 3)])]
          .bounds.push_back(s.on);
  }
  for (CutPiece& p : out.pieces) {
    std::sort(p.bounds.begin(), p.bounds.end());
    p.bounds.erase(std::unique(p.bounds.begin(), p.bounds.end()), p.bounds.end());
  }

  // The split mesh: a copy of each vertex per fan of its faces joined around it by non-seam edges.
  out.mesh.V = R.V;
  out.mesh.F = R.F;
  out.refined_vertex.resize(static_cast<size_t>(nv));
  for (int v = 0; v < nv; ++v) out.refined_vertex[static_cast<size_t>(v)] = v;
  std::vector<Eigen::RowVector3d> extra;
  for (int v = 0; v < nv; ++v) {
    std::vector<int> fan = r.vertex_faces()[static_cast<size_t>(v)];
    std::sort(fan.begin(), fan.end());
    fan.erase(std::unique(fan.begin(), fan.end()), fan.end());
    if (fan.size() < 2) continue;
    DisjointSets around(static_cast<int>(fan.size()));
    std::unordered_map<int, int> first_with;  // neighbour w -> a fan index with the edge v-w
    for (size_t i = 0; i < fan.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const int w = R.F(fan[i], k);
        if (w == v || is_seam(v, w)) continue;
        const auto [it, fresh] = first_with.emplace(w, static_cast<int>(i));
        if (!fresh) around.unite(it->second, static_cast<int>(i));
      }
    std::unordered_map<int, int> copy_of_root;
    for (size_t i = 0; i < fan.size(); ++i) {
      const int root = around.find(static_cast<int>(i));
      auto [it, fresh] = copy_of_root.emplace(root, -1);
      if (fresh) {
        if (copy_of_root.size() == 1) {
          it->second = v;
        } else {
          it->second = nv + static_cast<int>(extra.size());
          extra.push_back(R.V.row(v));
          out.refined_vertex.push_back(v);
        }
      }
      if (it->second == v) continue;
      for (int k = 0; k < 3; ++k)
        if (out.mesh.F(fan[i], k) == v) out.mesh.F(fan[i], k) = it->second;
    }
  }
  out.mesh.V.conservativeResize(nv + static_cast<Eigen::Index>(extra.size()), 3);
  for (size_t i = 0; i < extra.size(); ++i) out.mesh.V.row(nv + static_cast<Eigen::Index>(i)) = extra[i];
  return out;
}

}  // namespace unfurl
