#include "core/mesh/validate.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "core/error.h"
#include "core/mesh/disjoint_sets.h"
#include "core/mesh/topology.h"

namespace unfurl {

namespace {

template <class T>
void add(CappedList<T>& list, T item, std::size_t cap) {
  if (list.items.size() < cap) {
    list.items.push_back(std::move(item));
  }
  ++list.count;
}

std::string number_text(double x) {
  if (std::isnan(x)) {
    return "NaN";
  }
  if (std::isinf(x)) {
    return x > 0 ? "Inf" : "-Inf";
  }
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

const char* coordinate_name(int c, bool uv) {
  static const char* xyz[] = {"x", "y", "z"};
  static const char* st[] = {"u", "v"};
  return uv ? st[c & 1] : xyz[c % 3];
}

std::string plural(std::size_t n, const std::string& one, const std::string& many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string describe(const IndexProblem& p, const char* kind, int limit, const char* things) {
  return "face " + std::to_string(p.face) + " corner " + std::to_string(p.corner) + " has " + kind + " index " +
         std::to_string(p.value) + " out of range (" + std::to_string(limit) + " " + things + ")";
}

std::string describe(const NonFiniteCoordinate& c, bool uv) {
  return std::string(uv ? "UV " : "vertex ") + std::to_string(c.vertex) + " has a non-finite " +
         coordinate_name(c.coordinate, uv) + " coordinate (" + number_text(c.value) + ")";
}

std::string describe(const DegenerateFace& d) {
  if (d.kind == Degeneracy::repeated_index) {
    return "face " + std::to_string(d.face) + " repeats a vertex";
  }
  return "face " + std::to_string(d.face) + " has area " + number_text(d.area);
}

std::string describe(const NonManifoldEdge& e) {
  std::string s = "edge " + std::to_string(e.a) + "-" + std::to_string(e.b) + " in faces ";
  for (std::size_t i = 0; i < e.faces.size(); ++i) {
    s += (i ? ", " : "") + std::to_string(e.faces[i]);
  }
  return s;
}

std::string describe(const NonManifoldVertex& v) {
  return "vertex " + std::to_string(v.vertex) + " has " + std::to_string(v.fans) + " fans";
}

std::string describe(const OrientationConflict& o) {
  return "edge " + std::to_string(o.a) + "-" + std::to_string(o.b) + " runs the same way in faces " +
         std::to_string(o.face0) + " and " + std::to_string(o.face1);
}

/// Union-find over faces with the parity "flipped relative to the root"; reports contradictions.
class OrientationSets {
 public:
  explicit OrientationSets(int n) : parent_(static_cast<std::size_t>(n)), parity_(static_cast<std::size_t>(n), 0) {
    std::iota(parent_.begin(), parent_.end(), 0);
  }
  std::pair<int, int> find(int x) {
    int p = 0;
    int r = x;
    while (parent_[r] != r) {
      p ^= parity_[r];
      r = parent_[r];
    }
    // Path compression with parity update.
    int cur = x, cur_p = p;
    while (parent_[cur] != r) {
      const int next = parent_[cur];
      const int next_p = cur_p ^ parity_[cur];
      parent_[cur] = r;
      parity_[cur] = static_cast<char>(cur_p);
      cur = next;
      cur_p = next_p;
    }
    return {r, p};
  }
  /// Requires orientation(a) XOR orientation(b) == flip; returns false on contradiction.
  bool relate(int a, int b, int flip) {
    const auto [ra, pa] = find(a);
    const auto [rb, pb] = find(b);
    if (ra == rb) {
      return (pa ^ pb) == flip;
    }
    parent_[rb] = ra;
    parity_[rb] = static_cast<char>(pa ^ pb ^ flip);
    return true;
  }

 private:
  std::vector<int> parent_;
  std::vector<char> parity_;
};


void check_topology(const TriMesh& mesh, const ValidateOptions& opts, ValidationReport& r) {
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  const auto& V = mesh.V;
  const auto& F = mesh.F;
  const std::size_t cap = opts.max_listed;
  r.topology_checked = true;

  // Degenerate faces, relative to the bounding box of the finite vertices.
  Eigen::RowVector3d lo = Eigen::RowVector3d::Constant(INFINITY), hi = Eigen::RowVector3d::Constant(-INFINITY);
  for (int v = 0; v < nv; ++v) {
    if (!V.row(v).allFinite()) {
      continue;
    }
    lo = lo.cwiseMin(V.row(v));
    hi = hi.cwiseMax(V.row(v));
  }
  const double diag2 = lo.x() <= hi.x() ? (hi - lo).squaredNorm() : 0.0;
  r.degenerate_area_threshold = opts.degenerate_area_tolerance * diag2;
  bool repeated_index = false;
  for (int f = 0; f < nf; ++f) {
    const int a = F(f, 0), b = F(f, 1), c = F(f, 2);
    if (a == b || b == c || a == c) {
      add(r.degenerate_faces, DegenerateFace{f, Degeneracy::repeated_index, 0.0}, cap);
      repeated_index = true;
      continue;
    }
    const Eigen::RowVector3d pa = V.row(a), pb = V.row(b), pc = V.row(c);
    if (!pa.allFinite() || !pb.allFinite() || !pc.allFinite()) {
      continue;
    }
    const double area = 0.5 * (pb - pa).cross(pc - pa).norm();
    if (area <= r.degenerate_area_threshold) {
      add(r.degenerate_faces, DegenerateFace{f, Degeneracy::zero_area, area}, cap);
    }
  }

  const EdgeTopology topo = edge_topology(mesh);
  r.num_edges = topo.num_edges();
  DisjointSets fans(3 * nf);
  OrientationSets orient(nf);
  r.orientable = true;
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int s = topo.edge_start[e], end = topo.edge_start[e + 1];
    const int a = topo.E(e, 0), b = topo.E(e, 1);
    const int valence = end - s;
    if (valence == 1) {
      ++r.num_boundary_edges;
    }
    if (valence > 2) {
      NonManifoldEdge nm{a, b, {}};
      for (int i = s; i < end; ++i) {
        nm.faces.push_back(topo.edge_halfedges[i] / 3);
      }
      nm.faces.erase(std::unique(nm.faces.begin(), nm.faces.end()), nm.faces.end());
      add(r.non_manifold_edges, std::move(nm), cap);
    }
    // Corner of half-edge h at vertex u (u is one of its two endpoints).
    auto corner_at = [&](int h, int u) {
      const int f = h / 3, k = h % 3;
      return F(f, k) == u ? h : 3 * f + (k + 1) % 3;
    };
    const int h0 = topo.edge_halfedges[s];
    for (int i = s + 1; i < end; ++i) {
      const int h = topo.edge_halfedges[i];
      fans.unite(corner_at(h0, a), corner_at(h, a));
      fans.unite(corner_at(h0, b), corner_at(h, b));
    }
    if (valence == 2) {
      const int h1 = topo.edge_halfedges[s + 1];
      const int f0 = h0 / 3, f1 = h1 / 3;
      if (f0 == f1) {
        continue;
      }
      const bool same_direction = F(f0, h0 % 3) == F(f1, h1 % 3);
      if (same_direction) {
        add(r.orientation_conflicts, OrientationConflict{a, b, f0, f1}, cap);
      }
      if (!orient.relate(f0, f1, same_direction ? 1 : 0)) {
        r.orientable = false;
      }
    }
  }

  // Fans: corners joined through edges at their vertex; a root corner starts a fan.
  std::vector<int> fan_count(static_cast<std::size_t>(nv), 0);
  for (int c = 0; c < 3 * nf; ++c) {
    if (fans.find(c) == c) {
      ++fan_count[F(c / 3, c % 3)];
    }
  }
  int isolated = 0;
  for (int v = 0; v < nv; ++v) {
    if (fan_count[v] == 0) {
      add(r.isolated_vertices, v, cap);
      ++isolated;
    } else if (fan_count[v] > 1) {
      add(r.non_manifold_vertices, NonManifoldVertex{v, fan_count[v]}, cap);
    }
  }

  for (const auto& loop : boundary_loops(mesh, topo)) {
    add(r.boundary_loop_lengths, static_cast<int>(loop.size()), cap);
  }
  r.num_components = connected_components(mesh, topo, {FaceConnectivity::shared_edge}).count;
  r.euler_characteristic = nv - r.num_edges + nf;
  r.closed = nf > 0 && r.num_boundary_edges == 0;
  if (r.closed && r.orientable && r.non_manifold_edges.empty() && r.non_manifold_vertices.empty() && !repeated_index) {
    const int twice_genus = 2 * r.num_components - (r.euler_characteristic - isolated);
    if (twice_genus >= 0 && twice_genus % 2 == 0) {
      r.genus = twice_genus / 2;
    }
  }
}

template <class T, class Describe>
void append_list(std::ostringstream& out, const std::string& header, const CappedList<T>& list,
                 Describe describe_item) {
  if (list.empty()) {
    return;
  }
  out << "    " << header << "\n";
  for (const T& item : list.items) {
    out << "      " << describe_item(item) << "\n";
  }
  if (list.count > list.items.size()) {
    out << "      ... and " << (list.count - list.items.size()) << " more\n";
  }
}

}  // namespace

bool ValidationReport::ok() const {
  return uv_shape_error.empty() && face_index_errors.empty() && uv_index_errors.empty() &&
         non_finite_vertices.empty() && non_finite_uvs.empty();
}

std::vector<std::string> ValidationReport::errors() const {
  std::vector<std::string> out;
  if (!uv_shape_error.empty()) {
    out.push_back(uv_shape_error);
  }
  if (!face_index_errors.empty()) {
    out.push_back(plural(face_index_errors.count, "face index", "face indices") + " out of range (first: " +
                  describe(face_index_errors.items.front(), "vertex", num_vertices, "vertices") + ")");
  }
  if (!uv_index_errors.empty()) {
    out.push_back(plural(uv_index_errors.count, "UV index", "UV indices") +
                  " out of range (first: " + describe(uv_index_errors.items.front(), "UV", num_uvs, "UVs") + ")");
  }
  if (!non_finite_vertices.empty()) {
    out.push_back(plural(non_finite_vertices.count, "non-finite vertex coordinate", "non-finite vertex coordinates") +
                  " (first: " + describe(non_finite_vertices.items.front(), false) + ")");
  }
  if (!non_finite_uvs.empty()) {
    out.push_back(plural(non_finite_uvs.count, "non-finite UV coordinate", "non-finite UV coordinates") +
                  " (first: " + describe(non_finite_uvs.items.front(), true) + ")");
  }
  return out;
}

std::vector<std::string> ValidationReport::problems() const {
  std::vector<std::string> out;
  if (!topology_checked) {
    return out;
  }
  if (!degenerate_faces.empty()) {
    out.push_back(plural(degenerate_faces.count, "degenerate face", "degenerate faces") +
                  " (first: " + describe(degenerate_faces.items.front()) + ")");
  }
  if (!non_manifold_edges.empty()) {
    out.push_back(plural(non_manifold_edges.count, "non-manifold edge", "non-manifold edges") +
                  " (first: " + describe(non_manifold_edges.items.front()) + ")");
  }
  if (!non_manifold_vertices.empty()) {
    out.push_back(plural(non_manifold_vertices.count, "non-manifold vertex", "non-manifold vertices") +
                  " (first: " + describe(non_manifold_vertices.items.front()) + ")");
  }
  if (!orientation_conflicts.empty()) {
    out.push_back(plural(orientation_conflicts.count, "edge with inconsistent orientation",
                         "edges with inconsistent orientation") +
                  " (first: " + describe(orientation_conflicts.items.front()) + ")");
  }
  if (!orientable) {
    out.push_back("not orientable");
  }
  if (!isolated_vertices.empty()) {
    out.push_back(plural(isolated_vertices.count, "isolated vertex", "isolated vertices") + " (first: vertex " +
                  std::to_string(isolated_vertices.items.front()) + ")");
  }
  return out;
}

ValidationReport validate(const TriMesh& mesh, const ValidateOptions& opts) {
  ValidationReport r;
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  const int nuv = static_cast<int>(mesh.UV.rows());
  const std::size_t cap = opts.max_listed;
  r.num_vertices = nv;
  r.num_faces = nf;
  r.num_uvs = nuv;

  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      if (v < 0 || v >= nv) {
        add(r.face_index_errors, IndexProblem{f, k, v}, cap);
      }
    }
  }
  if (nuv > 0 && mesh.FUV.rows() != nf) {
    r.uv_shape_error = "FUV has " + std::to_string(mesh.FUV.rows()) + " rows but F has " + std::to_string(nf);
  } else if (nuv == 0 && mesh.FUV.rows() > 0) {
    r.uv_shape_error = "FUV has " + std::to_string(mesh.FUV.rows()) + " rows but UV is empty";
  } else if (nuv > 0) {
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int t = mesh.FUV(f, k);
        if (t < 0 || t >= nuv) {
          add(r.uv_index_errors, IndexProblem{f, k, t}, cap);
        }
      }
    }
  }
  for (int v = 0; v < nv; ++v) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(mesh.V(v, c))) {
        add(r.non_finite_vertices, NonFiniteCoordinate{v, c, mesh.V(v, c)}, cap);
      }
    }
  }
  for (int t = 0; t < nuv; ++t) {
    for (int c = 0; c < 2; ++c) {
      if (!std::isfinite(mesh.UV(t, c))) {
        add(r.non_finite_uvs, NonFiniteCoordinate{t, c, mesh.UV(t, c)}, cap);
      }
    }
  }
  if (r.face_index_errors.empty()) {
    check_topology(mesh, opts, r);
  }
  return r;
}

