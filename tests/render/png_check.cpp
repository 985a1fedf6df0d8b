// unfurl_png_check FILE [MIN_COLOURS] [--textured-halves]: exits 0 if FILE is a readable image with
// at least MIN_COLOURS (default 8) distinct RGB colours, i.e. not blank; prints what it found.
// With --textured-halves, the middle of each half of the image (the two sides of the split view,
// 15%..85% of each half's width and of the height) must itself have MIN_COLOURS colours and both
// dark (luminance < 90) and light (> 170) pixels, at least 3% each: a checker on both sides.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <set>

#include "render/image.h"

namespace {

struct Region {
  std::size_t colours = 0;
  double dark = 0, light = 0;  // shares of the pixels
};

Region measure(const unfurl::render::Image& image, int x0, int x1, int y0, int y1) {
  std::set<unsigned> colours;
  long dark = 0, light = 0, n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const unfurl::render::Rgba8 p = image.at(x, y);
      colours.insert(unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]);
      const double lum = 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
      dark += lum < 90 ? 1 : 0;
      light += lum > 170 ? 1 : 0;
      ++n;
    }
  Region r;
  r.colours = colours.size();
  r.dark = n > 0 ? double(dark) / n : 0;
  r.light = n > 0 ? double(light) / n : 0;
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: unfurl_png_check FILE [MIN_COLOURS] [--textured-halves]\n");
    return 2;
  }
  int min_colours = 8;
  bool halves = false;
  for (int i = 2; i < argc; ++i) {
    if (std::strcmp(argv[i], "--textured-halves") == 0) {
      halves = true;
    } else {
      min_colours = std::atoi(argv[i]);
    }
  }
  try {
    const unfurl::render::Image image = unfurl::render::read_png(argv[1]);
    const Region all = measure(image, 0, image.width, 0, image.height);
    std::printf("%s: %dx%d, %zu distinct colours\n", argv[1], image.width, image.height, all.colours);
    bool ok = static_cast<int>(all.colours) >= min_colours;
    if (halves) {
      const int half = image.width / 2;
      for (int k = 0; k < 2; ++k) {
        const int x0 = k * half + half * 15 / 100, x1 = k * half + half * 85 / 100;
        const Region r = measure(image, x0, x1, image.height * 15 / 100, image.height * 85 / 100);
        const bool textured = static_cast<int>(r.colours) >= min_colours && r.dark >= 0.03 && r.light >= 0.03;
        std::printf("  %s half: %zu colours, %.1f%% dark, %.1f%% light: %s\n", k == 0 ? "left" : "right", r.colours,
                    100 * r.dark, 100 * r.light, textured ? "textured" : "NOT textured");
        ok = ok && textured;
      }
    }
    return ok ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
