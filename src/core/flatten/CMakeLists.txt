target_sources(unfurl_core PRIVATE catmull.cpp methods.cpp)
