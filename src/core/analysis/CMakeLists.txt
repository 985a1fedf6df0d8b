target_sources(unfurl_core PRIVATE affine_distortion.cpp distortion.cpp scalar_fields.cpp)
