#include "core/flatten/mesh/mesh_curve.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include "core/error.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/io/text_tokens.h"

namespace unfurl {

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t b = 0;
  for (;;) {
    const size_t e = s.find(sep, b);
    out.push_back(s.substr(b, e == std::string::npos ? std::string::npos : e - b));
    if (e == std::string::npos) return out;
    b = e + 1;
  }
}

std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

}  // namespace

bool is_mesh_curve_text(const std::string& t) { return t.size() >= 2 && (t[0] == 'v' || t[0] == 'p') && t[1] == ':'; }

std::string describe_mesh_curve(const MeshCurve& c) {
  if (c.kind == MeshCurve::Kind::Vertices) return describe_vertex_path(c.vertices);
  std::string s = "p:";
  for (size_t k = 0; k < c.points.size(); ++k) {
    if (k) s += '/';
    s += num(c.points[k].x());
    s += ',';
    s += num(c.points[k].y());
    s += ',';
    s += num(c.points[k].z());
  }
  return s;
}

MeshCurve parse_mesh_curve(const std::string& text) {
  const std::string form = "expected v:I,J,... (vertex indices) or p:x,y,z/x,y,z/... (points, mm), two or more";
  if (!is_mesh_curve_text(text)) throw InvalidInput(error_message("curve " + text, form));
  MeshCurve c;
  const std::string body = text.substr(2);
  if (text[0] == 'v') {
    c.kind = MeshCurve::Kind::Vertices;
    for (const std::string& item : split(body, ',')) {
      double v = 0;
      if (!text::parse_double(item, v) || v != std::floor(v) || v < 0 || v > std::numeric_limits<int>::max())
        throw InvalidInput(error_message("curve " + text, "'" + item + "' is not a vertex index; " + form));
      c.vertices.push_back(static_cast<int>(v));
    }
    if (c.vertices.size() < 2) throw InvalidInput(error_message("curve " + text, form));
  } else {
    c.kind = MeshCurve::Kind::Points;
    for (const std::string& item : split(body, '/')) {
      const std::vector<std::string> xyz = split(item, ',');
      Eigen::Vector3d p;
      bool ok = xyz.size() == 3;
      for (size_t k = 0; ok && k < 3; ++k)
        ok = text::parse_double(xyz[k], p[static_cast<Eigen::Index>(k)]) &&
             std::isfinite(p[static_cast<Eigen::Index>(k)]);
      if (!ok) throw InvalidInput(error_message("curve " + text, "'" + item + "' is not a point x,y,z; " + form));
      c.points.push_back(p);
    }
    if (c.points.size() < 2) throw InvalidInput(error_message("curve " + text, form));
  }
  return c;
}

std::vector<int> resolve_mesh_curve(const MeshGraph& g, const MeshCurve& c) {
  const TriMesh& m = *g.mesh;
  const std::string where = "curve " + describe_mesh_curve(c);
  std::vector<int> picks;
  if (c.kind == MeshCurve::Kind::Vertices) {
    for (int v : c.vertices)
      if (v < 0 || v >= m.num_vertices())
        throw InvalidInput(error_message(where, "vertex " + std::to_string(v) + " outside the mesh (0.." +
                                                    std::to_string(m.num_vertices() - 1) + ")"));
    picks = c.vertices;
  } else {
    for (const Eigen::Vector3d& p : c.points) {
      Eigen::Index best = 0;
      (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
      picks.push_back(static_cast<int>(best));
    }
  }
  std::vector<int> path = {picks.front()};
  for (size_t k = 1; k < picks.size(); ++k) {
    if (picks[k] == path.back()) continue;
    const std::vector<int> seg = shortest_edge_path(g, path.back(), picks[k]);
    if (seg.empty())
      throw InvalidInput(error_message(where, "vertices " + std::to_string(path.back()) + " and " +
                                                  std::to_string(picks[k]) + " are not connected on the mesh"));
    path.insert(path.end(), seg.begin() + 1, seg.end());
  }
  if (path.size() < 2) throw InvalidInput(error_message(where, "the curve has fewer than two distinct vertices"));
  std::unordered_set<int> seen;
  for (size_t k = 0; k < path.size(); ++k) {
    const bool closing = k + 1 == path.size() && path[k] == path.front() && path.size() > 3;
    if (!seen.insert(path[k]).second && !closing)
      throw InvalidInput(error_message(where, "the path passes vertex " + std::to_string(path[k]) + " twice"));
  }
  return path;
}

}  // namespace unfurl
