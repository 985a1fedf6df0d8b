#pragma once
/// The length unit of a mesh file's coordinates. Mesh files (OBJ, OFF, STL, PLY, ...) store numbers
/// without a unit; Unfurl works in millimetres (TriMesh V, flat UVs, scale bars, reports), so a file's
/// coordinates are multiplied by millimetres_per_unit on reading (read_mesh, MeshReadOptions::units).
#include <optional>
#include <string>
#include <vector>

#include "core/mesh/tri_mesh.h"

namespace unfurl {

/// Millimetres, centimetres, metres, inches.
enum class LengthUnit { mm, cm, m, in };

/// Millimetres in one unit: 1, 10, 1000, 25.4 (the international inch, exactly 25.4 mm).
double millimetres_per_unit(LengthUnit unit);

/// The unit's symbol: "mm", "cm", "m", "in".
std::string length_unit_name(LengthUnit unit);

/// The unit of that symbol ("mm", "cm", "m", "in"; exact, lower case), or nullopt.
std::optional<LengthUnit> length_unit_from_name(const std::string& name);

/// Every symbol, in the order mm, cm, m, in.
std::vector<std::string> length_unit_names();

/// Multiplies the positions V by millimetres_per_unit(unit); UV (texture coordinates) are left as they are.
void scale_to_millimetres(TriMesh& mesh, LengthUnit unit);

}  // namespace unfurl
