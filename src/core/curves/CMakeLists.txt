target_sources(unfurl_core PRIVATE
  cut_along_curves.cpp
  surface_curve.cpp)
