target_sources(unfurl_tests PRIVATE
  surface_curve_test.cpp)
