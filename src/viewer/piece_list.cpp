#include "piece_list.h"

#include <cstdlib>

namespace unfurl::viewer {

bool parse_curve_name(const std::string& text, InitialCurve& out) {
  if (text.size() < 3 || (text[0] != 'u' && text[0] != 'v') || text[1] != '=') return false;
  const char* begin = text.c_str() + 2;
  char* end = nullptr;
  const long index = std::strtol(begin, &end, 10);
  if (end == begin || *end != '\0' || index < 0 || index > 1000000) return false;
  out =
      InitialCurve{text[0] == 'u' ? InitialCurve::Family::U : InitialCurve::Family::V, static_cast<int>(index), 0, -1};
  return true;
}

bool same_curve(const InitialCurve& a, const InitialCurve& b) { return a.family == b.family && a.index == b.index; }

int add_piece(PieceList& list, const InitialCurve& curve, const GrowOptions& grow) {
  for (const PieceSpec& s : list.specs)
    if (same_curve(s.curve, curve)) return -1;
  list.specs.push_back({curve, grow});
  return static_cast<int>(list.specs.size()) - 1;
}

bool remove_piece(PieceList& list, int k) {
  if (k < 0 || k >= static_cast<int>(list.specs.size())) return false;
  list.specs.erase(list.specs.begin() + k);
  return true;
}

bool pin_piece(PieceList& list, const std::vector<GridPiece>& pieces, int k) {
  if (k < static_cast<int>(list.specs.size()) || k >= static_cast<int>(pieces.size())) return false;
  return add_piece(list, pieces[static_cast<size_t>(k)].curve, list.auto_grow) >= 0;
}

PiecesOptions pieces_options(const PieceList& list, Progress* progress) {
  PiecesOptions o;
  for (const PieceSpec& s : list.specs) {
    o.curves.push_back(s.curve);
    o.curve_grow.push_back(s.grow);
  }
  o.auto_cover = list.auto_cover;
  o.rule = list.rule;
  o.grow = list.auto_grow;
  o.progress = progress;
  return o;
}

}  // namespace unfurl::viewer
