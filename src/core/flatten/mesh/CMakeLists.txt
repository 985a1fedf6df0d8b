# Mesh methods: LSCM, ARAP and what they share (triangle frames, the opened grid); the first seed on
# meshes (graph, curves, growth, relaxation, piece driver).
target_sources(unfurl_core PRIVATE lscm.cpp open_grid.cpp arap.cpp triangle_frame.cpp vertex_uv_flattening.cpp
  mesh_graph.cpp shortest_edge_path.cpp mesh_curve.cpp mesh_growth.cpp mesh_relax.cpp mesh_pieces.cpp)
