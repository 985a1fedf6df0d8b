#include "core/surface/builtin_surfaces.h"

#include <algorithm>
#include <functional>

#include "core/error.h"
#include "core/surface/cone.h"
#include "core/surface/cylinder.h"
#include "core/surface/landscape.h"
#include "core/surface/shoe_last.h"
#include "core/surface/sphere.h"
#include "core/surface/torus.h"

namespace unfurl {

namespace {
using Params = std::map<std::string, double>;

struct Entry {
  std::string name;
  std::string doc;
  std::vector<SurfaceParamInfo> params;
  std::pair<int, int> grid;
  std::function<SurfacePtr(const Params&)> make;  // receives every parameter, defaults filled in
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> kEntries = {
      {"cylinder", "circular cylinder about z (developable: a rectangle)",
       {{"radius", 50, "mm", "radius R"}, {"height", 120, "mm", "height H"}, {"sweep", 360, "deg", "angular extent"}},
       {65, 25},
       [](const Params& p) { return make_cylinder({p.at("radius"), p.at("height"), p.at("sweep")}); }},
      {"cone", "right circular cone, apex up, cut short of the apex (developable: a disc sector)",
       {{"height", 100, "mm", "apex to base height H"},
        {"half_angle", 30, "deg", "half-angle alpha at the apex"},
        {"apex_cut", 0.1, "", "fraction of the slant length left out at the apex"},
        {"sweep", 360, "deg", "angular extent"}},
       {65, 21},
       [](const Params& p) {
         return make_cone({p.at("height"), p.at("half_angle"), p.at("apex_cut"), p.at("sweep")});
       }},
      {"hemisphere", "half sphere between two meridians, longitudes -90..90 (Bennis' hemisphere)",
       {{"radius", 50, "mm", "radius R"}, {"max_latitude", 90, "deg", "latitudes span -max..max"}},
       {33, 33},
       [](const Params& p) { return make_hemisphere({p.at("radius"), p.at("max_latitude")}); }},
      {"sphere", "whole sphere, longitude u, latitude v",
       {{"radius", 50, "mm", "radius R"}, {"max_latitude", 90, "deg", "latitudes span -max..max"}},
       {65, 33},
       [](const Params& p) { return make_sphere({p.at("radius"), p.at("max_latitude")}); }},
      {"torus", "torus about z (elliptic outside, hyperbolic inside)",
       {{"radius", 60, "mm", "axis to tube centre R"}, {"tube", 20, "mm", "tube radius"}},
       {97, 33},
       [](const Params& p) { return make_torus({p.at("radius"), p.at("tube")}); }},
      {"landscape", "height field with several sharp peaks (Azariadis Fig. 4 style)",
       {{"size", 200, "mm", "side of the square"},
        {"peak_height", 40, "mm", "height of the tallest peak"},
        {"sharpness", 1, "", "> 1 narrows the peaks"}},
       {81, 81},
       [](const Params& p) { return make_landscape({p.at("size"), p.at("peak_height"), p.at("sharpness")}); }},
      {"shoe-last", "closed-toe shoe last, 270 x 100 mm by default (Bennis Fig. 14)",
       {{"length", 270, "mm", "heel to toe length (scales the last)"},
        {"width_ratio", 0.37, "", "ball width / length"},
        {"heel_lift", 0.075, "", "heel seat lift / length"},
        {"toe_spring", 0.055, "", "toe spring / length"}},
       {81, 41},
       [](const Params& p) {
         return make_shoe_last({p.at("length"), p.at("width_ratio"), p.at("heel_lift"), p.at("toe_spring")});
       }},
  };
  return kEntries;
}

const Entry& find_entry(const std::string& name) {
  for (const Entry& e : entries())
    if (e.name == name) return e;
  std::string list;
  for (const Entry& e : entries()) list += (list.empty() ? "" : ", ") + e.name;
  throw InvalidInput(error_message(name, "unknown surface (built-ins: " + list + ")"));
}
}  // namespace

const std::vector<std::string>& builtin_surface_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n;
    for (const Entry& e : entries()) n.push_back(e.name);
    return n;
  }();
  return kNames;
}

bool is_builtin_surface(const std::string& name) {
  const auto& n = builtin_surface_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

std::string builtin_surface_doc(const std::string& name) { return find_entry(name).doc; }

std::vector<SurfaceParamInfo> builtin_surface_params(const std::string& name) { return find_entry(name).params; }

std::pair<int, int> builtin_default_grid(const std::string& name) { return find_entry(name).grid; }

SurfacePtr make_builtin_surface(const std::string& name, const Params& params) {
  const Entry& e = find_entry(name);
  Params all;
  for (const SurfaceParamInfo& p : e.params) all[p.name] = p.default_value;
  for (const auto& [key, value] : params) {
    if (!all.count(key)) {
      std::string list;
      for (const SurfaceParamInfo& p : e.params) list += (list.empty() ? "" : ", ") + p.name;
      throw InvalidInput(error_message(name, "unknown parameter '" + key + "' (parameters: " + list + ")"));
    }
    all[key] = value;
  }
  return e.make(all);
}

}  // namespace unfurl
