#include "core/cad/join_faces.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>

#include "core/cad/face_grid.h"
#include "core/cad/face_mesh.h"
#include "core/error.h"
#include "core/mesh/disjoint_sets.h"
#include "core/mesh/topology.h"

namespace unfurl {
namespace {

using Tri = std::array<int, 3>;

/// The tree of shared edges joining the group, breadth-first from its first face: (edge, face
/// reached) in the order reached; `open` gets the group's other shared edges.
std::vector<std::pair<int, int>> spanning_tree(const CadModel& model, const std::vector<int>& faces,
                                               std::vector<int>& open, const std::string& where) {
  const std::set<int> group(faces.begin(), faces.end());
  std::set<int> reached = {faces.front()};
  std::set<int> used;
  std::vector<std::pair<int, int>> tree;
  std::deque<int> queue = {faces.front()};
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    std::map<int, int> best;  // unreached neighbour -> its longest shared edge with f
    for (const CadEdge& e : model.edges) {
      if (std::find(e.faces.begin(), e.faces.end(), f) == e.faces.end()) continue;
      for (int g : e.faces) {
        if (g == f || !group.count(g) || reached.count(g)) continue;
        auto [it, fresh] = best.try_emplace(g, e.index);
        if (!fresh && e.length_mm > model.edges[static_cast<size_t>(it->second)].length_mm) it->second = e.index;
      }
    }
    std::vector<std::pair<int, int>> next;  // (edge, face), in edge order
    for (auto [g, e] : best) next.emplace_back(e, g);
    std::sort(next.begin(), next.end());
    for (auto [e, g] : next) {
      reached.insert(g);
      used.insert(e);
      tree.emplace_back(e, g);
      queue.push_back(g);
    }
  }
  for (int f : faces)
    if (!reached.count(f))
      throw InvalidInput(error_message(where, "face " + std::to_string(f) + " shares no edge with face(s) " +
                                                  join_name(std::vector<int>(reached.begin(), reached.end())).substr(6) +
                                                  " of the join (join faces connected by shared edges)"));
  for (const CadEdge& e : model.edges) {
    int in = 0;
    for (int g : e.faces) in += group.count(g) ? 1 : 0;
    if (in >= 2 && !used.count(e.index)) open.push_back(e.index);
  }
  return tree;
}

/// The combined meshes of the group while they are welded: every face's vertices and triangles.
struct Weld {
  std::vector<Eigen::Vector3d> V;
  std::vector<Tri> F;
  std::vector<int> tri_face;  // model face of each triangle
};

/// A boundary side of face f's triangles along an edge: directed as in its triangle.
struct Side {
  int a, b, tri;
};

/// The sides of face f's triangles with no neighbour (the reverse side in no triangle of f).
std::vector<Side> boundary_sides(const Weld& w, int f) {
  std::map<std::pair<int, int>, int> directed;
  for (size_t t = 0; t < w.F.size(); ++t) {
    if (w.tri_face[t] != f) continue;
    for (int k = 0; k < 3; ++k) directed.emplace(std::make_pair(w.F[t][static_cast<size_t>(k)], w.F[t][static_cast<size_t>((k + 1) % 3)]),
                                                 static_cast<int>(t));
  }
  std::vector<Side> out;
  for (const auto& [ab, t] : directed)
    if (ab.first != ab.second && !directed.count({ab.second, ab.first})) out.push_back({ab.first, ab.second, t});
  return out;
}

/// The vertices of face f's boundary on edge e: (t, vertex), sorted by t, and its sides along e.
struct OnEdge {
  std::vector<std::pair<double, int>> vertices;
  std::vector<Side> sides;
  std::map<int, double> t;
};

OnEdge sides_on_edge(const Weld& w, int f, const CadEdge& e, double tol) {
  OnEdge out;
  std::map<int, std::optional<double>> seen;
  auto on = [&](int v) -> std::optional<double> {
    auto [it, fresh] = seen.try_emplace(v);
    if (fresh) {
      const CadEdgePoint p = e.nearest(w.V[static_cast<size_t>(v)]);
      if (p.distance_mm <= tol) it->second = p.t;
    }
    return it->second;
  };
  for (const Side& s : boundary_sides(w, f)) {
    const std::optional<double> ta = on(s.a), tb = on(s.b);
    if (!ta || !tb) continue;
    const Eigen::Vector3d mid = 0.5 * (w.V[static_cast<size_t>(s.a)] + w.V[static_cast<size_t>(s.b)]);
    const double len = (w.V[static_cast<size_t>(s.a)] - w.V[static_cast<size_t>(s.b)]).norm();
    if (e.nearest(mid).distance_mm > tol + 0.1 * len) continue;  // a chord across, not along the edge
    out.sides.push_back(s);
    out.t[s.a] = *ta;
    out.t[s.b] = *tb;
  }
  for (auto [v, t] : out.t) out.vertices.emplace_back(t, v);
  std::sort(out.vertices.begin(), out.vertices.end());
  return out;
}

/// Splits the sides of `self` along the edge at the vertices of `other` strictly between their ends
/// (and not within `tol` of either): each such triangle becomes a fan around its third corner.
/// On a closed edge (a circle) t = 0 and t = 1 are one point: a side across it has its end's t
/// moved by 1 to within half the edge of its start's, and so have the vertices inserted into it.
void insert_vertices(Weld& w, const OnEdge& self, const OnEdge& other, double tol, bool closed) {
  for (const Side& s : self.sides) {
    const double ta = self.t.at(s.a);
    double tb = self.t.at(s.b);
    if (closed) tb -= std::round(tb - ta);
    const Eigen::Vector3d& pa = w.V[static_cast<size_t>(s.a)];
    const Eigen::Vector3d& pb = w.V[static_cast<size_t>(s.b)];
    std::vector<std::pair<double, int>> inner;
    for (auto [tv, v] : other.vertices) {
      double t = tv;
      if (closed) t -= std::round(t - 0.5 * (ta + tb));
      if (t <= std::min(ta, tb) || t >= std::max(ta, tb)) continue;
      const Eigen::Vector3d& p = w.V[static_cast<size_t>(v)];
      if ((p - pa).norm() <= tol || (p - pb).norm() <= tol) continue;
      inner.emplace_back(ta < tb ? t : -t, v);
    }
    if (inner.empty()) continue;
    std::sort(inner.begin(), inner.end());
    // The triangle with the side a -> b: s.tri, unless a fan made for another side of it took it over.
    auto has_side = [&](const Tri& t) {
      for (size_t k = 0; k < 3; ++k)
        if (t[k] == s.a && t[(k + 1) % 3] == s.b) return true;
      return false;
    };
    size_t ti = static_cast<size_t>(s.tri);
    if (!has_side(w.F[ti]))
      for (ti = 0; ti < w.F.size() && !(w.tri_face[ti] == w.tri_face[static_cast<size_t>(s.tri)] && has_side(w.F[ti])); ++ti) {
      }
    if (ti == w.F.size()) continue;
    Tri& tri = w.F[ti];
    int c = -1;
    for (int v : tri)
      if (v != s.a && v != s.b) c = v;
    if (c < 0) continue;  // a degenerate triangle: nothing to split
    std::vector<int> chain = {s.a};
    for (const auto& iv : inner) chain.push_back(iv.second);
    chain.push_back(s.b);
    const int face = w.tri_face[ti];
    tri = {chain[0], chain[1], c};  // keeps the orientation of (a, b, c)
    for (size_t k = 1; k + 1 < chain.size(); ++k) {
      w.F.push_back({chain[k], chain[k + 1], c});
      w.tri_face.push_back(face);
    }
  }
}

}  // namespace

