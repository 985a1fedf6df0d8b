#include "viewer_options.h"

#include <cstdlib>

#include "core/analysis/scalar_fields.h"
#include "core/error.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "piece_list.h"

namespace unfurl::viewer {

namespace {

[[noreturn]] void bad(const std::string& flag, const std::string& why) { throw InvalidInput(error_message(flag, why)); }

double number(const std::string& flag, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0') bad(flag, "'" + text + "' is not a number");
  return v;
}

int integer(const std::string& flag, const std::string& text, int lo, int hi) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi)
    bad(flag, "'" + text + "' is not an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

}  // namespace

std::string viewer_usage() {
  std::string fields;
  for (const FieldInfo& f : scalar_fields()) fields += (fields.empty() ? "" : ", ") + f.name;
  return "usage: unfurl-viewer [mesh.obj|.off|.gltf|.glb] [--surface NAME] [--param k=v] [--grid NUxNV]\n"
         "                     [--method M] [--pick u=I|v=J]... [--no-auto] [--threshold T]\n"
         "                     [--view catmull|flat|split|pattern|heat] [--heat FIELD] [--click X,Y]\n"
         "                     [--frames N] [--screenshot out.png] [--export out.gltf] [--size WxH]\n"
         "                     [--reflatten-threshold T] [--reflatten-iterations N]\n"
         "                     [--texture plain|checker|stripes|grid|image.png] [--square MM] [--hide-panels]\n"
         "                     [--msaa N]\n"
         "Without a mesh, shows a built-in surface (default cone) flattened with geodesic. --pick grows a\n"
         "piece around an isoparametric (as clicking it does); the rest is covered automatically unless\n"
         "--no-auto. --heat FIELD shows the field as a heat map, on the flat pieces with --view pattern.\n"
         "--click X,Y clicks window position (X, Y) once the first result is ready; then\n"
         "--reflatten-* changes the first piece's thresholds or the relaxation's iterations and\n"
         "re-flattens (as dragging a slider does), printing how the GPU buffers were updated. --frames N\n"
         "renders N frames after the result is ready and exits 0 (1 if loading or flattening failed);\n"
         "--screenshot saves the last frame as PNG, --export writes the flattened mesh. --msaa N sets the\n"
         "samples per pixel for antialiasing (default 4; 0 or 1: none, which saves 20-50 ms per frame on a\n"
         "software renderer such as llvmpipe; clamped to what the GPU offers).\n"
         "Mouse and keys: left drag orbits (pans in the pattern view), right drag pans, the wheel zooms,\n"
         "a click picks the isoparametric under the cursor, R resets the view, Ctrl+Q quits.\n"
         "Heat fields: " +
         fields + ".\n";
}

ViewerOptions parse_viewer_options(int argc, const char* const* argv) {
  ViewerOptions o;
  bool view_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) bad(a, "needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--frames") {
      o.frames = integer(a, value(), 0, 1000000);
    } else if (a == "--screenshot") {
      o.screenshot = value();
    } else if (a == "--export") {
      o.export_path = value();
    } else if (a == "--surface") {
      o.surface = value();
      if (!is_builtin_surface(o.surface)) {
        std::string list;
        for (const std::string& n : builtin_surface_names()) list += (list.empty() ? "" : ", ") + n;
        bad(a, "unknown surface '" + o.surface + "' (surfaces: " + list + ")");
      }
    } else if (a == "--param") {
      const std::string kv = value();
      const size_t eq = kv.find('=');
      if (eq == std::string::npos || eq == 0) bad(a, "'" + kv + "' is not k=v");
      o.params[kv.substr(0, eq)] = number(a, kv.substr(eq + 1));
    } else if (a == "--grid") {
      const std::string s = value();
      const size_t x = s.find('x');
      if (x == std::string::npos) bad(a, "'" + s + "' is not NUxNV");
      o.nu = integer(a, s.substr(0, x), 2, 20000);
      o.nv = integer(a, s.substr(x + 1), 2, 20000);
    } else if (a == "--method") {
      o.method = value();
      find_method(o.method);  // throws InvalidInput listing the methods
    } else if (a == "--pick") {
      InitialCurve c;
      const std::string s = value();
      if (!parse_curve_name(s, c)) bad(a, "'" + s + "' is not u=I or v=J");
      o.picks.push_back(c);
    } else if (a == "--no-auto") {
      o.auto_cover = false;
    } else if (a == "--threshold") {
      o.threshold = number(a, value());
      if (!(*o.threshold >= 0)) bad(a, "must not be negative");
    } else if (a == "--view") {
      const std::string v = value();
      bool found = false;
      for (render::ViewMode m : {render::ViewMode::catmull, render::ViewMode::flat, render::ViewMode::split,
                                 render::ViewMode::pattern, render::ViewMode::heat}) {
        if (v == render::view_mode_name(m)) {
          o.view = m;
          found = true;
        }
      }
      if (!found) bad(a, "'" + v + "' is not catmull, flat, split, pattern or heat");
      view_given = true;
    } else if (a == "--heat") {
      const std::string v = value();
      std::string known;
      for (const FieldInfo& f : scalar_fields()) {
        if (v == f.name) o.heat = v;
        known += (known.empty() ? "" : ", ") + f.name;
      }
      if (!o.heat) bad(a, "'" + v + "' is not a field (" + known + ")");
    } else if (a == "--click") {
      const std::string s = value();
      const size_t comma = s.find(',');
      if (comma == std::string::npos) bad(a, "'" + s + "' is not X,Y");
      o.click = std::array<double, 2>{number(a, s.substr(0, comma)), number(a, s.substr(comma + 1))};
    } else if (a == "--size") {
      const std::string s = value();
      const size_t x = s.find('x');
      if (x == std::string::npos) bad(a, "'" + s + "' is not WxH");
      o.width = integer(a, s.substr(0, x), 1, 16384);
      o.height = integer(a, s.substr(x + 1), 1, 16384);
    } else if (a == "--reflatten-threshold") {
      o.reflatten_threshold = number(a, value());
      if (!(*o.reflatten_threshold >= 0)) bad(a, "must not be negative");
    } else if (a == "--reflatten-iterations") {
      o.reflatten_iterations = integer(a, value(), 0, 100000);
    } else if (a == "--texture") {
      o.texture = value();
    } else if (a == "--square") {
      o.square = number(a, value());
      if (!(o.square > 0)) bad(a, "must be positive");
    } else if (a == "--hide-panels") {
      o.hide_panels = true;
    } else if (a == "--msaa") {
      o.msaa = integer(a, value(), 0, 16);
    } else if (!a.empty() && a[0] == '-') {
      bad(a, "unknown option (see --help)");
    } else if (o.mesh_path.empty()) {
      o.mesh_path = a;
    } else {
      bad(a, "only one mesh file can be shown");
    }
  }
  if (o.heat && !view_given) o.view = render::ViewMode::heat;
  return o;
}

}  // namespace unfurl::viewer
