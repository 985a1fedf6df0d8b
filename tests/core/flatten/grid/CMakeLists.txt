target_sources(unfurl_tests PRIVATE catmull_test.cpp angle_preserver_test.cpp geodesic_test.cpp revolution_test.cpp pieces_test.cpp
  centroid_stencil_test.cpp develop_centroid_test.cpp dispersion_test.cpp piece_mesh_test.cpp relax_test.cpp relax_defaults_test.cpp
  paper_figures_test.cpp)
