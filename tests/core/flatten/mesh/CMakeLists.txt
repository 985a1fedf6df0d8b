target_sources(unfurl_tests PRIVATE lscm_test.cpp lscm_solver_test.cpp arap_test.cpp)
target_sources(unfurl_tests PRIVATE lae_test.cpp)
target_sources(unfurl_tests PRIVATE tutte_embedding_test.cpp)
target_sources(unfurl_tests PRIVATE flip_free_test.cpp)
