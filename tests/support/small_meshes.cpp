#include "support/small_meshes.h"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

#include "core/mesh/mesh_from_lists.h"

namespace unfurl::test {

namespace {

TriMesh from_lists(const std::vector<std::array<double, 3>>& V, const std::vector<std::array<int, 3>>& F) {
  TriMesh m;
  m.V.resize(static_cast<Eigen::Index>(V.size()), 3);
  for (std::size_t i = 0; i < V.size(); ++i) {
    for (int c = 0; c < 3; ++c) m.V(static_cast<Eigen::Index>(i), c) = V[i][c];
  }
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (std::size_t i = 0; i < F.size(); ++i) {
    for (int c = 0; c < 3; ++c) m.F(static_cast<Eigen::Index>(i), c) = F[i][c];
  }
  return m;
}

}  // namespace

TriMesh tetrahedron() {
  return from_lists({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
}

TriMesh unit_square() {
  TriMesh m = from_lists({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {{0, 1, 2}, {0, 2, 3}});
  m.UV = m.V.leftCols<2>();
  m.FUV = m.F;
  return m;
}

TriMesh grid_disc(int n) {
  std::vector<std::array<double, 3>> V;
  std::vector<std::array<int, 3>> F;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) V.push_back({static_cast<double>(i) / n, static_cast<double>(j) / n, 0.0});
  }
  auto id = [n](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  TriMesh m = from_lists(V, F);
  m.UV = m.V.leftCols<2>();
  m.FUV = m.F;
  return m;
}

TriMesh torus(int n, int m) {
  std::vector<std::array<double, 3>> V;
  std::vector<std::array<int, 3>> F;
  const double two_pi = 2 * std::numbers::pi;
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      const double u = two_pi * i / n, v = two_pi * j / m;
      V.push_back({(2 + 0.5 * std::cos(v)) * std::cos(u), (2 + 0.5 * std::cos(v)) * std::sin(u), 0.5 * std::sin(v)});
    }
  }
  auto id = [n, m](int i, int j) { return (j % m) * n + (i % n); };
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return from_lists(V, F);
}

TriMesh cube_with_seams() {
  // Each face: its 4 corners counter-clockwise from outside and their points in a cross-shaped net.
  struct Quad {
    std::array<std::array<int, 3>, 4> xyz;
    std::array<std::array<double, 2>, 4> uv;
  };
  const std::vector<Quad> quads = {
      {{{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {0, 0, 1}}}, {{{1, 1}, {2, 1}, {2, 2}, {1, 2}}}},  // front y=0
      {{{{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}, {{{1, 2}, {2, 2}, {2, 3}, {1, 3}}}},  // top z=1
      {{{{1, 1, 0}, {0, 1, 0}, {0, 1, 1}, {1, 1, 1}}}, {{{2, 4}, {1, 4}, {1, 3}, {2, 3}}}},  // back y=1
      {{{{0, 1, 0}, {1, 1, 0}, {1, 0, 0}, {0, 0, 0}}}, {{{1, 0}, {2, 0}, {2, 1}, {1, 1}}}},  // bottom z=0
      {{{{0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}}}, {{{0, 1}, {1, 1}, {1, 2}, {0, 2}}}},  // left x=0
      {{{{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {1, 0, 1}}}, {{{2, 1}, {3, 1}, {3, 2}, {2, 2}}}},  // right x=1
  };
  TriMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  std::vector<std::array<double, 2>> uvs;
  auto uv_id = [&uvs](const std::array<double, 2>& p) {
    for (std::size_t i = 0; i < uvs.size(); ++i) {
      if (uvs[i] == p) return static_cast<int>(i);
    }
    uvs.push_back(p);
    return static_cast<int>(uvs.size()) - 1;
  };
  m.F.resize(12, 3);
  m.FUV.resize(12, 3);
  int f = 0;
  for (const Quad& q : quads) {
    std::array<int, 4> v{}, t{};
    for (int k = 0; k < 4; ++k) {
      v[k] = q.xyz[k][0] + 2 * q.xyz[k][1] + 4 * q.xyz[k][2];
      t[k] = uv_id(q.uv[k]);
    }
    m.F.row(f) << v[0], v[1], v[2];
    m.FUV.row(f++) << t[0], t[1], t[2];
    m.F.row(f) << v[0], v[2], v[3];
    m.FUV.row(f++) << t[0], t[2], t[3];
  }
  m.UV.resize(static_cast<Eigen::Index>(uvs.size()), 2);
  for (std::size_t i = 0; i < uvs.size(); ++i) m.UV.row(static_cast<Eigen::Index>(i)) << uvs[i][0], uvs[i][1];
  return m;
}

TriMesh bowtie_edge() {
  return from_lists({{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}}, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}});
}

TriMesh pinched_fans() {
  std::vector<std::array<double, 3>> V = {{0, 0, 0}};
  const double deg = std::numbers::pi / 180;
  for (const double a : {-60.0, -20.0, 20.0, 60.0, 120.0, 160.0, 200.0, 240.0}) {
    V.push_back({std::cos(a * deg), std::sin(a * deg), 0});
  }
  return from_lists(V, {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 5, 6}, {0, 6, 7}, {0, 7, 8}});
}

TriMesh two_components() {
  const TriMesh a = tetrahedron();
  const TriMesh b = unit_square();
  TriMesh m;
  m.V.resize(a.V.rows() + b.V.rows(), 3);
  m.V << a.V, b.V.rowwise() + Eigen::RowVector3d(3, 0, 0);
  m.F.resize(a.F.rows() + b.F.rows(), 3);
  m.F << a.F, b.F.array() + static_cast<int>(a.V.rows());
  return m;
}

TriMesh moebius_strip() {
  const int n = 6;
  std::vector<std::array<double, 3>> V;
  const double two_pi = 2 * std::numbers::pi;
  for (int i = 0; i < n; ++i) {
    const double t = two_pi * i / n;
    for (const double w : {-1.0, 1.0}) {
      const double r = 2 + 0.5 * w * std::cos(t / 2);
      V.push_back({r * std::cos(t), r * std::sin(t), 0.5 * w * std::sin(t / 2)});
    }
  }
  // a_i = 2i, b_i = 2i+1; after a full turn a_n = b_0 and b_n = a_0 (the half twist).
  std::vector<std::array<int, 3>> F;
  for (int i = 0; i < n; ++i) {
    const int a0 = 2 * i, b0 = 2 * i + 1;
    const int a1 = i + 1 < n ? 2 * (i + 1) : 1, b1 = i + 1 < n ? 2 * (i + 1) + 1 : 0;
    F.push_back({a0, a1, b1});
    F.push_back({a0, b1, b0});
  }
  return from_lists(V, F);
}

TriMesh icosphere(int levels) {
  std::vector<Eigen::Vector3d> V = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Eigen::Vector3i> F = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                                    {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto middle = [&](int a, int b) {
      const auto k = std::minmax(a, b);
      auto it = mid.find(k);
      if (it != mid.end()) return it->second;
      V.push_back((V[static_cast<size_t>(a)] + V[static_cast<size_t>(b)]).normalized());
      return mid[k] = static_cast<int>(V.size()) - 1;
    };
    std::vector<Eigen::Vector3i> G;
    for (const Eigen::Vector3i& t : F) {
      const int ab = middle(t(0), t(1)), bc = middle(t(1), t(2)), ca = middle(t(2), t(0));
      G.insert(G.end(), {{t(0), ab, ca}, {ab, t(1), bc}, {ca, bc, t(2)}, {ab, bc, ca}});
    }
    F = G;
  }
  return mesh_from_lists(V, F);
}

TriMesh cone_disc(double half_angle, int rings, int segments) {
  TriMesh m;
  m.V.resize(1 + rings * segments, 3);
  m.V.row(0).setZero();
  for (int r = 1; r <= rings; ++r) {
    const double s = static_cast<double>(r) / rings;
    for (int k = 0; k < segments; ++k) {
      const double a = 2 * std::numbers::pi * k / segments;
      m.V.row(1 + (r - 1) * segments + k) << s * std::sin(half_angle) * std::cos(a),
          s * std::sin(half_angle) * std::sin(a), s * std::cos(half_angle);
    }
  }
  std::vector<Eigen::RowVector3i> F;
  auto id = [&](int r, int k) { return r == 0 ? 0 : 1 + (r - 1) * segments + (k % segments); };
  for (int k = 0; k < segments; ++k) F.emplace_back(0, id(1, k), id(1, k + 1));
  for (int r = 1; r < rings; ++r) {
    for (int k = 0; k < segments; ++k) {
      F.emplace_back(id(r, k), id(r + 1, k), id(r + 1, k + 1));
      F.emplace_back(id(r, k), id(r + 1, k + 1), id(r, k + 1));
    }
  }
  m.F.resize(static_cast<Eigen::Index>(F.size()), 3);
  for (size_t f = 0; f < F.size(); ++f) m.F.row(static_cast<Eigen::Index>(f)) = F[f];
  return m;
}

}  // namespace unfurl::test
