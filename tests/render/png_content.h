#pragma once
// What a rendered picture holds, for unfurl_png_check (tests/cli/render_content_test.sh): its
// background, how much of it is drawn, which colour-map colours it shows, how many separate shapes.
#include <string>
#include <vector>

#include "render/colormap.h"
#include "render/image.h"

namespace unfurl::render::test {

/// A rectangle of an image, top-left corner and size in pixels.
struct PixelRect {
  int x = 0, y = 0, w = 0, h = 0;
};

/// The most common colour of `r` in `image` (0xRRGGBB): the background of a rendered view.
unsigned background_colour(const Image& image, const PixelRect& r);

/// Share of the pixels of `r` more than 8 levels (any channel) from `background`.
double content_share(const Image& image, const PixelRect& r, unsigned background);

/// The colours covering most of `r`, most common first, as (0xRRGGBB, share), at most `n`.
std::vector<std::pair<unsigned, double>> dominant_colours(const Image& image, const PixelRect& r, int n);

/// How many of `bins` equal parts of colour map `kind` the content pixels of `r` show, each bin
/// counted when at least `min_share` of the content pixels fall in it. A pixel falls in the bin of
/// the map colour it is a shade of (lit surfaces scale the colour: compared by direction in RGB,
/// within 2 degrees, and brighter than 24 levels); other pixels (background, lines, text) count for none.
int colormap_bins(const Image& image, const PixelRect& r, unsigned background, ColormapKind kind, int bins,
                  double min_share);

/// Connected regions (4-neighbours) of content pixels in `r` covering at least `min_share` of it.
int content_components(const Image& image, const PixelRect& r, unsigned background, double min_share);

}  // namespace unfurl::render::test
