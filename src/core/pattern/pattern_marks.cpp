#include "core/pattern/pattern_marks.h"

namespace unfurl {

PatternMarks pattern_marks(const Pattern& p) {
  PatternMarks m;
  for (const PatternPiece& piece : p.pieces) {
    m.grain.push_back({piece.grain_from, piece.grain_to});
    const Eigen::Vector2d d = (piece.grain_to - piece.grain_from).normalized(), n(-d.y(), d.x());
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d tip = e == 0 ? piece.grain_to : piece.grain_from, back = e == 0 ? -d : d;
      m.grain.push_back({tip, tip + 5 * back + 2 * n});
      m.grain.push_back({tip, tip + 5 * back - 2 * n});
    }
    if (p.allowance_mm > 0)
      for (const MatrixX2d& P : piece.cut)
        for (Eigen::Index i = 0; i < P.rows(); ++i)
          m.cut.push_back({P.row(i).transpose(), P.row((i + 1) % P.rows()).transpose()});
  }
  for (const SeamNotches& nt : p.notches)
    for (int side = 0; side < 2; ++side)
      for (size_t q = 0; q < nt.at[side].size(); ++q)
        m.notches.push_back(
            {nt.at[side][q] - p.allowance_mm * nt.inward[side][q], nt.at[side][q] + 3.0 * nt.inward[side][q]});
  return m;
}

}  // namespace unfurl
