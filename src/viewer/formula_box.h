#pragma once
/// The surface panel's formula box as a plain function (no ImGui): the text is compiled as it is
/// typed; a text that makes a surface regular on its grid replaces the shown surface and re-samples
/// it, any other keeps the last good surface and says why, with the column of the fault.
#include <string>

#include "app_state.h"

namespace unfurl::viewer {

/// The formula shown when the box is first opened: a helicoid.
extern const char* const kDefaultFormula;

/// Sets state.formula_text to `text` and compiles it (statements one per line or ';'-separated, as
/// a .surface file: surface_formula.h). On success: state.surface becomes the formula (its label,
/// the box's text, the parameters kept that it still has, the grid kept), formula_params its
/// parameters, formula_error empty, and a re-flattening is requested; returns true. On a fault
/// (FormulaError with its column, a missing domain, a singular sample on the grid): formula_error
/// holds the one-line message, the shown surface stays; returns false. A text equal to the shown
/// formula changes nothing (returns false).
bool apply_formula_text(AppState& state, const std::string& text);

}  // namespace unfurl::viewer
