#include "draft_curve.h"

namespace unfurl::viewer {

DraftStep click_vertex(DraftCurve& draft, int v) {
  std::vector<int>& d = draft.vertices;
  if (!d.empty() && v == d.back()) return d.size() >= 2 ? DraftStep::finished : DraftStep::ignored;
  if (!d.empty() && v == d.front()) {
    if (d.size() < 3) return DraftStep::ignored;
    d.push_back(v);
    return DraftStep::closed;
  }
  d.push_back(v);
  return DraftStep::added;
}

MeshCurve draft_mesh_curve(const DraftCurve& draft) {
  MeshCurve c;
  c.kind = MeshCurve::Kind::Vertices;
  c.vertices = draft.vertices;
  return c;
}

}  // namespace unfurl::viewer
