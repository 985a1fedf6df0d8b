#pragma once
/// The lines the viewer draws over the surface besides the seams (AppState::overlays, drawn through
/// render::Scene::overlays): on a mesh file the curve being drawn (clicked vertices joined by shortest
/// edge paths, and the path to the vertex under the cursor), the selected mesh piece's initial curve
/// and its parallels (field_isolines.h), and the isolines of the chosen vertex field.
#include <string>
#include <vector>

#include "app_state.h"
#include "field_isolines.h"

namespace unfurl::viewer {

/// The isoline fields for a result: "distance", then the vertex fields of scalar_fields() that
/// available_fields gives for it.
std::vector<std::string> isoline_fields(const FlattenOutput& result);

/// The initial curve of a chart as rows of the flattening's vertices (its charts' source_vertex): a
/// mesh piece's vertex path ("v:..."), or a grid piece's isoparametric within its rectangle; empty for
/// a chart without an initial curve.
std::vector<int> initial_curve_vertices(const Chart& chart);

/// The values of isoline field `field` on the vertices of assembled_mesh(result.flat): a vertex field of
/// scalar_fields(), or kDistanceField from the initial curve of chart `selected`. Throws InvalidInput
/// naming the field when it is a face field, unknown, or distance without a selected piece that has
/// an initial curve.
Eigen::VectorXd isoline_values(const FlattenOutput& result, const std::string& field, int selected);

/// Rebuilds the overlay lines whose inputs changed (only those) and lists them in state.scene.overlays.
/// Errors (a field that cannot be shown as isolines) go to state.error, once per change. Needs a
/// current context.
void prepare_overlays(AppState& state);

}  // namespace unfurl::viewer
