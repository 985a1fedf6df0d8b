#pragma once
/// Re-flattening one piece uploads only that piece. The viewer keeps one GPU buffer per chart
/// (render::PlacedMesh); this decides, CPU side and without GL, what each chart of a new flattening
/// needs, from the identities (charts/chart.h) of the charts the GPU holds: no splitting of a merged
/// mesh, no comparison of coordinates.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "core/flatten/charts/chart.h"

namespace unfurl::viewer {

/// What the GPU holds of one chart: its identities and the placement it was last shown at.
struct HeldChart {
  std::uint64_t id = 0, faces_id = 0;
  ChartPlacement placement;
};

struct ChartUpload {
  enum class Kind {
    keep,        ///< a held buffer holds this chart (same id): reuse it, shown at the chart's placement
    rewrite_uv,  ///< a held buffer has these triangles (same faces_id) with other UVs: rewrite its UVs
    upload,      ///< no held buffer has these triangles: upload a new one
  };
  Kind kind = Kind::upload;
  int held = -1;  ///< keep, rewrite_uv: index into `held`
};

/// One entry per chart of `next`: keep when a held chart has its id, else rewrite_uv when one has its
/// faces_id, else upload. Each held chart serves at most one new chart, so deleting a piece keeps
/// the buffers of the others.
std::vector<ChartUpload> plan_chart_uploads(const std::vector<HeldChart>& held, const std::vector<Chart>& next);

/// One line for the status panel, e.g. "uploaded 1 of 3 pieces (496 faces), UVs rewritten 0, moved
/// 2, unchanged 0", or "unchanged" when every chart is kept where it was.
std::string describe_uploads(const std::vector<ChartUpload>& plan, const std::vector<HeldChart>& held,
                             const std::vector<Chart>& next);

}  // namespace unfurl::viewer
