// unfurl_png_check FILE [MIN_COLOURS] [--region X,Y,W,H] [--textured-halves] [--legend MAP] [--sidebar]
//                  [--content] [--min-content F] [--halves F] [--heat-bins MAP N] [--pieces N]
//                  [--colour RRGGBB F]...:
// exits 0 if FILE is a readable image with at least MIN_COLOURS (default 8) distinct RGB colours, i.e.
// not blank, and every asked-for check holds; prints what it found.
// --region: the scene's rectangle in the image (top-left corner X, Y and size, pixels; default the
//   whole image), as the viewer prints it ("scene region X,Y WxH"). The checks below look inside it.
// --textured-halves: the middle of each half of the region (the two sides of the split view, 15%..85%
//   of each half's width and of the height) must itself have MIN_COLOURS colours and both dark
//   (luminance < 90) and light (> 170) pixels, at least 3% each: a checker on both sides.
// --legend MAP (viridis, turbo, diverging): the right 40% of the region holds a heat-map legend bar:
//   one column with a vertical run, at least 30% of the region's height long, of pixels within 8
//   levels of MAP's colours, going from the map's high end (top) to its low end (bottom), spanning at
//   least 80% of the map.
// --content: print the region's background (its most common colour), the share of other pixels and
//   its dominant colours. --min-content F: that share is at least F.
// --halves F: each half of the region (the split view's two sides) has a content share of at least F.
// --heat-bins MAP N: the left 75% of the region (the surface, not the legend) shows at least N of the
//   10 equal parts of colour map MAP, each on at least 1% of its content (shades of lit surfaces count).
// --pieces N: the region holds at least N separate shapes (4-connected content covering >= 0.5% each).
// --colour RRGGBB F (repeatable): at least the share F of the region's pixels are within 12 levels of
//   that colour (hexadecimal), e.g. lines of one colour drawn over the surface.
// --sidebar: the image left of the region (the viewer's sidebar) is not the scene: its most common
//   colour covers at least 40% of it and differs from the region's most common colour (the scene's
//   background) by more than 8 levels, and it holds no legend bar.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "png_content.h"
#include "render/colormap.h"
#include "render/image.h"

namespace {

using unfurl::render::Image;
using unfurl::render::Rgba8;

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

struct Region {
  std::size_t colours = 0;
  double dark = 0, light = 0;  // shares of the pixels
  unsigned dominant = 0;       // most common colour, 0xRRGGBB
  double dominant_share = 0;
};

unsigned rgb(const Rgba8& p) { return unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]; }

int distance(unsigned a, unsigned b) {
  int d = 0;
  for (int s : {16, 8, 0}) d = std::max(d, std::abs(int((a >> s) & 255) - int((b >> s) & 255)));
  return d;
}

Region measure(const Image& image, int x0, int x1, int y0, int y1) {
  std::map<unsigned, long> colours;
  long dark = 0, light = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgba8 p = image.at(x, y);
      ++colours[rgb(p)];
      const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      dark += lum < 90 ? 1 : 0;
      light += lum > 170 ? 1 : 0;
      ++n;
    }
  Region r;
  r.colours = colours.size();
  r.dark = n > 0 ? double(dark) / n : 0;
  r.light = n > 0 ? double(light) / n : 0;
  long best = 0;
  for (const auto& [c, k] : colours)
    if (k > best) best = k, r.dominant = c;
  r.dominant_share = n > 0 ? double(best) / n : 0;
  return r;
}

// The colour map position (0..1) of p if p is within 8 levels of the map, else nullopt.
std::optional<double> map_position(const std::vector<unsigned>& samples, unsigned p) {
  int best = 256;
  std::size_t at = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const int d = distance(samples[i], p);
    if (d < best) best = d, at = i;
  }
  if (best > 8) return std::nullopt;
  return double(at) / double(samples.size() - 1);
}

// The longest legend-like run (see --legend) in columns [x0, x1) of rows [y0, y1): its length, column
// and the span of map positions it covers; 0 if none goes from high (top) to low (bottom).
struct Bar {
  int length = 0, x = -1;
  double span = 0;
};

Bar find_bar(const Image& image, const std::vector<unsigned>& samples, int x0, int x1, int y0, int y1,
             double min_span) {
  Bar best;
  for (int x = x0; x < x1; ++x) {
    int start = -1;
    double first = 0, last = 0;
    bool monotone = true;
    auto close = [&](int end) {
      if (start >= 0 && monotone && first - last >= min_span && end - start > best.length)
        best = Bar{end - start, x, first - last};
      start = -1;
    };
    for (int y = y0; y < y1; ++y) {
      const std::optional<double> t = map_position(samples, rgb(image.at(x, y)));
      if (!t) {
        close(y);
        continue;
      }
      if (start < 0) {
        start = y;
        first = last = *t;
        monotone = true;
      } else {
        monotone = monotone && *t <= last + 0.08;  // the map decreases downwards (small noise allowed)
        last = *t;
      }
    }
    close(y1);
  }
  return best;
}

