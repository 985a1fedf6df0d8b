#include "core/pattern/pattern.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "core/error.h"
#include "core/flatten/charts/chart_name.h"
#include "core/pattern/grain_line.h"
#include "core/pattern/overlapping_regions.h"

namespace unfurl {

namespace {
double polygon_area(const MatrixX2d& P) {
  double a = 0;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Index j = (i + 1) % P.rows();
    a += P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1);
  }
  return 0.5 * a;
}

// The grain line: through the outer loop's centroid along `d`, 80% of the piece's extent along d.
void set_grain(PatternPiece& piece, const Eigen::Vector2d& d) {
  const MatrixX2d& P = piece.outline.front().P;
  Eigen::Vector2d c = P.colwise().mean().transpose();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const double s = (P.row(i).transpose() - c).dot(d);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  const double mid = 0.5 * (lo + hi), half = 0.4 * (hi - lo);
  piece.grain_from = c + (mid - half) * d;
  piece.grain_to = c + (mid + half) * d;
}
}  // namespace

std::string piece_label(const PatternPiece& piece) { return piece.mirrored ? piece.name + " (mirrored)" : piece.name; }

Pattern make_pattern(const Flattening& f, const PatternOptions& opts) {
  if (!f.uv_scale_is_physical)
    throw InvalidInput(error_message(f.method, "flat coordinates are not millimetres: no true-scale pattern"));
  if (f.charts.empty()) throw InvalidInput(error_message(f.method, "no piece to draw"));
  if (!(opts.notch_spacing_mm > 0)) throw InvalidInput(error_message("--notch-spacing", "must be positive"));
  if (!(opts.check_square_mm > 0)) throw InvalidInput(error_message("check square", "must be positive"));
  Pattern pat;
  pat.allowance_mm = opts.allowance_mm;
  std::vector<std::vector<OutlineLoop>> outlines;
  Eigen::AlignedBox2d box;
  for (size_t k = 0; k < f.charts.size(); ++k) {
    const Chart& c = f.charts[k];
    PatternPiece piece;
    piece.name = chart_name(c, k);
    piece.mirrored = c.placement.mirror;
    piece.outline = piece_outline(c);
    if (piece.outline.empty()) throw InvalidInput(error_message(piece.name, "has no flat outline"));
    piece.cut = seam_allowance(piece.outline, {.width_mm = opts.allowance_mm, .miter_limit = opts.miter_limit});
    piece.flat_area = chart_flat_area(c);
    for (const MatrixX2d& P : piece.cut) {
      piece.cut_area += polygon_area(P);
      for (Eigen::Index i = 0; i < P.rows(); ++i) box.extend(Eigen::Vector2d(P.row(i).transpose()));
    }
    set_grain(piece, grain_direction(c, opts.grain_deg));
    outlines.push_back(piece.outline);
    pat.pieces.push_back(std::move(piece));
  }
  std::vector<std::vector<MatrixX2d>> cuts;
  cuts.reserve(pat.pieces.size());
  for (const PatternPiece& piece : pat.pieces) cuts.push_back(piece.cut);
  pat.overlapping_cuts = overlapping_regions(cuts);
  pat.seams = pattern_seams(outlines);
  for (const PatternSeam& s : pat.seams) pat.notches.push_back(seam_notches(s, outlines, opts.notch_spacing_mm));
  const double gap = 15;  // between the pieces and the check square, room for its label
  const Eigen::Vector2d sq_min(box.min().x(), box.min().y() - gap - opts.check_square_mm);
  pat.check_square = Eigen::AlignedBox2d(sq_min, sq_min + Eigen::Vector2d::Constant(opts.check_square_mm));
  box.extend(pat.check_square);
  box.extend(Eigen::Vector2d(box.min().x() + 2 * opts.check_square_mm, box.min().y()));  // its label
  pat.bounds = Eigen::AlignedBox2d(box.min().array() - opts.margin_mm, box.max().array() + opts.margin_mm);
  return pat;
}

std::string seam_text(const Pattern& p, const PatternSeam& s) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s: %.1f mm, %s: %.1f mm (surface %.1f mm)",
                p.pieces[static_cast<size_t>(s.side[0].piece)].name.c_str(), s.side[0].flat_length,
                p.pieces[static_cast<size_t>(s.side[1].piece)].name.c_str(), s.side[1].flat_length, s.length_3d);
  return buf;
}

}  // namespace unfurl
