target_sources(unfurl_tests PRIVATE
  cut_along_curves_test.cpp
  surface_curve_test.cpp)
