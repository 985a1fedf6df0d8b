target_sources(unfurl_tests PRIVATE lscm_test.cpp lscm_solver_test.cpp arap_test.cpp)
