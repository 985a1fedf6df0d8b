#include "core/pattern/clipper_paths.h"

#include <cmath>

namespace unfurl {

ClipperLib::Path to_clipper(const MatrixX2d& P) {
  ClipperLib::Path p;
  p.reserve(static_cast<size_t>(P.rows()));
  for (Eigen::Index i = 0; i < P.rows(); ++i)
    p.emplace_back(static_cast<ClipperLib::cInt>(std::llround(P(i, 0) * kClipperScale)),
                   static_cast<ClipperLib::cInt>(std::llround(P(i, 1) * kClipperScale)));
  return p;
}

MatrixX2d from_clipper(const ClipperLib::Path& p) {
  MatrixX2d P(static_cast<Eigen::Index>(p.size()), 2);
  for (size_t i = 0; i < p.size(); ++i)
    P.row(static_cast<Eigen::Index>(i)) << static_cast<double>(p[i].X) / kClipperScale,
        static_cast<double>(p[i].Y) / kClipperScale;
  return P;
}

double intersection_area(const std::vector<MatrixX2d>& a, const std::vector<MatrixX2d>& b) {
  ClipperLib::Clipper c;
  for (const MatrixX2d& P : a) c.AddPath(to_clipper(P), ClipperLib::ptSubject, true);
  for (const MatrixX2d& P : b) c.AddPath(to_clipper(P), ClipperLib::ptClip, true);
  ClipperLib::Paths out;
  c.Execute(ClipperLib::ctIntersection, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  double area = 0;
  for (const ClipperLib::Path& p : out) area += ClipperLib::Area(p);
  return area / (kClipperScale * kClipperScale);
}

}  // namespace unfurl
