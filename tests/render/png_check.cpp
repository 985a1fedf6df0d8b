// unfurl_png_check FILE [MIN_COLOURS]: exits 0 if FILE is a readable image with at least MIN_COLOURS
// (default 8) distinct RGB colours, i.e. not blank; prints what it found.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <set>

#include "render/image.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: unfurl_png_check FILE [MIN_COLOURS]\n");
    return 2;
  }
  const int min_colours = argc > 2 ? std::atoi(argv[2]) : 8;
  try {
    const unfurl::render::Image image = unfurl::render::read_png(argv[1]);
    std::set<unsigned> colours;
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      colours.insert(unsigned(image.rgba[i]) << 16 | unsigned(image.rgba[i + 1]) << 8 | image.rgba[i + 2]);
    }
    std::printf("%s: %dx%d, %zu distinct colours\n", argv[1], image.width, image.height, colours.size());
    return static_cast<int>(colours.size()) >= min_colours ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
