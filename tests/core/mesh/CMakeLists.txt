target_sources(unfurl_tests PRIVATE
  topology_test.cpp
  validate_test.cpp
  uv_charts_test.cpp
  uv_outline_test.cpp
  orientation_test.cpp
  sphere_mesh_test.cpp)
