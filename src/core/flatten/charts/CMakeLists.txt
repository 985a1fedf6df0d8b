# Charts (pieces) and their layout.
target_sources(unfurl_core PRIVATE chart.cpp chart_curve.cpp identity.cpp layout_charts.cpp assemble_flattening.cpp check_flattening.cpp piece_meshes.cpp shelf_layout.cpp disc_growth.cpp auto_pieces.cpp seam_length.cpp place_charts.cpp chart_name.cpp match_seams.cpp curve_flat_direction.cpp)
