target_sources(unfurl_tests PRIVATE catmull_test.cpp angle_preserver_test.cpp geodesic_test.cpp revolution_test.cpp pieces_test.cpp relax_test.cpp)
