#include "overlays.h"

#include <exception>

#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/flatten/flattening.h"
#include "core/flatten/mesh/shortest_edge_path.h"
#include "field_isolines.h"
#include "heat_fields.h"
#include "mesh_picking.h"

namespace unfurl::viewer {

namespace {

const Eigen::Vector3f kIsolineColor{0.8f, 0.1f, 0.7f};
const Eigen::Vector3f kParallelColor{1.0f, 0.55f, 0.0f};

const Chart* selected_chart(const AppState& state) {
  const int k = state.selected_piece;
  if (!state.result || k < 0 || k >= static_cast<int>(state.result->flat.charts.size())) return nullptr;
  return &state.result->flat.charts[static_cast<size_t>(k)];
}

// The draft curve: a cross at each clicked vertex, shortest edge paths between them, and the path on
// to the hovered vertex (or a cross on it when nothing is clicked yet).
std::vector<render::Segment3> draft_segments(const TriMesh& mesh, const MeshGraph& g, const std::vector<int>& clicked,
                                             std::optional<int> hover) {
  std::vector<render::Segment3> out;
  const double size = 1.5 * g.mean_edge;
  auto add = [&](const std::vector<render::Segment3>& s) { out.insert(out.end(), s.begin(), s.end()); };
  std::vector<int> stops = clicked;
  if (hover) stops.push_back(*hover);
  for (size_t k = 0; k < stops.size(); ++k) {
    if (k < clicked.size() || clicked.empty()) add(vertex_marker(mesh, stops[k], size));
    if (k > 0) add(path_segments(mesh, shortest_edge_path(g, stops[k - 1], stops[k])));
  }
  return out;
}

}  // namespace

std::vector<std::string> isoline_fields(const FlattenOutput& result) {
  std::vector<std::string> out = {kDistanceField};
  const LoadedSource& src = *result.source;
  const FieldSource fs{&result.flat, src.grid ? &*src.grid : nullptr, src.surface.get()};
  for (const std::string& f : available_fields(fs, FieldLocation::vertex)) out.push_back(f);
  return out;
}

std::vector<int> initial_curve_vertices(const Chart& chart) {
  const ChartFigures& fig = chart.figures;
  // A mesh piece reports its resolved path: rows of the source mesh, which are the flattening's vertex rows.
  if (const auto* path = std::get_if<VertexPath>(&fig.initial_curve)) return path->vertices;
  const auto* iso = std::get_if<InitialCurve>(&fig.initial_curve);
  if (!iso) return {};
  const InitialCurve c = *iso;
  std::vector<int> out;
  if (fig.i1 < fig.i0 || fig.j1 < fig.j0) return {};
  const int nj = fig.j1 - fig.j0 + 1;
  // Grid charts hold their rectangle's points in local rows (i - i0) * nj + (j - j0) (grid_chart).
  auto add = [&](int i, int j) {
    const size_t local = static_cast<size_t>((i - fig.i0) * nj + (j - fig.j0));
    if (local < chart.source_vertex.size()) out.push_back(chart.source_vertex[local]);
  };
  if (c.family == InitialCurve::Family::U) {
    if (c.index >= fig.i0 && c.index <= fig.i1)
      for (int j = fig.j0; j <= fig.j1; ++j) add(c.index, j);
  } else if (c.index >= fig.j0 && c.index <= fig.j1) {
    for (int i = fig.i0; i <= fig.i1; ++i) add(i, c.index);
  }
  return out;
}

Eigen::VectorXd isoline_values(const FlattenOutput& result, const std::string& field, int selected) {
  const Flattening& flat = result.flat;
  if (field == kDistanceField) {
    const bool has = selected >= 0 && selected < static_cast<int>(flat.charts.size());
    const std::vector<int> curve = has ? initial_curve_vertices(flat.charts[static_cast<size_t>(selected)])
                                       : std::vector<int>{};
    if (curve.empty())
      throw InvalidInput(error_message("isolines of distance",
                                       "select a piece with an initial curve: the distance is measured from it"));
    return curve_distance(mesh_graph(assembled_mesh(flat)), curve);
  }
  const LoadedSource& src = *result.source;
  const HeatValues h = compute_heat_field(field, flat, src.grid ? &*src.grid : nullptr, src.surface.get());
  if (!h.per_vertex)
    throw InvalidInput(error_message("isolines of " + field, "a face field; isolines need a vertex field"));
  return h.values;
}

void prepare_overlays(AppState& state) {
  OverlayLines& o = state.overlays;
  render::Scene& s = state.scene;
  s.overlays.clear();
  if (!state.result) return;
  const FlattenOutput& r = *state.result;
  const Chart* chart = selected_chart(state);

  // The isolines of the chosen field.
  if (state.isoline_field.empty()) {
    o.isolines.reset();
    o.isolines_key = OverlayKey{};
    o.isoline_segments = 0;
  } else {
    const bool distance = state.isoline_field == kDistanceField;
    const OverlayKey key{state.result_serial, distance && chart ? chart->id : 0, state.isoline_field,
                         state.isoline_levels, {}};
    if (!(key == o.isolines_key)) {
      o.isolines_key = key;  // first: a field that fails is not retried every frame
      o.isolines.reset();
      o.isoline_segments = 0;
      try {
        const Eigen::VectorXd phi = isoline_values(r, state.isoline_field, state.selected_piece);
        const FieldIsolines iso = field_isolines(assembled_mesh(r.flat), phi, state.isoline_levels);
        o.isolines.emplace(iso.segments);
        o.isoline_segments = static_cast<int>(iso.segments.size());
      } catch (const std::exception& e) {
        state.error = e.what();
      }
    }
  }
  if (o.isolines) s.overlays.push_back({&*o.isolines, kIsolineColor, 2.0f});

  // The selected mesh piece: its initial curve and parallels.
  // (A piece of a cut mesh names the cut mesh's vertices, not the shown mesh's.)
  const bool mesh_piece = chart && state.source_graph && r.source->mesh && !r.cut &&
                          std::holds_alternative<VertexPath>(chart->figures.initial_curve);
  if (!mesh_piece) {
    o.piece_curve.reset();
    o.parallels.reset();
    o.piece_key = OverlayKey{};
    o.parallel_segments = o.parallel_levels = 0;
  } else {
    const OverlayKey key{state.result_serial, chart->id, {}, 0, {}};
    if (!(key == o.piece_key)) {
      o.piece_key = key;
      o.piece_curve.reset();
      o.parallels.reset();
      o.parallel_segments = o.parallel_levels = 0;
      try {
        const std::vector<int> path = initial_curve_vertices(*chart);
        o.piece_curve.emplace(path_segments(*r.source->mesh, path));
        const FieldIsolines par =
            piece_parallels(*chart, curve_distance(*state.source_graph, path), state.source_graph->mean_edge);
        o.parallels.emplace(par.segments);
        o.parallel_segments = static_cast<int>(par.segments.size());
        o.parallel_levels = static_cast<int>(par.levels.size());
      } catch (const std::exception& e) {
        state.error = e.what();
      }
    }
  }
  if (o.parallels) s.overlays.push_back({&*o.parallels, kParallelColor, 2.0f});
  if (o.piece_curve) s.overlays.push_back({&*o.piece_curve, s.lines.highlight_color, s.lines.highlight_width});

  // The curve being drawn on a mesh file.
  const bool drawing = state.source_graph && r.source->mesh && (!state.draft.vertices.empty() || state.hover.vertex);
  if (!drawing) {
    o.draft.reset();
    o.draft_key = OverlayKey{};
  } else {
    OverlayKey key{state.result_serial, 0, {}, 0, state.draft.vertices};
    key.vertices.push_back(state.hover.vertex.value_or(-1));
    if (!(key == o.draft_key)) {
      o.draft_key = key;
      o.draft.reset();
      try {
        o.draft.emplace(draft_segments(*r.source->mesh, *state.source_graph, state.draft.vertices, state.hover.vertex));
      } catch (const std::exception& e) {
        state.error = e.what();
      }
    }
  }
  if (o.draft) s.overlays.push_back({&*o.draft, s.lines.highlight_color, 3.0f});
  prepare_curve_overlays(state);  // the curve tool's curves, over the rest
}

}  // namespace unfurl::viewer
