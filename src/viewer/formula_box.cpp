#include "formula_box.h"

#include "core/error.h"
#include "core/surface/regular_samples.h"

namespace unfurl::viewer {

const char* const kDefaultFormula =
    "# a helicoid; edit, and the surface follows\n"
    "c = 20\n"
    "x = v*cos(u)\n"
    "y = v*sin(u)\n"
    "z = c*u\n"
    "domain = 0:2*pi, -30:30\n";

bool apply_formula_text(AppState& state, const std::string& text) {
  state.formula_text = text;
  if (state.use_formula && state.surface.formula == text && state.formula_error.empty()) return false;
  SurfaceSpec spec = state.surface;
  spec.formula = text;
  if (state.surface.formula.empty()) spec = SurfaceSpec{"formula", {}, 0, 0, text, state.surface.domain};
  try {
    // Parameters the new text no longer has are dropped (they would be refused as unknown).
    auto surface = std::static_pointer_cast<const FormulaSurface>(
        make_spec_surface(SurfaceSpec{spec.name, {}, spec.nu, spec.nv, text, spec.domain}));
    std::map<std::string, double> kept;
    for (const FormulaParam& p : surface->params())
      if (auto it = spec.params.find(p.name); it != spec.params.end()) kept[p.name] = it->second;
    spec.params = kept;
    surface = std::static_pointer_cast<const FormulaSurface>(make_spec_surface(spec));
    const auto [nu, nv] = spec_grid(spec, *surface);
    require_regular_samples(*surface, nu, nv);
    spec.name = surface->name();
    state.formula_params = surface->params();
  } catch (const InvalidInput& e) {
    state.formula_error = e.what();
    return false;
  }
  state.formula_error.clear();
  state.use_formula = true;
  state.use_mesh = false;
  state.surface = spec;
  state.pieces.specs.clear();  // picked curves index the old grid
  state.selected_piece = -1;
  request_flatten(state);
  return true;
}

}  // namespace unfurl::viewer
