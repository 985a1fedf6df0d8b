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
    if (!s.mesh_curve && same_curve(s.curve, curve)) return -1;
  list.specs.push_back({curve, std::nullopt, grow});
  return static_cast<int>(list.specs.size()) - 1;
}

int add_piece(PieceList& list, const MeshCurve& curve, const GrowOptions& grow) {
  const std::string text = describe_mesh_curve(curve);
  for (const PieceSpec& s : list.specs)
    if (s.mesh_curve && describe_mesh_curve(*s.mesh_curve) == text) return -1;
  list.specs.push_back({InitialCurve{}, curve, grow});
  return static_cast<int>(list.specs.size()) - 1;
}

std::string describe_piece_curve(const PieceList& list, int k) {
  if (k < 0 || k >= static_cast<int>(list.specs.size())) return "";
  const PieceSpec& s = list.specs[static_cast<size_t>(k)];
  return s.mesh_curve ? describe_mesh_curve(*s.mesh_curve) : describe_curve(s.curve);
}

std::string short_curve_text(const std::string& text, size_t max) {
  if (text.size() <= max || text.size() < 2 || text[1] != ':') return text;
  const bool points = text[0] == 'p';
  const char sep = points ? '/' : ',';
  std::vector<std::string> items;
  size_t begin = 2;
  for (size_t i = 2; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == sep) {
      items.push_back(text.substr(begin, i - begin));
      begin = i + 1;
    }
  }
  if (items.size() <= 3) return text;
  const std::string s(1, sep);
  return text.substr(0, 2) + items[0] + s + items[1] + s + "..." + s + items.back() + " (" +
         std::to_string(items.size()) + (points ? " points)" : " vertices)");
}

bool remove_piece(PieceList& list, int k) {
  if (k < 0 || k >= static_cast<int>(list.specs.size())) return false;
  list.specs.erase(list.specs.begin() + k);
  return true;
}

bool pin_piece(PieceList& list, const Flattening& flat, int k) {
  if (k < static_cast<int>(list.specs.size()) || k >= static_cast<int>(flat.charts.size())) return false;
  const ChartFigures& fig = flat.charts[static_cast<size_t>(k)].figures;
  if (!fig.automatic) return false;
  if (const auto* path = std::get_if<VertexPath>(&fig.initial_curve)) {
    MeshCurve c;
    c.vertices = path->vertices;
    return add_piece(list, c, list.auto_grow) >= 0;
  }
  const auto* curve = std::get_if<InitialCurve>(&fig.initial_curve);
  if (!curve) return false;
  return add_piece(list, *curve, list.auto_grow) >= 0;
}

PiecesOptions pieces_options(const PieceList& list, Progress* progress) {
  PiecesOptions o;
  for (const PieceSpec& s : list.specs) {
    if (s.mesh_curve) {
      o.mesh_curves.push_back(*s.mesh_curve);
    } else {
      o.curves.push_back(s.curve);
    }
    o.curve_grow.push_back(s.grow);
  }
  o.auto_cover = list.auto_cover;
  o.rule = list.rule;
  o.grow = list.auto_grow;
  o.progress = progress;
  return o;
}

}  // namespace unfurl::viewer