std::string format_report(const ValidationReport& r, const std::string& name) {
  std::ostringstream out;
  out << name << ": " << plural(static_cast<std::size_t>(r.num_vertices), "vertex", "vertices") << ", "
      << plural(static_cast<std::size_t>(r.num_faces), "face", "faces");
  if (r.topology_checked) {
    out << ", " << plural(static_cast<std::size_t>(r.num_edges), "edge", "edges");
  }
  out << ", " << plural(static_cast<std::size_t>(r.num_uvs), "UV", "UVs") << "\n";
  if (r.topology_checked) {
    out << "  components: " << r.num_components << "\n";
    out << "  Euler characteristic: " << r.euler_characteristic << "\n";
    out << "  boundary: " << plural(static_cast<std::size_t>(r.num_boundary_edges), "edge", "edges") << " in "
        << plural(r.boundary_loop_lengths.count, "loop", "loops");
    if (!r.boundary_loop_lengths.empty()) {
      out << " (lengths";
      for (const int len : r.boundary_loop_lengths.items) {
        out << " " << len;
      }
      if (r.boundary_loop_lengths.count > r.boundary_loop_lengths.items.size()) {
        out << " ...";
      }
      out << ")";
    }
    out << "\n";
    out << "  closed: " << (r.closed ? "yes" : "no") << ", orientable: " << (r.orientable ? "yes" : "no")
        << ", genus: " << (r.genus ? std::to_string(*r.genus) : std::string("-")) << "\n";
  } else {
    out << "  topology not checked: face indices out of range\n";
  }

  const auto errors = r.errors();
  if (errors.empty()) {
    out << "  errors: none\n";
  } else {
    out << "  errors:\n";
    if (!r.uv_shape_error.empty()) {
      out << "    " << r.uv_shape_error << "\n";
    }
    append_list(out, plural(r.face_index_errors.count, "face index", "face indices") + " out of range",
                r.face_index_errors,
                [&](const IndexProblem& p) { return describe(p, "vertex", r.num_vertices, "vertices"); });
    append_list(out, plural(r.uv_index_errors.count, "UV index", "UV indices") + " out of range", r.uv_index_errors,
                [&](const IndexProblem& p) { return describe(p, "UV", r.num_uvs, "UVs"); });
    append_list(out,
                plural(r.non_finite_vertices.count, "non-finite vertex coordinate", "non-finite vertex coordinates"),
                r.non_finite_vertices, [](const NonFiniteCoordinate& c) { return describe(c, false); });
    append_list(out, plural(r.non_finite_uvs.count, "non-finite UV coordinate", "non-finite UV coordinates"),
                r.non_finite_uvs, [](const NonFiniteCoordinate& c) { return describe(c, true); });
  }
  const auto problems = r.problems();
  if (problems.empty()) {
    if (r.topology_checked) {
      out << "  problems: none\n";
    }
  } else {
    out << "  problems:\n";
    append_list(out, plural(r.degenerate_faces.count, "degenerate face", "degenerate faces"), r.degenerate_faces,
                [](const DegenerateFace& d) { return describe(d); });
    append_list(out, plural(r.non_manifold_edges.count, "non-manifold edge", "non-manifold edges"),
                r.non_manifold_edges, [](const NonManifoldEdge& e) { return describe(e); });
    append_list(out, plural(r.non_manifold_vertices.count, "non-manifold vertex", "non-manifold vertices"),
                r.non_manifold_vertices, [](const NonManifoldVertex& v) { return describe(v); });
    append_list(out,
                plural(r.orientation_conflicts.count, "edge with inconsistent orientation",
                       "edges with inconsistent orientation"),
                r.orientation_conflicts, [](const OrientationConflict& o) { return describe(o); });
    if (!r.orientable) {
      out << "    not orientable\n";
    }
    append_list(out, plural(r.isolated_vertices.count, "isolated vertex", "isolated vertices"), r.isolated_vertices,
                [](int v) { return "vertex " + std::to_string(v); });
  }
  return out.str();
}

