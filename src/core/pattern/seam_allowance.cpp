#include "core/pattern/seam_allowance.h"

#include <clipper.hpp>
#include <cmath>

#include "core/error.h"
#include "core/pattern/clipper_paths.h"

namespace unfurl {

std::vector<MatrixX2d> seam_allowance(const std::vector<OutlineLoop>& loops, const AllowanceOptions& opts) {
  if (!(opts.width_mm >= 0)) throw InvalidInput(error_message("seam allowance", "must be 0 or more mm"));
  if (!(opts.miter_limit >= 1)) throw InvalidInput(error_message("miter limit", "must be 1 or more"));
  std::vector<MatrixX2d> polys;
  if (opts.width_mm == 0) {
    for (const OutlineLoop& L : loops) polys.push_back(L.P);
    return polys;
  }
  ClipperLib::Paths in;
  for (const OutlineLoop& L : loops) in.push_back(to_clipper(L.P));
  ClipperLib::ClipperOffset off(opts.miter_limit);
  off.AddPaths(in, ClipperLib::jtMiter, ClipperLib::etClosedPolygon);
  ClipperLib::Paths out;
  off.Execute(out, opts.width_mm * kClipperScale);
  for (const ClipperLib::Path& p : out) polys.push_back(from_clipper(p));
  return polys;
}

}  // namespace unfurl
