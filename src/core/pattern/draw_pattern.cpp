#include "core/pattern/draw_pattern.h"

#include <cairo.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace unfurl {

std::array<double, 3> piece_fill_colour(int k) {
  // whole steps of 1/255, so that an 8-bit rendering holds them exactly
  static constexpr std::array<std::array<int, 3>, 6> kPalette = {{{245, 179, 179},
                                                                   {179, 230, 184},
                                                                   {179, 199, 247},
                                                                   {250, 217, 153},
                                                                   {217, 184, 237},
                                                                   {166, 230, 235}}};
  const auto& c = kPalette[static_cast<size_t>(k) % kPalette.size()];
  return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0};
}

std::array<double, 3> check_square_colour() { return {20 / 255.0, 20 / 255.0, 110 / 255.0}; }

namespace {
struct Page {
  double x0, y1;
  Eigen::Vector2d operator()(const Eigen::Vector2d& p) const { return {p.x() - x0, y1 - p.y()}; }
};

void polygon(cairo_t* cr, const Page& pg, const MatrixX2d& P) {
  for (Eigen::Index i = 0; i < P.rows(); ++i) {
    const Eigen::Vector2d q = pg(P.row(i).transpose());
    i == 0 ? cairo_move_to(cr, q.x(), q.y()) : cairo_line_to(cr, q.x(), q.y());
  }
  cairo_close_path(cr);
}

void line(cairo_t* cr, const Page& pg, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d p = pg(a), q = pg(b);
  cairo_move_to(cr, p.x(), p.y());
  cairo_line_to(cr, q.x(), q.y());
}

// Text centred at `at` (layout frame) along the page direction `angle`, kept upright.
void text(cairo_t* cr, const Page& pg, const Eigen::Vector2d& at, double angle, double size, const std::string& s) {
  if (angle > std::numbers::pi / 2) angle -= std::numbers::pi;
  if (angle <= -std::numbers::pi / 2) angle += std::numbers::pi;
  cairo_save(cr);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const Eigen::Vector2d q = pg(at);
  cairo_translate(cr, q.x(), q.y());
  cairo_rotate(cr, angle);
  cairo_move_to(cr, -e.width / 2 - e.x_bearing, -e.height / 2 - e.y_bearing);
  cairo_show_text(cr, s.c_str());
  cairo_restore(cr);
}

std::string mm(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

// Point at half the flat length of a seam side, and the page direction of the side there.
std::pair<Eigen::Vector2d, Eigen::Vector2d> midpoint(const OutlineLoop& L, const std::vector<int>& idx) {
  const double half = 0.5 * polyline_length(L, idx);
  double s = 0;
  for (size_t q = 1; q < idx.size(); ++q) {
    const Eigen::Vector2d a = L.P.row(idx[q - 1]), b = L.P.row(idx[q]);
    const double l = (b - a).norm();
    if (s + l >= half && l > 0) return {a + (half - s) / l * (b - a), (b - a) / l};
    s += l;
  }
  return {L.P.row(idx.front()).transpose(), Eigen::Vector2d(1, 0)};
}
}  // namespace

void draw_pattern(cairo_t* cr, const Pattern& p, const DrawOptions& opts) {
  cairo_save(cr);
  const Page pg{p.bounds.min().x(), p.bounds.max().y()};
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_MITER);
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    const PatternPiece& piece = p.pieces[k];
    const auto c = piece_fill_colour(static_cast<int>(k));
    for (const MatrixX2d& P : piece.cut) polygon(cr, pg, P);
    cairo_set_fill_rule(cr, CAIRO_FILL_RULE_WINDING);
    cairo_set_source_rgb(cr, c[0], c[1], c[2]);
    cairo_fill(cr);
    if (!opts.annotations) continue;
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.3);
    for (const MatrixX2d& P : piece.cut) polygon(cr, pg, P);  // the cut line
    cairo_stroke(cr);
    if (p.allowance_mm > 0) {  // the sewing line, dashed
      const double dash[] = {2.0, 1.0};
      cairo_set_dash(cr, dash, 2, 0);
      cairo_set_line_width(cr, 0.2);
      for (const OutlineLoop& L : piece.outline) polygon(cr, pg, L.P);
      cairo_stroke(cr);
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    // grain line with an arrow head at each end
    cairo_set_line_width(cr, 0.35);
    line(cr, pg, piece.grain_from, piece.grain_to);
    const Eigen::Vector2d d = (piece.grain_to - piece.grain_from).normalized(), n(-d.y(), d.x());
    for (int e = 0; e < 2; ++e) {
      const Eigen::Vector2d tip = e == 0 ? piece.grain_to : piece.grain_from, back = e == 0 ? -d : d;
      line(cr, pg, tip, tip + 5 * back + 2 * n);
      line(cr, pg, tip, tip + 5 * back - 2 * n);
    }
    cairo_stroke(cr);
    const Eigen::Vector2d centre = 0.5 * (piece.grain_from + piece.grain_to);
    const Eigen::Vector2d gd = pg(piece.grain_to) - pg(piece.grain_from);
    const double ga = std::atan2(gd.y(), gd.x());
    text(cr, pg, centre + 6 * n, ga, 6, piece_label(piece));
    text(cr, pg, centre - 5 * n, ga, 3, "grain  |  " + mm(piece.flat_area / 100.0) + " cm2");
  }
  if (opts.annotations) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    cairo_set_line_width(cr, 0.3);
    for (size_t s = 0; s < p.seams.size(); ++s) {
      const PatternSeam& seam = p.seams[s];
      const SeamNotches& nt = p.notches[s];
      for (int side = 0; side < 2; ++side) {
        const SeamSide& sd = seam.side[side];
        const OutlineLoop& L = p.pieces[static_cast<size_t>(sd.piece)].outline[static_cast<size_t>(sd.loop)];
        for (size_t q = 0; q < nt.at[side].size(); ++q)  // a notch across the allowance into the piece
          line(cr, pg, nt.at[side][q] - p.allowance_mm * nt.inward[side][q], nt.at[side][q] + 3.0 * nt.inward[side][q]);
        cairo_stroke(cr);
        const auto [mid, dir] = midpoint(L, sd.points);
        const Eigen::Vector2d inward(-dir.y(), dir.x());
        const bool forward = sd.points.size() > 1 &&
                             sd.points[1] == (sd.points[0] + 1) % static_cast<int>(L.P.rows());
        const Eigen::Vector2d into = forward ? inward : Eigen::Vector2d(-inward);
        const Eigen::Vector2d pd = pg(mid + dir) - pg(mid);
        const SeamSide& other = seam.side[1 - side];
        text(cr, pg, mid + 4.0 * into, std::atan2(pd.y(), pd.x()), 2.5,
             mm(sd.flat_length) + " mm to " + p.pieces[static_cast<size_t>(other.piece)].name + " (" +
                 mm(other.flat_length) + "; surface " + mm(seam.length_3d) + ")");
      }
    }
  }
  const auto q = check_square_colour();
  cairo_set_source_rgb(cr, q[0], q[1], q[2]);
  const Eigen::Vector2d a = pg(Eigen::Vector2d(p.check_square.min().x(), p.check_square.max().y()));
  cairo_rectangle(cr, a.x(), a.y(), p.check_square.sizes().x(), p.check_square.sizes().y());
  cairo_fill(cr);
  if (opts.annotations) {
    cairo_set_source_rgb(cr, 0, 0, 0);
    const Eigen::Vector2d at(p.check_square.max().x() + 50, p.check_square.center().y());
    text(cr, pg, at, 0, 4, "check square " + mm(p.check_square.sizes().x()) + " mm");
  }
  cairo_restore(cr);
}

}  // namespace unfurl