void require_valid_face_indices(const TriMesh& mesh, const std::string& where) {
  const int nv = mesh.num_vertices();
  for (int f = 0; f < mesh.num_faces(); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      if (v < 0 || v >= nv) {
        throw InvalidInput(error_message(where, describe(IndexProblem{f, k, v}, "vertex", nv, "vertices")));
      }
    }
  }
}

void require_valid_indices(const TriMesh& mesh, const std::string& where) {
  require_valid_face_indices(mesh, where);
  const int nf = mesh.num_faces();
  const int nuv = static_cast<int>(mesh.UV.rows());
  if (nuv > 0 && mesh.FUV.rows() != nf) {
    throw InvalidInput(
        error_message(where, "FUV has " + std::to_string(mesh.FUV.rows()) + " rows but F has " + std::to_string(nf)));
  }
  if (nuv == 0 && mesh.FUV.rows() > 0) {
    throw InvalidInput(error_message(where, "FUV has " + std::to_string(mesh.FUV.rows()) + " rows but UV is empty"));
  }
  if (nuv == 0) {
    return;
  }
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int t = mesh.FUV(f, k);
      if (t < 0 || t >= nuv) {
        throw InvalidInput(error_message(where, describe(IndexProblem{f, k, t}, "UV", nuv, "UVs")));
      }
    }
  }
}

}  // namespace unfurl
