#pragma once
// Flattenings and measurements shared by the pattern tests.
#include <string>
#include <vector>

#include "core/flatten/flattening.h"

namespace unfurl::test {

/// The rectangle [0,100] x [0,60] (z = 0) on an irregular grid (x at 0 13 27 50 71 100, y at 0 7 22
/// 41 60), cut at x = 50 into two charts: the left one with UV = xy, the right one with UV = (x - 50,
/// y_scale y) in its own frame, placed turned by 90 degrees at (200, 10). Their seam is x = 50.
Flattening two_piece_plane(double y_scale = 1.0);

/// The shoe last cut into its three regions (Bennis Fig. 14), geodesic on a coarse grid.
Flattening shoe_last_regions();
/// The sphere's pieces, geodesic with automatic initial curves on a coarse grid.
Flattening sphere_pieces();

/// Runs a shell command; returns its exit status.
int run(const std::string& command);

/// An RGB image read from a PNG (stb_image).
struct Rgb {
  int width = 0, height = 0;
  std::vector<unsigned char> px;  ///< width * height * 3
  const unsigned char* at(int x, int y) const { return &px[3 * (static_cast<size_t>(y) * width + x)]; }
};
Rgb read_rgb(const std::string& png);

/// Coverage in [0,1] of colour `c` (RGB in [0,1]) over white at pixel p, when p lies on the line
/// from white to c (within `tol` of it, in 0..255 units); else -1.
double coverage(const unsigned char* p, const std::array<double, 3>& c, double tol = 12);

/// Sum of coverage of colour `c` over the whole image, in pixels.
double covered_pixels(const Rgb& img, const std::array<double, 3>& c);

/// A scratch file path under the build tree (its folder created).
std::string scratch(const std::string& name);

}  // namespace unfurl::test
