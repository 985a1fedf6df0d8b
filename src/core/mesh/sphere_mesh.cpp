#include "core/mesh/sphere_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

#include "core/mesh/mesh_from_lists.h"

namespace unfurl {

TriMesh icosphere_mesh(int levels, double R) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> V = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                    {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<Eigen::Vector3i> F = {{0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (auto& v : V) v.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    const auto m = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      V.push_back((V[static_cast<size_t>(a)] + V[static_cast<size_t>(b)]).normalized());
      return mid[key] = static_cast<int>(V.size()) - 1;
    };
    std::vector<Eigen::Vector3i> G;
    for (const auto& f : F) {
      const int a = m(f(0), f(1)), b = m(f(1), f(2)), c = m(f(2), f(0));
      G.push_back({f(0), a, c});
      G.push_back({f(1), b, a});
      G.push_back({f(2), c, b});
      G.push_back({a, b, c});
    }
    F = std::move(G);
  }
  for (auto& v : V) v *= R;
  return mesh_from_lists(V, F);
}

TriMesh uv_sphere_mesh(int rings, int sectors, double R) {
  const double pi = std::numbers::pi;
  const int nv = 2 + (rings - 1) * sectors;
  std::vector<Eigen::Vector3d> V(static_cast<size_t>(nv));
  V.front() = {0, 0, R};
  V.back() = {0, 0, -R};
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      const double th = pi * i / rings, ph = 2 * pi * j / sectors;
      V[static_cast<size_t>(1 + (i - 1) * sectors + j)] = {R * std::sin(th) * std::cos(ph),
                                                           R * std::sin(th) * std::sin(ph), R * std::cos(th)};
    }
  std::vector<Eigen::Vector3i> F;
  const auto id = [&](int i, int j) { return 1 + (i - 1) * sectors + (j % sectors); };
  for (int j = 0; j < sectors; ++j) F.push_back({0, id(1, j), id(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < sectors; ++j) {
      F.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      F.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  for (int j = 0; j < sectors; ++j) F.push_back({nv - 1, id(rings - 1, j + 1), id(rings - 1, j)});
  return mesh_from_lists(V, F);
}

}  // namespace unfurl
