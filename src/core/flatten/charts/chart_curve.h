#pragma once
/// The initial curve a chart was grown around (Bennis, Vezien and Igelsias 1991, section 2.1: "an
/// isoparametric curve is chosen as the initial curve"), typed: none (methods without one), an
/// isoparametric curve of a sampled grid, or a vertex path on a triangle mesh; and its one text form,
/// shared by the command line, the viewer and the reports. Depends on neither the grid nor the mesh
/// methods: both report their curves in these types.
#include <string>
#include <variant>
#include <vector>

namespace unfurl {

/// An isoparametric initial curve: family U is C_index. (u = u_index) over j in [from, to];
/// family V is C_.index (v = v_index) over i in [from, to].
struct InitialCurve {
  enum class Family { U, V };
  Family family = Family::U;
  int index = 0;
  int from = 0, to = -1;  ///< inclusive index range along the curve; to = -1 means "to the end"

  bool operator==(const InitialCurve&) const = default;
};

/// A path of mesh vertices (0-based rows of the source mesh), as resolved (consecutive vertices are
/// neighbours; a last vertex equal to the first closes it).
struct VertexPath {
  std::vector<int> vertices;

  bool operator==(const VertexPath&) const = default;
};

/// The initial curve of a chart: none, an isoparametric of the grid, or a vertex path of the mesh.
using ChartCurve = std::variant<std::monostate, InitialCurve, VertexPath>;

/// The curve as text: "u=I" or "v=J", with ":FROM-TO" when it has a range (to = -1 printed as "end").
std::string describe_curve(const InitialCurve& c);

/// A vertex path as the text "v:I,J,K" (what a piece reports as its initial curve).
std::string describe_vertex_path(const std::vector<int>& path);

/// The text form of a chart's curve for reports: "" for none, else describe_curve or
/// describe_vertex_path.
std::string describe_chart_curve(const ChartCurve& c);

}  // namespace unfurl
