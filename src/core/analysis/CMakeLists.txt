target_sources(unfurl_core PRIVATE affine_distortion.cpp distortion.cpp field_range.cpp scalar_fields.cpp)
