# The grid methods of Bennis, Vezien and Igelsias (1991) on sampled parametric surfaces.
target_sources(unfurl_core PRIVATE initial_curve.cpp catmull.cpp angle_preserver.cpp grid_piece.cpp piece_growth.cpp revolution.cpp
  geodesic.cpp pieces.cpp last_regions.cpp centroid_candidates.cpp centroid_stencil.cpp check_piece.cpp dispersion.cpp
  piece_edge_error.cpp piece_mesh.cpp develop_centroid.cpp relax.cpp)
