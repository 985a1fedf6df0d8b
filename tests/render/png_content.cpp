#include "png_content.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace unfurl::render::test {

namespace {

unsigned rgb(const Rgba8& p) { return unsigned(p[0]) << 16 | unsigned(p[1]) << 8 | p[2]; }

int channel_distance(unsigned a, unsigned b) {
  int d = 0;
  for (int s : {16, 8, 0}) d = std::max(d, std::abs(int((a >> s) & 255) - int((b >> s) & 255)));
  return d;
}

bool is_content(const Image& image, int x, int y, unsigned background) {
  return channel_distance(rgb(image.at(x, y)), background) > 8;
}

}  // namespace

unsigned background_colour(const Image& image, const PixelRect& r) {
  const auto colours = dominant_colours(image, r, 1);
  return colours.empty() ? 0u : colours.front().first;
}

double content_share(const Image& image, const PixelRect& r, unsigned background) {
  long n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) n += is_content(image, x, y, background) ? 1 : 0;
  return r.w * r.h > 0 ? double(n) / (double(r.w) * r.h) : 0.0;
}

std::vector<std::pair<unsigned, double>> dominant_colours(const Image& image, const PixelRect& r, int n) {
  std::map<unsigned, long> count;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) ++count[rgb(image.at(x, y))];
  std::vector<std::pair<unsigned, double>> out;
  for (const auto& [c, k] : count) out.emplace_back(c, double(k) / (double(r.w) * r.h));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  if (static_cast<int>(out.size()) > n) out.resize(static_cast<std::size_t>(n));
  return out;
}

int colormap_bins(const Image& image, const PixelRect& r, unsigned background, ColormapKind kind, int bins,
                  double min_share) {
  constexpr int kSamples = 256;
  std::vector<Eigen::Vector3f> dirs;
  for (int i = 0; i < kSamples; ++i) dirs.push_back(colormap_color(kind, i / double(kSamples - 1)).normalized());
  const float cos_limit = std::cos(2.0f * 3.14159265f / 180.0f);
  std::vector<long> in_bin(static_cast<std::size_t>(bins), 0);
  long content = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) {
      if (!is_content(image, x, y, background)) continue;
      ++content;
      const Rgba8 p = image.at(x, y);
      const Eigen::Vector3f c(p[0], p[1], p[2]);
      if (c.maxCoeff() <= 24.0f) continue;
      const Eigen::Vector3f d = c.normalized();
      int best = -1;
      float best_cos = cos_limit;
      for (int i = 0; i < kSamples; ++i) {
        const float k = d.dot(dirs[static_cast<std::size_t>(i)]);
        if (k > best_cos) best_cos = k, best = i;
      }
      if (best >= 0) ++in_bin[static_cast<std::size_t>(std::min(bins - 1, best * bins / kSamples))];
    }
  int shown = 0;
  for (long k : in_bin) shown += content > 0 && double(k) >= min_share * double(content) ? 1 : 0;
  return shown;
}

int content_components(const Image& image, const PixelRect& r, unsigned background, double min_share) {
  std::vector<int> label(static_cast<std::size_t>(r.w) * static_cast<std::size_t>(r.h), -1);
  auto at = [&](int x, int y) -> int& { return label[static_cast<std::size_t>(y - r.y) * r.w + (x - r.x)]; };
  int big = 0;
  std::vector<std::pair<int, int>> stack;
  for (int y0 = r.y; y0 < r.y + r.h; ++y0)
    for (int x0 = r.x; x0 < r.x + r.w; ++x0) {
      if (at(x0, y0) >= 0 || !is_content(image, x0, y0, background)) continue;
      long size = 0;
      stack.assign(1, {x0, y0});
      at(x0, y0) = 1;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++size;
        const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
        for (int k = 0; k < 4; ++k) {
          if (nx[k] < r.x || ny[k] < r.y || nx[k] >= r.x + r.w || ny[k] >= r.y + r.h) continue;
          if (at(nx[k], ny[k]) >= 0 || !is_content(image, nx[k], ny[k], background)) continue;
          at(nx[k], ny[k]) = 1;
          stack.push_back({nx[k], ny[k]});
        }
      }
      big += double(size) >= min_share * double(r.w) * r.h ? 1 : 0;
    }
  return big;
}

}  // namespace unfurl::render::test
