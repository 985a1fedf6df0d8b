target_sources(unfurl_tests PRIVATE catmull_test.cpp)
