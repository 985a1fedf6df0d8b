target_sources(unfurl_core PRIVATE
  topology.cpp
  validate.cpp
  uv_charts.cpp
  uv_outline.cpp
  orientation.cpp
  sphere_mesh.cpp
  mesh_from_lists.cpp)
