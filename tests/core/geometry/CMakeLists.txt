target_sources(unfurl_tests PRIVATE
  sampled_mesh.cpp
  mesh_curvature_test.cpp
  laplace_beltrami_test.cpp
  shape_operator_test.cpp
  mesh_gradient_test.cpp
  isolines_test.cpp
  heat_geodesic_test.cpp
  polyline_curvature_test.cpp
  vertex_normals_test.cpp
  overlapping_boxes_test.cpp
  flat_triangles_meet_test.cpp
  cross2_test.cpp)