std::vector<std::vector<int>> connected_face_groups(const CadModel& model) {
  DisjointSets sets(static_cast<int>(model.faces.size()));
  for (const CadEdge& e : model.edges)
    for (size_t k = 1; k < e.faces.size(); ++k) sets.unite(e.faces[0], e.faces[k]);
  std::map<int, std::vector<int>> by_root;
  for (const CadFace& f : model.faces) by_root[sets.find(f.index)].push_back(f.index);
  std::vector<std::vector<int>> out;
  for (auto& [root, faces] : by_root)
    if (faces.size() >= 2) out.push_back(std::move(faces));
  std::sort(out.begin(), out.end());
  return out;
}

std::string join_name(const std::vector<int>& faces) {
  std::string s = "faces ";
  for (size_t k = 0; k < faces.size(); ++k) {
    if (k > 0) s.push_back('+');
    s.append(std::to_string(faces[k]));
  }
  return s;
}

JoinedFaces join_faces(const CadModel& model, const std::vector<int>& faces, const JoinFacesOptions& opts) {
  const std::string where = model.path + ": joining " + join_name(faces);
  if (faces.size() < 2) throw InvalidInput(error_message(where, "a join needs two faces or more"));
  for (size_t k = 0; k < faces.size(); ++k) {
    const int f = faces[k];
    if (f < 0 || f >= static_cast<int>(model.faces.size()))
      throw InvalidInput(error_message(where, "face " + std::to_string(f) + " is not in the model (it has " +
                                                  std::to_string(model.faces.size()) + " face(s))"));
    if (std::find(faces.begin(), faces.begin() + static_cast<std::ptrdiff_t>(k), f) != faces.begin() + static_cast<std::ptrdiff_t>(k))
      throw InvalidInput(error_message(where, "face " + std::to_string(f) + " is given twice"));
  }
  JoinedFaces out;
  out.faces = faces;
  const std::vector<std::pair<int, int>> tree = spanning_tree(model, faces, out.open_edges, where);

  Weld w;
  double diag = 0;
  for (int f : faces) {
    const CadFace& face = model.faces[static_cast<size_t>(f)];
    TriMesh m;
    try {
      const FaceGrid fg = sample_face(face, opts.grid.first, opts.grid.second);
      out.outside_quads.push_back(fg.outside_quads);
      out.crossed_quads.push_back(fg.crossed_quads);
      m = face_mesh(face, fg);
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message(where + ": face " + std::to_string(f) + " (" + face.kind + ")", e.what()));
    }
    const int base = static_cast<int>(w.V.size());
    for (Eigen::Index r = 0; r < m.V.rows(); ++r) w.V.emplace_back(m.V.row(r).transpose());
    for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
      w.F.push_back({m.F(t, 0) + base, m.F(t, 1) + base, m.F(t, 2) + base});
      w.tri_face.push_back(f);
    }
    if (m.V.rows() > 0) diag = std::max(diag, (m.V.colwise().maxCoeff() - m.V.colwise().minCoeff()).norm());
  }

  DisjointSets same(static_cast<int>(w.V.size()));
  for (auto [ei, g] : tree) {
    const CadEdge& e = model.edges[static_cast<size_t>(ei)];
    int f = -1;  // the face of the tree already reached that shares e with g
    for (int h : e.faces)
      if (h != g && std::find(faces.begin(), faces.end(), h) != faces.end()) f = f < 0 ? h : f;
    const double tol = std::max({4 * e.tolerance_mm, 1e-6 * diag, 1e-9});
    const OnEdge a = sides_on_edge(w, f, e, tol), b = sides_on_edge(w, g, e, tol);
    for (const auto& [side, face] : {std::pair{&a, f}, std::pair{&b, g}})
      if (side->sides.empty())
        throw InvalidInput(error_message(where, "no boundary of face " + std::to_string(face) + "'s mesh lies along edge " +
                                                    std::to_string(ei) + " (give a finer --grid)"));
    const bool closed = e.points.rows() > 1 && (e.points.row(0) - e.points.row(e.points.rows() - 1)).norm() <= tol;
    insert_vertices(w, a, b, tol, closed);
    insert_vertices(w, b, a, tol, closed);
    for (auto [ta, va] : a.vertices) {  // the vertices both sides have: one vertex
      int best = -1;
      double best_d = tol;
      for (auto [tb, vb] : b.vertices) {
        const double d = (w.V[static_cast<size_t>(va)] - w.V[static_cast<size_t>(vb)]).norm();
        if (d <= best_d) {
          best_d = d;
          best = vb;
        }
      }
      if (best >= 0) same.unite(va, best);
    }
    out.joined_edges.push_back(ei);
  }

  // One row per welded vertex, in order of first use; triangles left degenerate by the weld dropped.
  std::vector<int> row(w.V.size(), -1);
  std::vector<int> root_row(w.V.size(), -1);
  std::vector<Eigen::Vector3d> V;
  std::vector<Tri> F;
  std::vector<int> tf;
  for (size_t t = 0; t < w.F.size(); ++t) {
    Tri tri{};
    for (size_t k = 0; k < 3; ++k) {
      const int r = same.find(w.F[t][k]);
      int& id = root_row[static_cast<size_t>(r)];
      if (id < 0) {
        id = static_cast<int>(V.size());
        V.push_back(w.V[static_cast<size_t>(r)]);
      }
      tri[k] = id;
    }
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2]) continue;
    F.push_back(tri);
    tf.push_back(w.tri_face[t]);
  }
  out.mesh.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (size_t r = 0; r < V.size(); ++r) out.mesh.V.row(static_cast<Eigen::Index>(r)) = V[r].transpose();
  out.mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  out.triangle_face.resize(static_cast<Eigen::Index>(F.size()));
  for (size_t t = 0; t < F.size(); ++t) {
    out.mesh.F.row(static_cast<Eigen::Index>(t)) << F[t][0], F[t][1], F[t][2];
    out.triangle_face[static_cast<Eigen::Index>(t)] = tf[t];
  }
  const EdgeTopology topo = edge_topology(out.mesh);
  for (int e = 0; e < topo.num_edges(); ++e)
    if (topo.valence(e) > 2)
      throw InvalidInput(error_message(where, "the weld left an edge of " + std::to_string(topo.valence(e)) +
                                                  " triangles (vertices " + std::to_string(topo.E(e, 0)) + " and " +
                                                  std::to_string(topo.E(e, 1)) + ")"));
  out.boundary_loops = static_cast<int>(boundary_loops(out.mesh, topo).size());
  out.euler_characteristic = euler_characteristic(out.mesh);
  return out;
}

}  // namespace unfurl
