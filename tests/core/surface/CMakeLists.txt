target_sources(unfurl_tests PRIVATE
  jet_test.cpp
  parametric_surface_test.cpp
  fundamental_forms_test.cpp
  revolution_surface_test.cpp
  ruled_surface_test.cpp
  sampled_grid_test.cpp
  builtin_surfaces_test.cpp
  shoe_last_test.cpp)
target_sources(unfurl_tests PRIVATE
  formula_parser_test.cpp
  formula_surface_test.cpp)
