target_sources(unfurl_core PRIVATE
  parametric_surface.cpp
  surface_normal.cpp
  fundamental_forms.cpp
  param_checks.cpp
  revolution_surface.cpp
  ruled_surface.cpp
  cylinder.cpp
  cone.cpp
  sphere.cpp
  torus.cpp
  landscape.cpp
  shoe_last.cpp
  sampled_grid.cpp
  builtin_surfaces.cpp)
target_sources(unfurl_core PRIVATE
  regular_samples.cpp
  formula/formula_program.cpp
  formula/formula_parser.cpp
  formula/surface_formula.cpp
  formula/formula_surface.cpp
  bspline_surface.cpp)
