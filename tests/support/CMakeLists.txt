target_sources(unfurl_tests PRIVATE small_meshes.cpp flat_fit.cpp test_curves.cpp)
