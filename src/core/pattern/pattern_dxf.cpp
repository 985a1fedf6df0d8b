#include "core/pattern/pattern_dxf.h"

#include <cstdio>
#include <sstream>

namespace unfurl {

namespace {
// Written by hand rather than with dxflib: R12 needs no handles or classes, a few group codes per
// entity, and our own writer keeps the bytes exact (fixed precision, no locale) and testable.
class Dxf {
 public:
  void pair(int code, const std::string& v) { s_ << code << "\n" << v << "\n"; }
  void pair(int code, double v) {
    char b[40];
    std::snprintf(b, sizeof b, "%.6f", v);
    pair(code, std::string(b));
  }
  void pair(int code, int v) { pair(code, std::to_string(v)); }
  void point(int base, const Eigen::Vector2d& p) {
    pair(base, p.x());
    pair(base + 10, p.y());
    pair(base + 20, 0.0);
  }
  void polyline(const char* layer, const MatrixX2d& P) {
    pair(0, "POLYLINE");
    pair(8, layer);
    pair(66, 1);
    point(10, Eigen::Vector2d::Zero());
    pair(70, 1);  // closed
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      pair(0, "VERTEX");
      pair(8, layer);
      point(10, P.row(i).transpose());
    }
    pair(0, "SEQEND");
    pair(8, layer);
  }
  void line(const char* layer, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    pair(0, "LINE");
    pair(8, layer);
    point(10, a);
    point(11, b);
  }
  void text(const char* layer, const Eigen::Vector2d& at, double height, double angle_deg, const std::string& t) {
    pair(0, "TEXT");
    pair(8, layer);
    point(10, at);
    pair(40, height);
    pair(1, t);
    pair(50, angle_deg);
  }
  std::string str() const { return s_.str(); }

 private:
  std::ostringstream s_;
};

std::string fixed1(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}
}  // namespace

std::string pattern_dxf(const Pattern& p) {
  Dxf d;
  d.pair(0, "SECTION");
  d.pair(2, "HEADER");
  d.pair(9, "$ACADVER");
  d.pair(1, "AC1009");
  d.pair(9, "$INSBASE");
  d.point(10, Eigen::Vector2d::Zero());
  d.pair(9, "$EXTMIN");
  d.point(10, p.bounds.min());
  d.pair(9, "$EXTMAX");
  d.point(10, p.bounds.max());
  d.pair(0, "ENDSEC");

  d.pair(0, "SECTION");
  d.pair(2, "TABLES");
  d.pair(0, "TABLE");
  d.pair(2, "LTYPE");
  d.pair(70, 1);
  d.pair(0, "LTYPE");
  d.pair(2, "CONTINUOUS");
  d.pair(70, 0);
  d.pair(3, "Solid line");
  d.pair(72, 65);
  d.pair(73, 0);
  d.pair(40, 0.0);
  d.pair(0, "ENDTAB");
  const char* layers[] = {"0", dxf_layer::boundary, dxf_layer::notches, dxf_layer::grain, dxf_layer::sew, dxf_layer::text};
  d.pair(0, "TABLE");
  d.pair(2, "LAYER");
  d.pair(70, static_cast<int>(std::size(layers)));
  for (const char* l : layers) {
    d.pair(0, "LAYER");
    d.pair(2, l);
    d.pair(70, 0);
    d.pair(62, 7);
    d.pair(6, "CONTINUOUS");
  }
  d.pair(0, "ENDTAB");
  d.pair(0, "ENDSEC");

  d.pair(0, "SECTION");
  d.pair(2, "BLOCKS");
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    const PatternPiece& piece = p.pieces[k];
    const std::string name = "PIECE" + std::to_string(k + 1);
    d.pair(0, "BLOCK");
    d.pair(8, "0");
    d.pair(2, name);
    d.pair(70, 0);
    d.point(10, Eigen::Vector2d::Zero());
    d.pair(3, name);
    for (const MatrixX2d& P : piece.cut) d.polyline(dxf_layer::boundary, P);
    for (const OutlineLoop& L : piece.outline) d.polyline(dxf_layer::sew, L.P);
    d.line(dxf_layer::grain, piece.grain_from, piece.grain_to);
    const Eigen::Vector2d c = 0.5 * (piece.grain_from + piece.grain_to);
    d.text(dxf_layer::boundary, c, 5, 0, "Piece Name: " + piece_label(piece));
    for (size_t s = 0; s < p.seams.size(); ++s)
      for (int side = 0; side < 2; ++side) {
        if (p.seams[s].side[side].piece != static_cast<int>(k)) continue;
        const SeamNotches& nt = p.notches[s];
        for (size_t q = 0; q < nt.at[side].size(); ++q)
          d.line(dxf_layer::notches, nt.at[side][q] - p.allowance_mm * nt.inward[side][q],
                 nt.at[side][q] + 3.0 * nt.inward[side][q]);
        const SeamSide& sd = p.seams[s].side[side];
        const OutlineLoop& L = piece.outline[static_cast<size_t>(sd.loop)];
        const Eigen::Vector2d at = L.P.row(sd.points[sd.points.size() / 2]).transpose();
        const SeamSide& other = p.seams[s].side[1 - side];
        d.text(dxf_layer::text, at, 2.5, 0,
               "seam to " + p.pieces[static_cast<size_t>(other.piece)].name + ": " + fixed1(sd.flat_length) +
                   " mm (mate " + fixed1(other.flat_length) + ", surface " + fixed1(p.seams[s].length_3d) + ")");
      }
    d.pair(0, "ENDBLK");
    d.pair(8, "0");
  }
  d.pair(0, "ENDSEC");

  d.pair(0, "SECTION");
  d.pair(2, "ENTITIES");
  for (size_t k = 0; k < p.pieces.size(); ++k) {
    d.pair(0, "INSERT");
    d.pair(8, "0");
    d.pair(2, "PIECE" + std::to_string(k + 1));
    d.point(10, Eigen::Vector2d::Zero());
  }
  MatrixX2d sq(4, 2);
  const Eigen::AlignedBox2d& b = p.check_square;
  sq << b.min().x(), b.min().y(), b.max().x(), b.min().y(), b.max().x(), b.max().y(), b.min().x(), b.max().y();
  d.polyline(dxf_layer::text, sq);
  d.text(dxf_layer::text, Eigen::Vector2d(b.max().x() + 5, b.min().y()), 4, 0,
         "check square " + fixed1(b.sizes().x()) + " mm; units: millimetres");
  d.pair(0, "ENDSEC");
  d.pair(0, "EOF");
  return d.str();
}

}  // namespace unfurl
