#include "buffer_update.h"

namespace unfurl::viewer {

std::vector<ChartUpload> plan_chart_uploads(const std::vector<HeldChart>& held, const std::vector<Chart>& next) {
  std::vector<ChartUpload> plan(next.size());
  std::vector<bool> used(held.size(), false);
  auto take = [&](size_t k, ChartUpload::Kind kind, auto same) {
    for (size_t h = 0; h < held.size(); ++h) {
      if (used[h] || !same(held[h])) continue;
      used[h] = true;
      plan[k] = {kind, static_cast<int>(h)};
      return true;
    }
    return false;
  };
  // First every exact match, so that a chart whose faces match another's id-matched buffer cannot
  // take it away.
  for (size_t k = 0; k < next.size(); ++k)
    take(k, ChartUpload::Kind::keep, [&](const HeldChart& h) { return h.id == next[k].id; });
  for (size_t k = 0; k < next.size(); ++k)
    if (plan[k].held < 0)
      take(k, ChartUpload::Kind::rewrite_uv, [&](const HeldChart& h) { return h.faces_id == next[k].faces_id; });
  return plan;
}

namespace {

bool same_placement(const ChartPlacement& a, const ChartPlacement& b) {
  return a.translation == b.translation && a.rotation == b.rotation && a.mirror == b.mirror;
}

}  // namespace

std::string describe_uploads(const std::vector<ChartUpload>& plan, const std::vector<HeldChart>& held,
                             const std::vector<Chart>& next) {
  int uploaded = 0, rewritten = 0, moved = 0, unchanged = 0, faces = 0;
  for (size_t k = 0; k < plan.size(); ++k) {
    switch (plan[k].kind) {
      case ChartUpload::Kind::upload:
        ++uploaded;
        faces += next[k].mesh.num_faces();
        break;
      case ChartUpload::Kind::rewrite_uv:
        ++rewritten;
        break;
      case ChartUpload::Kind::keep:
        ++(same_placement(held[static_cast<size_t>(plan[k].held)].placement, next[k].placement) ? unchanged : moved);
        break;
    }
  }
  if (unchanged == static_cast<int>(plan.size())) return "unchanged";
  return "uploaded " + std::to_string(uploaded) + " of " + std::to_string(plan.size()) + " pieces (" +
         std::to_string(faces) + " faces), UVs rewritten " + std::to_string(rewritten) + ", moved " +
         std::to_string(moved) + ", unchanged " + std::to_string(unchanged);
}

}  // namespace unfurl::viewer
