# Mesh methods: LSCM, ARAP and what they share (triangle frames, the opened grid).
target_sources(unfurl_core PRIVATE lscm.cpp open_grid.cpp arap.cpp triangle_frame.cpp vertex_uv_flattening.cpp)
# The flip-free start (Tutte) and the method built on it.
target_sources(unfurl_core PRIVATE tutte_embedding.cpp flip_free.cpp)
