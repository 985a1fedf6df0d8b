target_sources(unfurl_core PRIVATE
  mesh_checks.cpp
  voronoi_area.cpp
  vertex_normals.cpp
  mesh_curvature.cpp
  shape_operator.cpp
  mesh_gradient.cpp
  laplace_beltrami.cpp
  isolines.cpp
  mesh_divergence.cpp
  heat_geodesic.cpp
  polyline_curvature.cpp
  overlapping_boxes.cpp
  flat_triangles_meet.cpp)
