#include "core/analysis/distortion.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

namespace unfurl {

namespace {
struct Accumulator {
  double weighted = 0, max = 0;
  void add(double value, double w) {
    weighted += w * value;
    max = std::max(max, value);
  }
  // NaN when no triangle was measured: no value is better than one outside the measure's range.
  MeanMax result(double total_w) const {
    if (!(total_w > 0)) return {std::nan(""), std::nan("")};
    return {weighted / total_w, max};
  }
};

double flat_area(const TriMesh& m, int t) {
  const Eigen::Vector2d a = m.UV.row(m.FUV(t, 0)), b = m.UV.row(m.FUV(t, 1)), c = m.UV.row(m.FUV(t, 2));
  const Eigen::Vector2d e1 = b - a, e2 = c - a;
  return 0.5 * std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}
}  // namespace

double area_normalising_scale(const TriMesh& m) {
  if (!m.has_uv()) throw InvalidInput(error_message("distortion", "mesh has no texture coordinates"));
  double a3 = 0, a2 = 0;
  for (int t = 0; t < m.num_faces(); ++t) {
    const Eigen::Vector3d A = m.V.row(m.F(t, 0)), B = m.V.row(m.F(t, 1)), C = m.V.row(m.F(t, 2));
    a3 += 0.5 * (B - A).cross(C - A).norm();
    a2 += flat_area(m, t);
  }
  if (!(a2 > 0) || !std::isfinite(a2)) return 1.0;
  return std::sqrt(a3 / a2);
}

DistortionSummary summarize_distortion(const TriMesh& m, const DistortionOptions& opts) {
  const double scale = opts.normalise_area ? area_normalising_scale(m) : 1.0;
  DistortionSummary s = summarize_distortion(m, affine_distortion(m, scale), scale);
  s.scale_rule = opts.normalise_area ? "area-normalised" : "physical (mm)";
  return s;
}

DistortionSummary summarize_distortion(const TriMesh& m, const AffineDistortion& d, double uv_scale) {
  DistortionSummary s;
  s.uv_scale = uv_scale;
  s.scale_rule = uv_scale == 1.0 ? "physical (mm)" : "scaled";
  s.triangles = m.num_faces();
  const double inf = std::numeric_limits<double>::infinity();
  double min_dp = inf, max_dp = 0, min_dq = inf, max_dq = 0, min_j = inf, max_j = 0, total_w = 0;
  Accumulator conf, area, iso, sd;
  for (int t = 0; t < m.num_faces(); ++t) {
    s.area3d += d.area3d[t];
    if (d.flag[t] == 2) {
      ++s.degenerate;
      continue;
    }
    if (d.flag[t] == 1) ++s.flipped;
    s.area_flat += uv_scale * uv_scale * flat_area(m, t);
    const double p = d.dp[t], q = d.dq[t], j = p * q, w = d.area3d[t];
    min_dp = std::min(min_dp, p);
    max_dp = std::max(max_dp, p);
    min_dq = std::min(min_dq, q);
    max_dq = std::max(max_dq, q);
    min_j = std::min(min_j, j);
    max_j = std::max(max_j, j);
    total_w += w;
    conf.add(p / q, w);
    area.add(std::max(j, 1 / j), w);
    iso.add(std::max(p, 1 / q), w);
    sd.add(p * p + q * q + 1 / (p * p) + 1 / (q * q), w);
  }
  if (!(max_dp > 0)) {
    s.min_dp = s.max_dp = s.min_dq = s.max_dq = std::nan("");
    s.homogeneity_p = s.homogeneity_q = s.homogeneity = s.aspect_ratio = std::nan("");
  } else {
    s.min_dp = min_dp;
    s.max_dp = max_dp;
    s.min_dq = min_dq;
    s.max_dq = max_dq;
    s.homogeneity_p = min_dp / max_dp;
    s.homogeneity_q = min_dq / max_dq;
    s.homogeneity = min_j / max_j;
    s.aspect_ratio = min_dp / max_dq;
  }
  s.conformal = conf.result(total_w);
  s.area = area.result(total_w);
  s.isometric = iso.result(total_w);
  s.symmetric_dirichlet = sd.result(total_w);
  // Edge-length error, each corner edge of each triangle (interior edges count from both sides,
  // which is exact for split seams, where the two sides differ).
  double err_sum = 0, err_max = 0;
  long edges = 0;
  for (int t = 0; t < m.num_faces(); ++t) {
    if (d.flag[t] == 2) continue;
    for (int k = 0; k < 3; ++k) {
      const int k2 = (k + 1) % 3;
      const double L3 = (m.V.row(m.F(t, k2)) - m.V.row(m.F(t, k))).norm();
      const double L2 = uv_scale * (m.UV.row(m.FUV(t, k2)) - m.UV.row(m.FUV(t, k))).norm();
      if (!(L3 > 0)) continue;
      const double e = std::abs(L2 - L3) / L3;
      err_sum += e;
      err_max = std::max(err_max, e);
      ++edges;
    }
  }
  s.edge_length_error = edges > 0 ? MeanMax{err_sum / edges, err_max} : MeanMax{std::nan(""), std::nan("")};
  return s;
}

std::vector<DistortionSummary> summarize_pieces(const TriMesh& m, const Eigen::VectorXi& piece, int num_pieces,
                                                const DistortionOptions& opts) {
  if (piece.size() != m.num_faces())
    throw InvalidInput(error_message("summarize_pieces", "need one piece index per triangle"));
  if (num_pieces < 0 || (piece.size() > 0 && (piece.minCoeff() < 0 || piece.maxCoeff() >= num_pieces)))
    throw InvalidInput(
        error_message("summarize_pieces", "piece index outside [0, " + std::to_string(num_pieces) + ")"));
  const double scale = opts.normalise_area ? area_normalising_scale(m) : 1.0;
  const AffineDistortion d = affine_distortion(m, scale);
  std::vector<std::vector<int>> faces(static_cast<size_t>(num_pieces));
  for (int t = 0; t < m.num_faces(); ++t) faces[static_cast<size_t>(piece[t])].push_back(t);
  std::vector<DistortionSummary> out;
  out.reserve(faces.size());
  // Each piece's triangles over its own rows of V and UV (the same values), so that the cost is the
  // piece's size, not the whole mesh's per piece.
  std::vector<int> vmap(static_cast<size_t>(m.V.rows()), -1), uvmap(static_cast<size_t>(m.UV.rows()), -1);
  auto local = [](std::vector<int>& map, std::vector<int>& rows, int r) {
    int& l = map[static_cast<size_t>(r)];
    if (l < 0) {
      l = static_cast<int>(rows.size());
      rows.push_back(r);
    }
    return l;
  };
  for (const std::vector<int>& fs : faces) {
    TriMesh sub;
    std::vector<int> vs, us;
    sub.F.resize(static_cast<Eigen::Index>(fs.size()), 3);
    sub.FUV.resize(static_cast<Eigen::Index>(fs.size()), 3);
    for (size_t i = 0; i < fs.size(); ++i)
      for (int c = 0; c < 3; ++c) {
        sub.F(static_cast<Eigen::Index>(i), c) = local(vmap, vs, m.F(fs[i], c));
        sub.FUV(static_cast<Eigen::Index>(i), c) = local(uvmap, us, m.FUV(fs[i], c));
      }
    sub.V = m.V(vs, Eigen::all);
    sub.UV = m.UV(us, Eigen::all);
    for (int v : vs) vmap[static_cast<size_t>(v)] = -1;
    for (int u : us) uvmap[static_cast<size_t>(u)] = -1;
    const AffineDistortion sd{d.dp(fs), d.dq(fs), d.phi(fs), d.det(fs), d.area3d(fs), d.flag(fs)};
    DistortionSummary s = summarize_distortion(sub, sd, scale);
    s.scale_rule = opts.normalise_area ? "area-normalised" : "physical (mm)";
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace unfurl
