#include "pattern_fixtures.h"

#include <stb_image.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"

namespace unfurl::test {

Flattening two_piece_plane(double y_scale) {
  const std::vector<double> xs = {0, 13, 27, 50, 71, 100}, ys = {0, 7, 22, 41, 60};
  const int nx = static_cast<int>(xs.size()), ny = static_cast<int>(ys.size());
  MatrixX3d V(nx * ny, 3);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) V.row(i * ny + j) << xs[static_cast<size_t>(i)], ys[static_cast<size_t>(j)], 0;
  std::vector<Chart> charts(2);
  for (int side = 0; side < 2; ++side) {
    const int i0 = side == 0 ? 0 : 3, i1 = side == 0 ? 3 : nx - 1;
    Chart& c = charts[static_cast<size_t>(side)];
    const int w = i1 - i0 + 1;
    c.mesh.V.resize(w * ny, 3);
    c.mesh.UV.resize(w * ny, 2);
    for (int i = i0; i <= i1; ++i)
      for (int j = 0; j < ny; ++j) {
        const int l = (i - i0) * ny + j, g = i * ny + j;
        c.mesh.V.row(l) = V.row(g);
        c.source_vertex.push_back(g);
        c.mesh.UV.row(l) << xs[static_cast<size_t>(i)] - (side == 0 ? 0 : 50), (side == 0 ? 1.0 : y_scale) * ys[static_cast<size_t>(j)];
      }
    c.mesh.F.resize(2 * (w - 1) * (ny - 1), 3);
    int f = 0;
    for (int i = 0; i + 1 < w; ++i)
      for (int j = 0; j + 1 < ny; ++j) {
        const int a = i * ny + j, b = (i + 1) * ny + j;
        c.mesh.F.row(f++) << a, b, b + 1;
        c.mesh.F.row(f++) << a, b + 1, a + 1;
      }
    c.mesh.FUV = c.mesh.F;
    if (side == 1) c.placement = {Eigen::Vector2d(200, 10), M_PI / 2};
    c.figures.method = "test";
  }
  return assemble_flattening("test", V, std::move(charts), true);
}

Flattening shoe_last_regions() {
  const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), 41, 31);
  return flatten_last_regions(g, "geodesic", {});
}

Flattening sphere_pieces() {
  const SampledGrid g = sample_grid(*make_builtin_surface("sphere"), 33, 33);
  return flatten_grid(g, "geodesic", {});
}

int run(const std::string& command) { return std::system(command.c_str()); }

Rgb read_rgb(const std::string& png) {
  Rgb img;
  int n = 0;
  unsigned char* data = stbi_load(png.c_str(), &img.width, &img.height, &n, 3);
  if (!data) throw std::runtime_error("cannot read " + png);
  img.px.assign(data, data + 3 * static_cast<size_t>(img.width) * img.height);
  stbi_image_free(data);
  return img;
}

double coverage(const unsigned char* p, const std::array<double, 3>& c, double tol) {
  // p = 255 + a (255 c - 255) per channel: a from the channel where c is farthest from white
  int k = 0;
  for (int ch = 1; ch < 3; ++ch)
    if (c[static_cast<size_t>(ch)] < c[static_cast<size_t>(k)]) k = ch;
  const double a = (255.0 - p[k]) / (255.0 - 255.0 * c[static_cast<size_t>(k)]);
  if (a < -0.02 || a > 1.02) return -1;
  for (int ch = 0; ch < 3; ++ch)
    if (std::abs(255.0 + a * (255.0 * c[static_cast<size_t>(ch)] - 255.0) - p[ch]) > tol) return -1;
  return std::clamp(a, 0.0, 1.0);
}

double covered_pixels(const Rgb& img, const std::array<double, 3>& c) {
  double sum = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const unsigned char* p = img.at(x, y);
      if (p[0] == 255 && p[1] == 255 && p[2] == 255) continue;
      const double a = coverage(p, c);
      if (a > 0) sum += a;
    }
  return sum;
}

std::string scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(UNFURL_BINARY_DIR) / "test_scratch" / "pattern";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace unfurl::test
