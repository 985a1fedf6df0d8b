target_sources(unfurl_tests PRIVATE lscm_test.cpp lscm_solver_test.cpp arap_test.cpp arap_start_test.cpp)
target_sources(unfurl_tests PRIVATE lae_test.cpp)
target_sources(unfurl_tests PRIVATE tutte_embedding_test.cpp)
target_sources(unfurl_tests PRIVATE flip_free_test.cpp flip_free_stop_test.cpp)
target_sources(unfurl_tests PRIVATE fast_marching_test.cpp mesh_growth_test.cpp mesh_parallels_test.cpp mesh_pieces_test.cpp
                                    relax_step_bound_test.cpp)
target_sources(unfurl_tests PRIVATE file_curve_test.cpp)
target_sources(unfurl_tests PRIVATE shortest_edge_path_test.cpp free_region_sweep_test.cpp)
