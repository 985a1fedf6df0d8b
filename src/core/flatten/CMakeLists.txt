target_sources(unfurl_core PRIVATE catmull.cpp methods.cpp angle_preserver.cpp grid_piece.cpp piece_growth.cpp revolution.cpp geodesic.cpp pieces.cpp last_regions.cpp relax.cpp relax_energy.cpp)
