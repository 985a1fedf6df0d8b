#pragma once
/// The initial curve being drawn on a mesh file, as clicks add its vertices (the mesh form of picking
/// an isoparametric, Bennis et al. 1991, section 2.1; the curve forms of mesh_curve.h): each click adds
/// the vertex nearest to it, consecutive ones joined by shortest edge paths when the piece grows; a
/// click on the last vertex again ends the curve, a click on the first one (with three or more
/// vertices) closes it. No GL, no ImGui.
#include <vector>

#include "core/flatten/mesh/mesh_curve.h"

namespace unfurl::viewer {

struct DraftCurve {
  std::vector<int> vertices;  ///< the clicked vertices, in order (closed: last == first)
};

/// What a click did to the draft.
enum class DraftStep {
  added,     ///< the vertex was appended
  finished,  ///< the last vertex again, with two or more: the curve is complete (open)
  closed,    ///< the first vertex again, with three or more: appended, the curve is complete (closed)
  ignored,   ///< the only vertex again, or the first of two: nothing changed
};

/// Applies a click on vertex v to the draft (the rules above).
DraftStep click_vertex(DraftCurve& draft, int v);

/// The draft as a vertex-path curve ("v:I,J,..."), for PieceList and the piece driver.
MeshCurve draft_mesh_curve(const DraftCurve& draft);

}  // namespace unfurl::viewer
