#include "heat_fields.h"

#include "core/analysis/scalar_fields.h"

namespace unfurl::viewer {

HeatValues compute_heat_field(const std::string& name, const Flattening& flat, const SampledGrid* grid,
                              const ParametricSurface* surface) {
  const FieldInfo& info = find_field(name);
  HeatValues out;
  out.values = compute_field(name, FieldSource{&flat, grid, surface});
  out.per_vertex = info.location == FieldLocation::vertex;
  out.info = &info;
  return out;
}

}  // namespace unfurl::viewer
