target_sources(unfurl_core PRIVATE
  surface_curve.cpp)