// The --content checks (see the top of the file); prints what it measured.
bool check_content(const Image& image, const Rect& r, double min_content, double halves_content,
                   const std::string& heat_map, int heat_bins, int pieces) {
  namespace t = unfurl::render::test;
  const t::PixelRect all{r.x, r.y, r.w, r.h};
  const unsigned bg = t::background_colour(image, all);
  const double share = t::content_share(image, all, bg);
  std::printf("  background %06X, content %.1f%% of the region, dominant colours:", bg, 100 * share);
  for (const auto& [c, k] : t::dominant_colours(image, all, 5)) std::printf(" %06X %.1f%%", c, 100 * k);
  std::printf("\n");
  bool ok = share >= min_content;
  if (min_content >= 0)
    std::printf("  content: %.1f%% (needs %.1f%%): %s\n", 100 * share, 100 * min_content, ok ? "ok" : "TOO LITTLE");
  if (halves_content >= 0) {
    const int half = r.w / 2;
    for (int k = 0; k < 2; ++k) {
      const double h = t::content_share(image, t::PixelRect{r.x + k * half, r.y, half, r.h}, bg);
      const bool filled = h >= halves_content;
      std::printf("  %s half: content %.1f%% (needs %.1f%%): %s\n", k == 0 ? "left" : "right", 100 * h,
                  100 * halves_content, filled ? "ok" : "EMPTY");
      ok = ok && filled;
    }
  }
  if (!heat_map.empty()) {
    using unfurl::render::ColormapKind;
    std::optional<ColormapKind> kind;
    for (ColormapKind k : {ColormapKind::viridis, ColormapKind::turbo, ColormapKind::diverging})
      if (heat_map == unfurl::render::colormap_name(k)) kind = k;
    if (!kind) {
      std::printf("  unknown colour map '%s'\n", heat_map.c_str());
      return false;
    }
    const int n = t::colormap_bins(image, t::PixelRect{r.x, r.y, r.w * 3 / 4, r.h}, bg, *kind, 10, 0.01);
    std::printf("  %s: %d of 10 parts of the map shown (needs %d): %s\n", heat_map.c_str(), n, heat_bins,
                n >= heat_bins ? "ok" : "TOO FEW");
    ok = ok && n >= heat_bins;
  }
  if (pieces > 0) {
    const int n = t::content_components(image, all, bg, 0.005);
    std::printf("  %d separate shapes (needs %d): %s\n", n, pieces, n >= pieces ? "ok" : "TOO FEW");
    ok = ok && n >= pieces;
  }
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: unfurl_png_check FILE [MIN_COLOURS] [--region X,Y,W,H] [--textured-halves] [--legend MAP] "
                 "[--sidebar] [--content] [--min-content F] [--halves F] [--heat-bins MAP N] [--pieces N] "
                 "[--colour RRGGBB F]...\n");
    return 2;
  }
  int min_colours = 8;
  bool halves = false, sidebar = false, content = false;
  double min_content = -1, halves_content = -1;
  std::string heat_map;
  int heat_bins = 0, pieces = 0;
  std::optional<Rect> region;
  std::string legend;
  std::vector<std::pair<unsigned, double>> colours;  // --colour: colour, least share
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--textured-halves") == 0) {
      halves = true;
    } else if (std::strcmp(argv[i], "--sidebar") == 0) {
      sidebar = true;
    } else if (std::strcmp(argv[i], "--region") == 0 && i + 1 < argc) {
      Rect r;
      if (std::sscanf(argv[++i], "%d,%d,%d,%d", &r.x, &r.y, &r.w, &r.h) != 4) {
        std::fprintf(stderr, "--region wants X,Y,W,H, got '%s'\n", argv[i]);
        return 2;
      }
      region = r;
    } else if (std::strcmp(argv[i], "--content") == 0) {
      content = true;
    } else if (std::strcmp(argv[i], "--min-content") == 0 && i + 1 < argc) {
      min_content = std::atof(argv[++i]);
      content = true;
    } else if (std::strcmp(argv[i], "--halves") == 0 && i + 1 < argc) {
      halves_content = std::atof(argv[++i]);
      content = true;
    } else if (std::strcmp(argv[i], "--heat-bins") == 0 && i + 2 < argc) {
      heat_map = argv[++i];
      heat_bins = std::atoi(argv[++i]);
      content = true;
    } else if (std::strcmp(argv[i], "--pieces") == 0 && i + 1 < argc) {
      pieces = std::atoi(argv[++i]);
      content = true;
    } else if (std::strcmp(argv[i], "--colour") == 0 && i + 2 < argc) {
      const unsigned c = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 16));
      colours.emplace_back(c, std::atof(argv[++i]));
    } else if (std::strcmp(argv[i], "--legend") == 0 && i + 1 < argc) {
      legend = argv[++i];
    } else {
      min_colours = std::atoi(argv[i]);
    }
  }
  try {
    const Image image = unfurl::render::read_png(argv[1]);
    const Region all = measure(image, 0, image.width, 0, image.height);
    std::printf("%s: %dx%d, %zu distinct colours\n", argv[1], image.width, image.height, all.colours);
    bool ok = static_cast<int>(all.colours) >= min_colours;
    const Rect r = region.value_or(Rect{0, 0, image.width, image.height});
    if (r.x < 0 || r.y < 0 || r.w < 1 || r.h < 1 || r.x + r.w > image.width || r.y + r.h > image.height) {
      std::fprintf(stderr, "region %d,%d %dx%d is not inside the image\n", r.x, r.y, r.w, r.h);
      return 1;
    }
    if (region) std::printf("  scene region %d,%d %dx%d\n", r.x, r.y, r.w, r.h);
    if (halves) {
      const int half = r.w / 2;
      for (int k = 0; k < 2; ++k) {
        const int x0 = r.x + k * half + half * 15 / 100, x1 = r.x + k * half + half * 85 / 100;
        const Region m = measure(image, x0, x1, r.y + r.h * 15 / 100, r.y + r.h * 85 / 100);
        const bool textured = static_cast<int>(m.colours) >= min_colours && m.dark >= 0.03 && m.light >= 0.03;
        std::printf("  %s half: %zu colours, %.1f%% dark, %.1f%% light: %s\n", k == 0 ? "left" : "right", m.colours,
                    100 * m.dark, 100 * m.light, textured ? "textured" : "NOT textured");
        ok = ok && textured;
      }
    }
    for (const auto& [c, least] : colours) {
      long long near = 0;
      for (int y = r.y; y < r.y + r.h; ++y)
        for (int x = r.x; x < r.x + r.w; ++x) near += distance(rgb(image.at(x, y)), c) <= 12;
      const double share = static_cast<double>(near) / (static_cast<double>(r.w) * r.h);
      std::printf("  colour %06X on %.3f%% of the region (needs %.3f%%): %s\n", c, 100 * share, 100 * least,
                  share >= least ? "found" : "NOT found");
      ok = ok && share >= least;
    }
    if (content) ok = check_content(image, r, min_content, halves_content, heat_map, heat_bins, pieces) && ok;
    std::vector<unsigned> samples;
    if (!legend.empty() || sidebar) {
      using unfurl::render::ColormapKind;
      ColormapKind kind = ColormapKind::viridis;
      bool known = legend.empty();
      for (ColormapKind k : {ColormapKind::viridis, ColormapKind::turbo, ColormapKind::diverging})
        if (legend == unfurl::render::colormap_name(k)) kind = k, known = true;
      if (!known) {
        std::fprintf(stderr, "unknown colour map '%s'\n", legend.c_str());
        return 2;
      }
      for (int i = 0; i <= 255; ++i) {
        const Eigen::Vector3f c = unfurl::render::colormap_color(kind, i / 255.0);
        auto q = [](float v) { return unsigned(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
        samples.push_back(q(c.x()) << 16 | q(c.y()) << 8 | q(c.z()));
      }
    }
    const int min_bar = r.h * 30 / 100;
    if (!legend.empty()) {
      const Bar bar = find_bar(image, samples, r.x + r.w * 60 / 100, r.x + r.w, r.y, r.y + r.h, 0.8);
      const bool found = bar.length >= min_bar;
      std::printf("  %s legend bar: %d px long at x %d (needs %d), spans %.0f%% of the map: %s\n", legend.c_str(),
                  bar.length, bar.x, min_bar, 100 * bar.span, found ? "found" : "NOT found");
      ok = ok && found;
    }
    if (sidebar) {
      if (r.x < 1) {
        std::printf("  sidebar: none (the region starts at x = 0)\n");
        ok = false;
      } else {
        const Region side = measure(image, 0, r.x, 0, image.height);
        const Region scene = measure(image, r.x, r.x + r.w, r.y, r.y + r.h);
        const Bar bar = find_bar(image, samples, 0, r.x, 0, image.height, 0.8);
        const bool plain =
            side.dominant_share >= 0.4 && distance(side.dominant, scene.dominant) > 8 && bar.length < min_bar;
        std::printf("  sidebar: %06X on %.0f%% (scene background %06X), legend-like run %d px: %s\n", side.dominant,
                    100 * side.dominant_share, scene.dominant, bar.length,
                    plain ? "not the scene" : "LOOKS LIKE SCENE");
        ok = ok && plain;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
