target_sources(unfurl_tests PRIVATE)
