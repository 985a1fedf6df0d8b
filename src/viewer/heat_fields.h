#pragma once
/// The heat-map fields of the viewer: exactly the core's named scalar fields
/// (src/core/analysis/scalar_fields.h, the same set as `unfurl render --view heat:<field>`), with
/// what the heat style needs to show each one.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <utility>

#include "core/analysis/scalar_fields.h"
#include "core/flatten/flattening.h"
#include "core/surface/parametric_surface.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::viewer {

/// A computed field: one value per face or per vertex of the flattening's mesh, NaN where undefined,
/// and the field's description (colour scale, legend, fixed range: render::apply_field_style).
struct HeatValues {
  Eigen::VectorXd values;
  bool per_vertex = false;
  const FieldInfo* info = nullptr;  ///< into scalar_fields()
};

/// Computes field `name` (scalar_fields()) on `flat`; grid and surface, when given, make the
/// curvature fields exact. Throws InvalidInput naming the field when it is unknown or what it needs
/// is missing.
HeatValues compute_heat_field(const std::string& name, const Flattening& flat, const SampledGrid* grid,
                              const ParametricSurface* surface);

}  // namespace unfurl::viewer
