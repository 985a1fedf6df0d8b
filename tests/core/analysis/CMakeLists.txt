target_sources(unfurl_tests PRIVATE distortion_test.cpp)
