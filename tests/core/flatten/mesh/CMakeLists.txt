target_sources(unfurl_tests PRIVATE lscm_test.cpp arap_test.cpp mesh_growth_test.cpp mesh_pieces_test.cpp)
