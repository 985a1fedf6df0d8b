#include "cli/pattern_output.h"

#include <iostream>

#include "cli/parse/usage_error.h"
#include "cli/parse/values.h"
#include "core/error.h"
#include "core/io/mesh_file.h"
#include "cli/parse/pattern_values.h"
#include "core/pattern/pattern_file.h"

namespace unfurl::cli {

std::vector<std::string> pattern_valued_flags() {
  return {"--pattern", "--seam-allowance", "--grain", "--notch-spacing", "--page", "--sheet-width", "--spacing"};
}

const char* const kPatternHelp =
    "  --pattern FILE    sewing pattern at true scale in mm (.svg, .pdf or .dxf by extension: DXF R12\n"
    "                    on the ASTM D6673 layers 1 cut line, 14 sew line, 7 grain, 4 notches, 15 text):\n"
    "                    each piece's cut and sewing lines, name, grain line, notches at matching\n"
    "                    places of both sides of each seam, seam lengths, a 100 mm check square\n"
    "  --seam-allowance MM  cut line this far outside the sewing line, mitred corners (default 0)\n"
    "  --grain DEG       grain angle in each piece's own frame (default: the initial curve's chord,\n"
    "                    else the piece's principal axis)\n"
    "  --notch-spacing MM  notches about this far apart along each seam, and at its ends (default 50)\n"
    "  --page a4|letter  PDF tiled on pages of that size with 10 mm overlap and registration crosses\n"
    "                    (default: one page of the pattern's size)\n";

std::vector<std::string> nest_valued_flags() { return {"--sheet-width", "--spacing", "--seam-allowance", "--grain"}; }

std::vector<std::string> nest_switches() { return {"--mirror-pieces"}; }

const char* const kNestHelp =
    "  --sheet-width MM  nest the pieces on a sheet this wide, grain lines along its length (turned by\n"
    "                    180 degrees where that packs better, mirrored only with --mirror-pieces),\n"
    "                    without overlap: the layout of every output (mesh, report, pattern); reports\n"
    "                    the sheet's length and the material used\n"
    "  --spacing MM      with --sheet-width: least distance between cut lines (default 5); the\n"
    "                    nesting lays the cut lines, --seam-allowance (and --grain) included\n"
    "  --mirror-pieces   with --sheet-width: pieces may also be laid mirrored (material without a\n"
    "                    face side), kept where that makes the sheet shorter; a mirrored piece is\n"
    "                    labelled \"(mirrored)\" and its texture coordinates are the mirror image\n";

PatternOptions pattern_options(const ParsedArgs& a) {
  PatternOptions o;
  if (a.value("--seam-allowance")) o.allowance_mm = parse_seam_allowance(*a.value("--seam-allowance"));
  if (a.value("--grain")) o.grain_deg = parse_grain(*a.value("--grain"));
  if (a.value("--notch-spacing")) o.notch_spacing_mm = parse_notch_spacing(*a.value("--notch-spacing"));
  return o;
}

void declare_pattern_output(const ParsedArgs& a, OutputSet& outputs) {
  const auto pat = a.value("--pattern");
  const bool nest = a.value("--sheet-width").has_value();
  if (!pat) {
    for (const char* f : {"--notch-spacing", "--page"})
      if (a.value(f)) throw UsageError(std::string(f) + " needs --pattern FILE");
    for (const char* f : {"--seam-allowance", "--grain"})
      if (a.value(f) && !nest) throw UsageError(std::string(f) + " needs --pattern FILE or --sheet-width");
  }
  if (a.value("--spacing") && !nest) throw UsageError("--spacing needs --sheet-width");
  if (a.has("--mirror-pieces") && !nest) throw UsageError("--mirror-pieces needs --sheet-width");
  pattern_options(a);  // its values, checked now
  if (nest) parse_sheet_width(*a.value("--sheet-width"));
  if (a.value("--spacing")) parse_spacing(*a.value("--spacing"));
  if (auto p = a.value("--page")) {
    parse_page(*p);
    if (!pat || mesh_file_extension(*pat) != ".pdf") throw UsageError("--page tiles a PDF: give --pattern FILE.pdf");
  }
  if (pat) outputs.declare("--pattern", *pat, OutputKind::pattern);
}

PatternLayoutOptions pattern_layout_options(const ParsedArgs& a) {
  const PatternOptions p = pattern_options(a);
  PatternLayoutOptions o;
  o.allowance_mm = p.allowance_mm;
  o.miter_limit = p.miter_limit;
  o.grain_deg = p.grain_deg;
  if (a.value("--sheet-width")) o.sheet_width_mm = parse_sheet_width(*a.value("--sheet-width"));
  o.spacing_mm = nest_spacing(a);
  o.mirror_pieces = a.has("--mirror-pieces");
  return o;
}

std::optional<Pattern> pattern_if_asked(const ParsedArgs& a, const Flattening& f, OutputSet& outputs) {
  const auto path = a.value("--pattern");
  if (!path && !a.value("--report")) return std::nullopt;
  if (!path) {  // only the report's seams: in mm, and a result without them still reports the rest
    if (!f.uv_scale_is_physical) return std::nullopt;
    try {
      return make_pattern(f, pattern_options(a));
    } catch (const InvalidInput&) {
      return std::nullopt;
    }
  }
  const Pattern p = make_pattern(f, pattern_options(a));
  for (const auto& [i, j] : p.overlapping_cuts)  // the pattern's own check: a layout that cannot be cut
    std::cerr << "unfurl: warning: " << *path << ": the cut lines of " << p.pieces[static_cast<size_t>(i)].name
              << " and " << p.pieces[static_cast<size_t>(j)].name << " overlap (--sheet-width nests them apart)\n";
  PageOptions page;
  if (auto s = a.value("--page")) page.paper = *s == "a4" ? PaperSize::a4 : PaperSize::letter;
  outputs.write(*path, pattern_file_bytes(p, *path, page));
  return p;
}

nlohmann::json seams_json(const Pattern& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const PatternSeam& s : p.seams) {
    const int a = s.side[0].piece, b = s.side[1].piece;
    out.push_back({{"pieces", {a, b}},
                   {"names", {p.pieces[static_cast<size_t>(a)].name, p.pieces[static_cast<size_t>(b)].name}},
                   {"flat_length_mm", {s.side[0].flat_length, s.side[1].flat_length}},
                   {"length_3d_mm", s.length_3d},
                   {"difference_mm", std::abs(s.side[0].flat_length - s.side[1].flat_length)},
                   {"closed", s.closed}});
  }
  return out;
}

nlohmann::json pattern_pieces_json(const Pattern& p) {
  nlohmann::json out = nlohmann::json::array();
  for (const PatternPiece& q : p.pieces)
    out.push_back({{"name", q.name},
                   {"flat_area_mm2", q.flat_area},
                   {"cut_area_mm2", q.cut_area},
                   {"sewing_perimeter_mm", q.outline.front().perimeter()},
                   {"mirrored", q.mirrored}});
  return out;
}

double nest_spacing(const ParsedArgs& a) {
  return a.value("--spacing") ? parse_spacing(*a.value("--spacing")) : NestOptions{}.spacing_mm;
}

int mirrored_pieces(const NestResult& r) {
  int n = 0;
  for (const ChartPlacement& at : r.placements) n += at.mirror ? 1 : 0;
  return n;
}

nlohmann::json nesting_json(const NestResult& r, double spacing_mm) {
  return {{"sheet_width_mm", r.sheet_width_mm},
          {"sheet_length_mm", r.sheet_length_mm},
          {"spacing_mm", spacing_mm},
          {"material_used_percent", r.used_percent},
          {"overlapping_pairs", r.overlapping_pairs},
          {"mirrored_pieces", mirrored_pieces(r)}};
}

}  // namespace unfurl::cli
