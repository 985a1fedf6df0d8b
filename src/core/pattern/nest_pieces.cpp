#include "core/pattern/nest_pieces.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "core/error.h"
#include "core/flatten/charts/chart_name.h"
#include "core/pattern/grain_line.h"
#include "core/pattern/overlapping_regions.h"
#include "core/pattern/piece_outline.h"
#include "core/pattern/seam_allowance.h"

namespace unfurl {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

double area_of(const std::vector<MatrixX2d>& polys) {
  double a = 0;
  for (const MatrixX2d& P : polys)
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      const Eigen::Index j = (i + 1) % P.rows();
      a += 0.5 * (P(i, 0) * P(j, 1) - P(j, 0) * P(i, 1));
    }
  return a;
}

// Lowest and highest y of the polygons' boundary inside each column [c h, (c+1) h) of x >= 0.
struct Profile {
  std::vector<double> bottom, top;
};
Profile profile(const std::vector<MatrixX2d>& polys, double h, int columns) {
  Profile p{std::vector<double>(static_cast<size_t>(columns), kInf), std::vector<double>(static_cast<size_t>(columns), -kInf)};
  auto visit = [&](int c, double y) {
    if (c < 0 || c >= columns) return;
    p.bottom[static_cast<size_t>(c)] = std::min(p.bottom[static_cast<size_t>(c)], y);
    p.top[static_cast<size_t>(c)] = std::max(p.top[static_cast<size_t>(c)], y);
  };
  for (const MatrixX2d& P : polys)
    for (Eigen::Index i = 0; i < P.rows(); ++i) {
      Eigen::Vector2d a = P.row(i), b = P.row((i + 1) % P.rows());
      if (a.x() > b.x()) std::swap(a, b);
      const int c0 = static_cast<int>(std::floor(a.x() / h)), c1 = static_cast<int>(std::floor(b.x() / h));
      for (int c = c0; c <= c1; ++c) {  // the edge clipped to the column: its two ends
        const double x0 = std::max(a.x(), c * h), x1 = std::min(b.x(), (c + 1) * h);
        const double dx = b.x() - a.x();
        auto y_at = [&](double x) { return dx > 0 ? a.y() + (x - a.x()) / dx * (b.y() - a.y()) : a.y(); };
        visit(c, y_at(x0));
        visit(c, y_at(x1));
        if (dx == 0) visit(c, b.y());
      }
    }
  for (int c = 0; c < columns; ++c)  // a column the polygons only touch at its left edge
    if (p.bottom[static_cast<size_t>(c)] == kInf && c > 0) {
      p.bottom[static_cast<size_t>(c)] = p.bottom[static_cast<size_t>(c - 1)];
      p.top[static_cast<size_t>(c)] = p.top[static_cast<size_t>(c - 1)];
    }
  return p;
}

std::vector<MatrixX2d> transformed(const std::vector<MatrixX2d>& polys, const ChartPlacement& t) {
  std::vector<MatrixX2d> out;
  for (const MatrixX2d& P : polys) out.push_back(t.apply(P));
  return out;
}
}  // namespace

