target_sources(unfurl_tests PRIVATE lscm_test.cpp arap_test.cpp)
target_sources(unfurl_tests PRIVATE tutte_embedding_test.cpp flip_free_test.cpp)
