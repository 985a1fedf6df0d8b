#pragma once
/// From a core scalar field (core/analysis/scalar_fields.h) to how the renderer shows it, and the seam
/// lines of a flattened mesh: one rule for the command line and the viewer.
#include <vector>

#include "core/analysis/scalar_fields.h"
#include "core/mesh/tri_mesh.h"
#include "render/line_buffers.h"
#include "render/scene.h"

namespace unfurl::render {

/// Sets the colour map (diverging for signed fields; viridis otherwise), the automatic range rule
/// (core default_range_rule: symmetric for signed fields, from the physical minimum, never clipping
/// categorical fields), the legend title and classes and, for categorical fields, the fixed range of
/// `style` from the field's description; the location, auto_range and a manual range the user chose
/// for other fields are left as they are.
void apply_field_style(const FieldInfo& info, HeatStyle& style);

/// The seam edges of `mesh` (core seam_edges: edges whose two sides have different UVs) as 3D
/// segments for LineBuffers.
std::vector<Segment3> seam_segments(const TriMesh& mesh);

}  // namespace unfurl::render
