#include "core/flatten/charts/chart_curve.h"

namespace unfurl {

std::string describe_curve(const InitialCurve& c) {
  std::string s(c.family == InitialCurve::Family::U ? "u=" : "v=");
  s.append(std::to_string(c.index));
  if (c.from != 0 || c.to != -1) {
    s.push_back(':');
    s.append(std::to_string(c.from));
    s.push_back('-');
    s.append(c.to < 0 ? std::string("end") : std::to_string(c.to));
  }
  return s;
}

std::string describe_vertex_path(const std::vector<int>& path) {
  std::string s = "v:";
  for (size_t k = 0; k < path.size(); ++k) {
    if (k) s += ',';
    s += std::to_string(path[k]);
  }
  return s;
}

std::string describe_chart_curve(const ChartCurve& c) {
  if (const auto* iso = std::get_if<InitialCurve>(&c)) return describe_curve(*iso);
  if (const auto* path = std::get_if<VertexPath>(&c)) return describe_vertex_path(path->vertices);
  return {};
}

}  // namespace unfurl
