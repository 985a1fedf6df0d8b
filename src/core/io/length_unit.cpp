#include "core/io/length_unit.h"

namespace unfurl {

double millimetres_per_unit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::mm:
      return 1.0;
    case LengthUnit::cm:
      return 10.0;
    case LengthUnit::m:
      return 1000.0;
    case LengthUnit::in:
      return 25.4;
  }
  return 1.0;
}

std::string length_unit_name(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::mm:
      return "mm";
    case LengthUnit::cm:
      return "cm";
    case LengthUnit::m:
      return "m";
    case LengthUnit::in:
      return "in";
  }
  return "mm";
}

std::optional<LengthUnit> length_unit_from_name(const std::string& name) {
  for (LengthUnit u : {LengthUnit::mm, LengthUnit::cm, LengthUnit::m, LengthUnit::in}) {
    if (name == length_unit_name(u)) {
      return u;
    }
  }
  return std::nullopt;
}

std::vector<std::string> length_unit_names() { return {"mm", "cm", "m", "in"}; }

void scale_to_millimetres(TriMesh& mesh, LengthUnit unit) {
  const double s = millimetres_per_unit(unit);
  if (s != 1.0) {
    mesh.V *= s;
  }
}

}  // namespace unfurl
