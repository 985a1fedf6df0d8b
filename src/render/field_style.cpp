#include "render/field_style.h"

#include "core/mesh/topology.h"

namespace unfurl::render {

void apply_field_style(const FieldInfo& info, HeatStyle& style) {
  const bool diverging = info.colormap == FieldColormap::diverging;
  style.colormap = diverging ? ColormapKind::diverging : ColormapKind::viridis;
  style.rule = default_range_rule(info);
  style.title = info.legend;
  style.classes = info.classes;
  if (info.fixed_range) {
    style.auto_range = false;
    style.min = info.fixed_range->first;
    style.max = info.fixed_range->second;
  }
}

std::vector<Segment3> seam_segments(const TriMesh& m) {
  std::vector<Segment3> s;
  const MatrixX2i E = seam_edges(m);
  for (Eigen::Index e = 0; e < E.rows(); ++e) s.push_back({m.V.row(E(e, 0)).transpose(), m.V.row(E(e, 1)).transpose()});
  return s;
}

}  // namespace unfurl::render
