#include "piece_list.h"

#include "core/error.h"

namespace unfurl::viewer {

bool parse_curve_name(const std::string& text, InitialCurve& out) {
  try {
    const InitialCurve c = parse_initial_curve(text);
    if (c.from != 0 || c.to != -1) return false;
    out = c;
    return true;
  } catch (const InvalidInput&) {
    return false;
  }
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

bool pin_piece(PieceList& list, const Flattening& flat, int k) {
  if (k < static_cast<int>(list.specs.size()) || k >= static_cast<int>(flat.charts.size())) return false;
  const ChartFigures& fig = flat.charts[static_cast<size_t>(k)].figures;
  const auto* curve = std::get_if<InitialCurve>(&fig.initial_curve);
  if (!fig.automatic || !curve) return false;
  return add_piece(list, *curve, list.auto_grow) >= 0;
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
