#include "core/cad/clip_to_trim.h"

#include <array>
#include <cmath>

namespace unfurl {
namespace {

constexpr int kBisections = 32;  // 2^-32 of an edge: 2e-10 of a grid step

/// `x` moved by whole periods to within half a period of `ref` (periodic parameter of period p).
double unwrap(double x, double ref, double p) { return x - p * std::round((x - ref) / p); }

/// `x` moved by whole periods into [lo, lo + p).
double wrap(double x, double lo, double p) { return x - p * std::floor((x - lo) / p); }

double signed_area(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

/// The first parameter s in [0, 1] at which a + s (b - a) meets a segment of the polylines, or -1.
double first_crossing(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<MatrixX2d>& polylines) {
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  double best = 2;
  for (const MatrixX2d& P : polylines)
    for (Eigen::Index k = 0; k + 1 < P.rows(); ++k) {
      const Eigen::Vector2d p = P.row(k).transpose(), q = P.row(k + 1).transpose();
      if (std::max(p.x(), q.x()) < lo.x() || std::min(p.x(), q.x()) > hi.x() || std::max(p.y(), q.y()) < lo.y() ||
          std::min(p.y(), q.y()) > hi.y())
        continue;
      const Eigen::Vector2d e = q - p, w = p - a;
      const double den = d.x() * e.y() - d.y() * e.x();
      if (den == 0) continue;
      const double s = (w.x() * e.y() - w.y() * e.x()) / den, r = (w.x() * d.y() - w.y() * d.x()) / den;
      if (s >= 0 && s <= 1 && r >= 0 && r <= 1) best = std::min(best, s);
    }
  return best <= 1 ? best : -1;
}

}  // namespace

Chart clip_chart_to_trim(const Chart& chart, const MatrixX2d& source_uv, const ParamDomain& d, const TrimTest& inside,
                         const std::vector<MatrixX2d>& trim_uv, TrimCuts& cuts, TrimClipCount* count) {
  const TriMesh& m = chart.mesh;
  const double pu = d.u1 - d.u0, pv = d.v1 - d.v0;
  auto classify = [&](Eigen::Vector2d p) {
    if (d.periodic_u) p.x() = wrap(p.x(), d.u0, pu);
    if (d.periodic_v) p.y() = wrap(p.y(), d.v0, pv);
    return inside(p.x(), p.y());
  };
  const Eigen::Index n = m.V.rows();
  std::vector<unsigned char> in(static_cast<size_t>(n));
  for (Eigen::Index l = 0; l < n; ++l)
    in[static_cast<size_t>(l)] = classify(source_uv.row(chart.source_vertex[static_cast<size_t>(l)]).transpose()) ? 1 : 0;

  std::vector<Eigen::Vector3d> V;  // the chart's vertices, then its cut points
  std::vector<int> source;
  for (Eigen::Index l = 0; l < n; ++l) {
    V.emplace_back(m.V.row(l).transpose());
    source.push_back(chart.source_vertex[static_cast<size_t>(l)]);
  }
  std::vector<Eigen::Vector2d> UV;
  for (Eigen::Index r = 0; r < m.UV.rows(); ++r) UV.emplace_back(m.UV.row(r).transpose());
  std::map<std::pair<int, int>, std::pair<int, double>> v_cut;  // local (in, out) -> new vertex, t
  std::map<std::pair<int, int>, int> uv_cut;                    // uv rows (in, out) -> new uv row

  std::vector<std::array<int, 3>> F, FUV;
  std::vector<double> err;
  TrimClipCount c;
  for (Eigen::Index t = 0; t < m.F.rows(); ++t) {
    std::array<int, 3> f{}, fuv{};
    std::array<Eigen::Vector2d, 3> uv;
    int k_in = 0;
    for (int k = 0; k < 3; ++k) {
      f[static_cast<size_t>(k)] = m.F(t, k);
      fuv[static_cast<size_t>(k)] = m.FUV(t, k);
      k_in += in[static_cast<size_t>(f[static_cast<size_t>(k)])];
      Eigen::Vector2d p = source_uv.row(source[static_cast<size_t>(f[static_cast<size_t>(k)])]).transpose();
      if (k > 0 && d.periodic_u) p.x() = unwrap(p.x(), uv[0].x(), pu);
      if (k > 0 && d.periodic_v) p.y() = unwrap(p.y(), uv[0].y(), pv);
      uv[static_cast<size_t>(k)] = p;
    }
    const double e = chart.curve_error.size() == m.F.rows() ? chart.curve_error[t] : 0.0;
    if (k_in == 3) {
      F.push_back(f);
      FUV.push_back(fuv);
      err.push_back(e);
      continue;
    }
    if (k_in == 0) {
      ++c.dropped;
      continue;
    }
    ++c.clipped;
    // The part inside: the corners inside and the cut points between a corner and the next, in order.
    std::vector<std::pair<int, int>> poly;  // (vertex, uv row)
    for (size_t k = 0; k < 3; ++k) {
      const size_t k2 = (k + 1) % 3;
      const bool a_in = in[static_cast<size_t>(f[k])] != 0, b_in = in[static_cast<size_t>(f[k2])] != 0;
      if (a_in) poly.emplace_back(f[k], fuv[k]);
      if (a_in == b_in) continue;
      const size_t ki = a_in ? k : k2, ko = a_in ? k2 : k;  // the inside and outside corners
      auto [it, fresh] = v_cut.try_emplace({f[ki], f[ko]}, -1, 0.0);
      if (fresh) {
        double s = first_crossing(uv[ki], uv[ko], trim_uv);
        if (s < 0) {
          double lo = 0, hi = 1;  // inside at lo, outside at hi
          for (int b = 0; b < kBisections; ++b) {
            const double mid = 0.5 * (lo + hi);
            (classify(uv[ki] + mid * (uv[ko] - uv[ki])) ? lo : hi) = mid;
          }
          s = lo;
        }
        const int src_in = source[static_cast<size_t>(f[ki])], src_out = source[static_cast<size_t>(f[ko])];
        auto [sit, sfresh] = cuts.by_edge.try_emplace({src_in, src_out}, static_cast<int>(cuts.points.size()));
        const Eigen::Vector3d p = V[static_cast<size_t>(f[ki])] + s * (V[static_cast<size_t>(f[ko])] - V[static_cast<size_t>(f[ki])]);
        if (sfresh) cuts.points.push_back(p);
        it->second = {static_cast<int>(V.size()), s};
        V.push_back(p);
        source.push_back(static_cast<int>(cuts.first_row) + sit->second);
      }
      const auto [vi, s] = it->second;
      auto [uit, ufresh] = uv_cut.try_emplace({fuv[ki], fuv[ko]}, static_cast<int>(UV.size()));
      if (ufresh) UV.push_back(UV[static_cast<size_t>(fuv[ki])] + s * (UV[static_cast<size_t>(fuv[ko])] - UV[static_cast<size_t>(fuv[ki])]));
      poly.emplace_back(vi, uit->second);
    }
    const double whole = std::abs(signed_area(UV[static_cast<size_t>(fuv[0])], UV[static_cast<size_t>(fuv[1])],
                                              UV[static_cast<size_t>(fuv[2])]));
    for (size_t k = 1; k + 1 < poly.size(); ++k) {  // a fan: the part is convex (a triangle cut by a line)
      const double a = std::abs(signed_area(UV[static_cast<size_t>(poly[0].second)], UV[static_cast<size_t>(poly[k].second)],
                                            UV[static_cast<size_t>(poly[k + 1].second)]));
      if (!(a > 1e-12 * whole)) continue;  // a cut at a corner: nothing left of this part
      F.push_back({poly[0].first, poly[k].first, poly[k + 1].first});
      FUV.push_back({poly[0].second, poly[k].second, poly[k + 1].second});
      err.push_back(e);
    }
  }

  // Compact: vertices and uv rows of no kept triangle go.
  Chart out = chart;
  std::vector<int> vmap(V.size(), -1), uvmap(UV.size(), -1);
  int nv = 0, nuv = 0;
  for (size_t t = 0; t < F.size(); ++t)
    for (size_t k = 0; k < 3; ++k) {
      if (vmap[static_cast<size_t>(F[t][k])] < 0) vmap[static_cast<size_t>(F[t][k])] = nv++;
      if (uvmap[static_cast<size_t>(FUV[t][k])] < 0) uvmap[static_cast<size_t>(FUV[t][k])] = nuv++;
    }
  out.mesh = TriMesh{};
  out.mesh.V.resize(nv, 3);
  out.source_vertex.assign(static_cast<size_t>(nv), 0);
  for (size_t l = 0; l < V.size(); ++l)
    if (vmap[l] >= 0) {
      out.mesh.V.row(vmap[l]) = V[l].transpose();
      out.source_vertex[static_cast<size_t>(vmap[l])] = source[l];
    }
  out.mesh.UV.resize(nuv, 2);
  for (size_t r = 0; r < UV.size(); ++r)
    if (uvmap[r] >= 0) out.mesh.UV.row(uvmap[r]) = UV[r].transpose();
  out.mesh.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  out.mesh.FUV.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t t = 0; t < F.size(); ++t)
    for (size_t k = 0; k < 3; ++k) {
      out.mesh.F(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(k)) = vmap[static_cast<size_t>(F[t][k])];
      out.mesh.FUV(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(k)) = uvmap[static_cast<size_t>(FUV[t][k])];
    }
  if (chart.curve_error.size() == m.F.rows())
    out.curve_error = Eigen::Map<const Eigen::VectorXd>(err.data(), static_cast<Eigen::Index>(err.size()));
  if (count) *count = c;
  return out;
}

}  // namespace unfurl
