#include "core/io/surface_curves_json.h"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>

#include "core/error.h"
#include "core/io/mesh_file.h"

namespace unfurl {

namespace {

using nlohmann::json;

class Reader {
 public:
  explicit Reader(const std::string& name) : name_(name) {}

  [[noreturn]] void fail(const std::string& where, const std::string& reason) const {
    throw InvalidInput(error_message(name_ + (where.empty() ? "" : ": " + where), reason));
  }

  void only_keys(const json& obj, const std::set<std::string>& allowed, const std::string& where) const {
    for (auto it = obj.begin(); it != obj.end(); ++it)
      if (!allowed.count(it.key())) {
        std::string list;
        for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
        fail(where, "unknown key \"" + it.key() + "\" (expected " + list + ")");
      }
  }

  int index(const json& v, const std::string& where, const std::string& what) const {
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > std::numeric_limits<int>::max())
      fail(where, what + " must be an integer from 0 to " + std::to_string(std::numeric_limits<int>::max()));
    return static_cast<int>(v.get<long long>());
  }

  double number(const json& v, const std::string& where, const std::string& what) const {
    if (!v.is_number()) fail(where, what + " must be a number");
    const double x = v.get<double>();
    if (!std::isfinite(x)) fail(where, what + " must be finite");
    return x;
  }

  SurfacePoint point(const json& p, const std::string& where) const {
    if (!p.is_object()) fail(where, "a point must be an object: {\"vertex\": I}, {\"edge\": [A, B], \"t\": T} or {\"face\": F, \"bary\": [A, B, C]}");
    if (p.contains("vertex")) {
      only_keys(p, {"vertex"}, where);
      return SurfacePoint::at_vertex(index(p["vertex"], where, "\"vertex\""));
    }
    if (p.contains("edge")) {
      only_keys(p, {"edge", "t"}, where);
      const json& e = p["edge"];
      if (!e.is_array() || e.size() != 2) fail(where, "\"edge\" must be a pair of vertex indices [A, B]");
      if (!p.contains("t")) fail(where, "an edge point needs \"t\", its parameter from the first vertex (0) to the second (1)");
      return SurfacePoint::on_edge(index(e[0], where, "an edge's vertex"), index(e[1], where, "an edge's vertex"),
                                   number(p["t"], where, "\"t\""));
    }
    if (p.contains("face")) {
      only_keys(p, {"face", "bary"}, where);
      const json& b = p.contains("bary") ? p["bary"] : json();
      if (!b.is_array() || b.size() != 3) fail(where, "a face point needs \"bary\": three barycentric coordinates");
      return SurfacePoint::in_face(index(p["face"], where, "\"face\""),
                                   Eigen::Vector3d(number(b[0], where, "\"bary\""), number(b[1], where, "\"bary\""),
                                                   number(b[2], where, "\"bary\"")));
    }
    fail(where, "a point needs \"vertex\", \"edge\" or \"face\"");
  }

  SurfaceCurveSet set(const json& doc) const {
    if (!doc.is_object()) fail("", "a curves file is one JSON object with \"format\": \"unfurl-curves\"");
    only_keys(doc, {"format", "version", "vertex_count", "curves"}, "");
    if (!doc.contains("format") || doc["format"] != "unfurl-curves") fail("", "\"format\" must be \"unfurl-curves\"");
    if (!doc.contains("version") || doc["version"] != 1) fail("", "\"version\" must be 1 (the only version this build reads)");
    if (!doc.contains("vertex_count")) fail("", "\"vertex_count\" (the vertex count of the mesh the curves are on) is missing");
    SurfaceCurveSet out;
    out.vertex_count = index(doc["vertex_count"], "", "\"vertex_count\"");
    if (!doc.contains("curves") || !doc["curves"].is_array()) fail("", "\"curves\" must be an array");
    const json& curves = doc["curves"];
    for (size_t k = 0; k < curves.size(); ++k) {
      const std::string where = "curve " + std::to_string(k);
      const json& c = curves[k];
      if (!c.is_object()) fail(where, "a curve must be an object with \"points\"");
      only_keys(c, {"name", "closed", "points"}, where);
      SurfaceCurve curve;
      if (c.contains("name")) {
        if (!c["name"].is_string()) fail(where, "\"name\" must be a string");
        curve.name = c["name"].get<std::string>();
      }
      if (c.contains("closed")) {
        if (!c["closed"].is_boolean()) fail(where, "\"closed\" must be true or false");
        curve.closed = c["closed"].get<bool>();
      }
      if (!c.contains("points") || !c["points"].is_array()) fail(where, "\"points\" must be an array");
      const json& pts = c["points"];
      for (size_t i = 0; i < pts.size(); ++i) curve.points.push_back(point(pts[i], where + " point " + std::to_string(i)));
      out.curves.push_back(std::move(curve));
    }
    return out;
  }

 private:
  std::string name_;
};

}  // namespace

SurfaceCurveSet parse_surface_curves(std::string_view text, const std::string& name) {
  json doc;
  try {
    doc = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    std::string what = e.what();
    const auto colon = what.find(": ");  // drop nlohmann's "[json.exception.parse_error.101] " prefix
    if (what.rfind("[json.exception", 0) == 0 && colon != std::string::npos) what = what.substr(what.find(' ') + 1);
    throw IoError(error_message(name, "not JSON: " + what));
  }
  return Reader(name).set(doc);
}

SurfaceCurveSet read_surface_curves(const std::string& path) { return parse_surface_curves(read_file_bytes(path), path); }

std::string surface_curves_text(const SurfaceCurveSet& set) {
  json curves = json::array();
  for (const SurfaceCurve& c : set.curves) {
    json pts = json::array();
    for (const SurfacePoint& p : c.points) {
      switch (p.kind) {
        case SurfacePoint::Kind::Vertex:
          pts.push_back({{"vertex", p.v0}});
          break;
        case SurfacePoint::Kind::Edge:
          pts.push_back({{"edge", {p.v0, p.v1}}, {"t", p.t}});
          break;
        case SurfacePoint::Kind::Face:
          pts.push_back({{"face", p.face}, {"bary", {p.bary(0), p.bary(1), p.bary(2)}}});
          break;
      }
    }
    curves.push_back({{"name", c.name}, {"closed", c.closed}, {"points", std::move(pts)}});
  }
  const json doc = {{"format", "unfurl-curves"}, {"version", 1}, {"vertex_count", set.vertex_count}, {"curves", std::move(curves)}};
  return doc.dump(1) + "\n";
}

void write_surface_curves(const std::string& path, const SurfaceCurveSet& set) {
  write_file_bytes(path, surface_curves_text(set));
}

}  // namespace unfurl