NestResult nest_pieces(const Flattening& f, const NestOptions& opts) {
  if (!(opts.sheet_width_mm > 0)) throw InvalidInput(error_message("--sheet-width", "must be a positive width in mm"));
  if (!(opts.spacing_mm >= 0)) throw InvalidInput(error_message("--spacing", "must be 0 or more mm"));
  if (!(opts.column_mm > 0)) throw InvalidInput(error_message("nesting", "column width must be positive"));
  if (!f.uv_scale_is_physical)
    throw InvalidInput(error_message(f.method, "flat coordinates are not millimetres: nothing to nest on a sheet"));
  const double h = opts.column_mm, W = opts.sheet_width_mm;
  const int sheet_columns = static_cast<int>(std::floor(W / h + 1e-9));
  const size_t n = f.charts.size();
  std::vector<std::vector<MatrixX2d>> cut(n), grown(n);  // own frame
  std::vector<double> turn(n), turn_mirrored(n);        // rotation that puts the grain along +y
  std::vector<double> cut_area(n);
  for (size_t k = 0; k < n; ++k) {
    Chart own = f.charts[k];
    own.placement = {};
    const std::vector<OutlineLoop> loops = piece_outline(own);
    if (loops.empty()) throw InvalidInput(error_message(chart_name(f.charts[k], k), "has no flat outline"));
    cut[k] = seam_allowance(loops, {.width_mm = opts.allowance_mm, .miter_limit = opts.miter_limit});
    cut_area[k] = area_of(cut[k]);
    std::vector<OutlineLoop> outer = {loops.front()};
    grown[k] = seam_allowance(outer, {.width_mm = opts.allowance_mm + opts.spacing_mm / 2, .miter_limit = opts.miter_limit});
    const Eigen::Vector2d g = grain_direction(own, opts.grain_deg);
    turn[k] = std::atan2(1.0, 0.0) - std::atan2(g.y(), g.x());
    turn_mirrored[k] = std::atan2(1.0, 0.0) - std::atan2(g.y(), -g.x());  // the grain of the mirror image
  }
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cut_area[a] > cut_area[b]; });

  const auto nest = [&](bool allow_mirror) {
    NestResult r;
    r.sheet_width_mm = W;
    r.placements.resize(n);
    std::vector<double> sky(static_cast<size_t>(sheet_columns), 0.0);
    for (size_t k : order) {
      struct Best {
        double y = kInf;
        int col = 0;
        ChartPlacement at;
        Profile prof;
        int columns = 0;
      } best;
      for (int variant = 0; variant < (allow_mirror ? 4 : 2); ++variant) {
        const bool mirror = variant >= 2;
        ChartPlacement t{Eigen::Vector2d::Zero(), (mirror ? turn_mirrored[k] : turn[k]) + (variant % 2) * M_PI, mirror};
        std::vector<MatrixX2d> P = transformed(grown[k], t);
        Eigen::Vector2d lo = Eigen::Vector2d::Constant(kInf);
        for (const MatrixX2d& Q : P) lo = lo.cwiseMin(Q.colwise().minCoeff().transpose());
        t.translation = -lo;  // its box from the origin
        P = transformed(grown[k], t);
        double width = 0;
        for (const MatrixX2d& Q : P) width = std::max(width, Q.col(0).maxCoeff());
        const int columns = static_cast<int>(std::floor(width / h)) + 1;
        if (columns > sheet_columns) {
          char b[160];
          std::snprintf(b, sizeof b, "is %.1f mm wide with its grain along the sheet (allowance and spacing included), more than the sheet's %.1f mm",
                        width, W);
          throw InvalidInput(error_message(chart_name(f.charts[k], k), b));
        }
        const Profile prof = profile(P, h, columns);
        for (int col = 0; col + columns <= sheet_columns; ++col) {
          double y = 0;
          for (int c = 0; c < columns; ++c)
            y = std::max(y, sky[static_cast<size_t>(col + c)] - prof.bottom[static_cast<size_t>(c)]);
          if (y < best.y - 1e-9) best = {y, col, t, prof, columns};
        }
      }
      for (int c = 0; c < best.columns; ++c) {
        double& s = sky[static_cast<size_t>(best.col + c)];
        s = std::max(s, best.y + best.prof.top[static_cast<size_t>(c)]);
      }
      best.at.translation += Eigen::Vector2d(best.col * h, best.y);
      r.placements[k] = best.at;
    }
    double used = 0;
    for (size_t k = 0; k < n; ++k) {
      for (const MatrixX2d& Q : transformed(grown[k], r.placements[k])) r.sheet_length_mm = std::max(r.sheet_length_mm, Q.col(1).maxCoeff());
      used += cut_area[k];
    }
    r.used_percent = r.sheet_length_mm > 0 ? 100.0 * used / (W * r.sheet_length_mm) : 0;
    std::vector<std::vector<MatrixX2d>> placed_cuts;
    placed_cuts.reserve(n);
    for (size_t k = 0; k < n; ++k) placed_cuts.push_back(transformed(cut[k], r.placements[k]));
    r.overlapping_pairs = static_cast<int>(overlapping_regions(placed_cuts).size());
    return r;
  };
  NestResult plain = nest(false);
  if (!opts.allow_mirror) return plain;
  NestResult mirrored = nest(true);  // kept only where it saves sheet length
  return mirrored.sheet_length_mm < plain.sheet_length_mm - 1e-9 ? mirrored : plain;
}

}  // namespace unfurl
