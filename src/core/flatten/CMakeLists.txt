# Flattening: the result type and the method table here; the methods and their parts in rooms.
target_sources(unfurl_core PRIVATE registry.cpp memory_estimate.cpp flatten_cut.cpp)
add_subdirectory(grid)
add_subdirectory(mesh)
add_subdirectory(energy)
add_subdirectory(charts)
