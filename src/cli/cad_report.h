#pragma once
/// The report of a CAD file's flattening: its faces (kind, charts, trim, outline) and the seams
/// along the edges shared by two faces (flat lengths on both sides against the 3D length).
#include <nlohmann/json.hpp>
#include <ostream>

#include "core/cad/flatten_cad.h"

namespace unfurl::cli {

/// {"file", "faces": [{"face", "join" (its index in "joins", or null), "kind", "reversed", "charts": [first, count],
/// "trimmed", "outside_quads", "clipped_quads", "outline_3d_mm", "outline_flat_mm", "outline_gap_mm"}],
/// "joins": [{"faces", "joined_edges", "open_edges", "charts": [first, count], "vertices", "triangles", "disc",
/// "boundary_loops", "euler_characteristic"}], "seams": [{"edge", "faces", "length_3d_mm", "flat_length_mm",
/// "difference_mm"}]} (the welded edges of a join are no seams).
nlohmann::json cad_json(const CadModel& model, const CadFlattening& f);

/// One line per face, per join (its welded edges and the seams left inside it) and per seam, as the pattern's seams are printed.
void print_cad_summary(std::ostream& out, const CadFlattening& f);

}  // namespace unfurl::cli
