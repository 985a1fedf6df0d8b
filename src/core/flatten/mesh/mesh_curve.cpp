#include "core/flatten/mesh/mesh_curve.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <unordered_set>

#include "core/error.h"
#include "core/curves/surface_curve.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "core/io/surface_curves_json.h"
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

namespace {

// FILE:K: a name other than "v" or "p", a colon, digits.
bool is_file_curve_text(const std::string& t) {
  const size_t colon = t.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == t.size()) return false;
  if (colon == 1 && (t[0] == 'v' || t[0] == 'p')) return false;
  if (t.size() >= 2 && (t[0] == 'u' || t[0] == 'v') && t[1] == '=') return false;  // an isoparametric, u=I:A-B
  return t.find_first_not_of("0123456789", colon + 1) == std::string::npos;
}

}  // namespace

bool is_mesh_curve_text(const std::string& t) {
  return (t.size() >= 2 && (t[0] == 'v' || t[0] == 'p') && t[1] == ':') || is_file_curve_text(t);
}

std::string describe_mesh_curve(const MeshCurve& c) {
  if (c.kind == MeshCurve::Kind::Vertices) return describe_vertex_path(c.vertices);
  if (c.kind == MeshCurve::Kind::File) return c.file + ":" + std::to_string(c.index);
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
  if (is_file_curve_text(text)) {
    const size_t colon = text.rfind(':');
    double k = 0;
    if (!text::parse_double(text.substr(colon + 1), k) || k > std::numeric_limits<int>::max())
      throw InvalidInput(error_message("curve " + text, "'" + text.substr(colon + 1) + "' is not a curve index"));
    c.kind = MeshCurve::Kind::File;
    c.file = text.substr(0, colon);
    c.index = static_cast<int>(k);
    return c;
  }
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

void load_file_curve(MeshCurve& c, const TriMesh& mesh) {
  const SurfaceCurveSet set = read_surface_curves(c.file);
  check_surface_curves(mesh, set, c.file);
  if (c.index >= static_cast<int>(set.curves.size()))
    throw InvalidInput(error_message(c.file, "has no curve " + std::to_string(c.index) + " (it has " +
                                                 std::to_string(set.curves.size()) + ", numbered from 0)"));
  const SurfaceCurve& curve = set.curves[static_cast<size_t>(c.index)];
  c.points.clear();
  for (const SurfacePoint& p : curve.points) c.points.push_back(position(mesh, p));
  c.closed = curve.closed;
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
    if (c.kind == MeshCurve::Kind::File && c.points.empty())
      throw InvalidInput(error_message(where, "the curves file was not read (load_file_curve)"));
    for (const Eigen::Vector3d& p : c.points) {
      Eigen::Index best = 0;
      (m.V.rowwise() - p.transpose()).rowwise().squaredNorm().minCoeff(&best);
      picks.push_back(static_cast<int>(best));
    }
  }
  if (c.kind == MeshCurve::Kind::File && c.closed) picks.push_back(picks.front());
  std::vector<int> path = {picks.front()};
  EdgePathSearch search(g);
  for (size_t k = 1; k < picks.size(); ++k) {
    if (picks[k] == path.back()) continue;
    const std::vector<int> seg = search.path(path.back(), picks[k]);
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
