#include <iostream>

#include "cli/cli_args.h"
#include "cli/texture_spec.h"
#include "cli/commands.h"
#include "cli/flatten_run.h"
#include "cli/pattern_output.h"
#include "cli/parse/output_file.h"
#include "cli/render_views.h"
#include "cli/input_source.h"
#include "core/error.h"
#include "core/flatten/charts/place_charts.h"

namespace unfurl::cli {

const char* const kRenderHelp =
    "usage: unfurl render <surface-or-mesh-file> [--method M] [--view V] [--texture T]\n"
    "                     [--size WxH] [--camera yaw,pitch,dist] [flatten options] --out FILE.png\n"
    "\n"
    "Flattens (as `unfurl flatten`) and renders offscreen (OSMesa, OpenGL 3.3 core) to a PNG.\n"
    "\n"
    "  --view V          split (Catmull left, flattened right; the default on built-in and formula\n"
    "                    surfaces, flat elsewhere), catmull, flat,\n"
    "                    pattern (the flat pieces in 2D with a scale bar), heat:<field>\n"
    "  --heat FIELD      the heat field: of the heat view (--heat F alone is --view heat:F), or\n"
    "                    on the flat pieces with --view pattern\n"
    "  --range LO:HI     colour range of the heat map (default: from the values, leaving out\n"
    "                    outliers beyond Tukey's fences, symmetric about 0 for signed fields,\n"
    "                    from the physical minimum for conformal, isometric, ...; the legend\n"
    "                    marks a clipped end and says how much of the surface is clipped)\n"
    "  --texture T       checker:<mm>, stripes:<mm>, grid:<mm>, or an image file (PNG/JPEG),\n"
    "                    FILE.png:<mm> for its tile size. Without <mm>: about 12 squares across\n"
    "                    the surface, a round length (1, 2 or 5 x 10^k mm; of the UV layout\n"
    "                    when the flat coordinates are not in mm)\n"
    "  --size WxH        image size in pixels, each 16..4096 (default 960x540)\n"
    "  --camera y,p,d    yaw and pitch in degrees, distance in mm (default: framing the mesh)\n"
    "  --method M        default geodesic for surfaces (built-in or formula), catmull for meshes,\n"
    "                    arap with --cuts\n"
    "  --out FILE.png    the image (- : PNG on standard output)\n";

namespace {
void parse_texture(const std::string& t, RenderRequest& r) {
  const TextureSpec spec = parse_texture_spec(t);
  r.texture = spec.kind;
  r.square_mm = spec.square_mm;
}

// --heat FIELD (the heat view's field, or the pattern's with --view pattern) and --range LO:HI.
void parse_heat_options(const ParsedArgs& a, RenderRequest& r) {
  if (auto h = a.value("--heat")) {
    if (!a.value("--view")) r.view = "heat";
    if (a.value("--view") && a.value("--view")->rfind("heat:", 0) == 0 && r.field != *h)
      throw UsageError("--heat " + *h + " contradicts --view " + *a.value("--view"));
    if (r.view != "heat" && r.view != "pattern")
      throw UsageError("--heat colours the heat or pattern view, not --view " + r.view);
    r.field = *h;
    r.pattern_heat = r.view == "pattern";
  }
  if (auto g = a.value("--range")) {
    const auto colon = g->find(':', 1);
    if (colon == std::string::npos) throw UsageError("--range: '" + *g + "' is not LO:HI");
    const double lo = parse_number(g->substr(0, colon), "--range LO");
    const double hi = parse_number(g->substr(colon + 1), "--range HI");
    if (!(lo < hi)) throw UsageError("--range: LO must be less than HI, got '" + *g + "'");
    if (r.view != "heat" && !r.pattern_heat) throw UsageError("--range needs a heat map (--view heat:F or --heat F)");
    r.range = std::pair{lo, hi};
  }
}
}  // namespace

int cmd_render(const Args& args) {
  std::vector<std::string> valued = flatten_valued_flags();
  valued.insert(valued.end(), {"--out", "--view", "--texture", "--size", "--camera", "--heat", "--range"});
  for (const std::string& f : nest_valued_flags()) valued.push_back(f);
  std::vector<std::string> switches = flatten_switches();
  for (const std::string& f : nest_switches()) switches.push_back(f);
  const ParsedArgs a = parse_args(args, {valued, flatten_repeated_flags(), switches}, "render");
  if (a.help) {
    std::cout << kRenderHelp << flatten_options_help() << kNestHelp
              << "  --seam-allowance MM, --grain DEG  with --sheet-width: as for `unfurl flatten --pattern`\n"
              << kStrictHelp << "\n" << kHeatFieldHelp << "\n";
    return 0;
  }
  const auto out = a.value("--out");
  if (!out) throw UsageError("render: --out FILE.png is required");
  OutputSet outputs;
  outputs.declare("--out", *out, OutputKind::png);
  declare_pattern_output(a, outputs);  // the nesting flags' values, checked before any work
  RenderRequest req;
  if (auto v = a.value("--view")) {
    req.view = *v;
    if (v->rfind("heat:", 0) == 0) {
      req.view = "heat";
      req.field = v->substr(5);
    }
  }
  check_view_names(req.view, req.field);
  parse_heat_options(a, req);
  if (req.pattern_heat) check_view_names("heat", req.field);
  if (auto t = a.value("--texture")) parse_texture(*t, req);
  if (auto s = a.value("--size")) {
    const auto [w, h] = parse_grid(*s, "--size");
    if (w < 16 || h < 16 || w > 4096 || h > 4096) throw UsageError("--size: each side must be from 16 to 4096");
    req.width = w;
    req.height = h;
  }
  if (auto c = a.value("--camera")) {
    const auto c1 = c->find(','), c2 = c1 == std::string::npos ? c1 : c->find(',', c1 + 1);
    if (c2 == std::string::npos) throw UsageError("--camera: '" + *c + "' is not yaw,pitch,dist");
    req.yaw = parse_number(c->substr(0, c1), "--camera yaw");
    req.pitch = parse_number(c->substr(c1 + 1, c2 - c1 - 1), "--camera pitch");
    req.distance = parse_number(c->substr(c2 + 1), "--camera dist");
    if (!(*req.distance > 0)) throw UsageError("--camera: the distance must be positive");
  }
  FlattenRun run = run_flatten(a, "render", source_kind(surface_argument(a, "render")) == SourceKind::mesh_file ? "catmull" : "geodesic");
  // Without --view, split where Catmull's coordinates exist (an uncut built-in or formula surface),
  // else the flattened surface alone.
  if (!a.value("--view") && !a.value("--heat") && !run.catmull) req.view = "flat";
  if (a.value("--sheet-width")) {  // drawn as nested on the sheet
    try {
      run.result = pattern_layout(run.result, pattern_layout_options(a)).flat;
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message(run.in.label, e.what()));
    }
    run.problems = check_flattening(run.result);
  }
  warn_problems(run);
  outputs.write(*out, render_png(run.result, run.catmull, run.in.grid ? &*run.in.grid : nullptr,
                                 run.in.surface.get(), req, *out));
  outputs.commit();
  message_stream(outputs) << "rendered " << run.in.label << " (" << run.result.method << ", view " << req.view
            << (req.view == "heat" || req.pattern_heat ? ":" + req.field : std::string()) << ") -> " << *out << "\n";
  return result_exit_code(run, a.has("--strict"));
}

}  // namespace unfurl::cli
