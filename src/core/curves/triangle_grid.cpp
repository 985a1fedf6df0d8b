#include "core/curves/triangle_grid.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace unfurl {

Eigen::Vector3i TriangleGrid::cell_of(const Eigen::Vector3d& x) const {
  Eigen::Vector3i c;
  for (int k = 0; k < 3; ++k) {
    const double s = std::floor((x(k) - lo(k)) / h);
    c(k) = static_cast<int>(std::clamp(s, 0.0, static_cast<double>(n(k) - 1)));
  }
  return c;
}

TriangleGrid triangle_grid(const TriMesh& mesh) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices();
  if (nf == 0) throw InvalidInput(error_message("mesh", "no faces to project onto"));
  if (!mesh.V.allFinite()) throw InvalidInput(error_message("mesh", "non-finite vertex coordinates"));
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv)
        throw InvalidInput(error_message("face " + std::to_string(f), "vertex index outside the mesh"));
  TriangleGrid g;
  g.mesh = &mesh;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      lo = lo.cwiseMin(mesh.V.row(mesh.F(f, k)).transpose());
      hi = hi.cwiseMax(mesh.V.row(mesh.F(f, k)).transpose());
    }
  const Eigen::Vector3d size = (hi - lo).cwiseMax(1e-12 * std::max(1.0, (hi - lo).maxCoeff()));
  // About one triangle per cell for a volume-filling mesh, and for a flat or thin one (a plane's box has
  // no volume: its triangles spread over the two largest extents).
  Eigen::Vector3d e = size;
  std::sort(e.data(), e.data() + 3);
  double h = std::max({std::cbrt(e(0) * e(1) * e(2) / nf), std::sqrt(e(1) * e(2) / nf), e(2) / nf});
  h = std::max({h, e(2) / 1024, 1e-300});
  g.lo = lo;
  g.h = h;
  for (int k = 0; k < 3; ++k) g.n(k) = std::max(1, static_cast<int>(std::ceil(size(k) / h)));
  const size_t cells = static_cast<size_t>(g.n.prod());
  g.start.assign(cells + 1, 0);
  const auto box = [&](int f, Eigen::Vector3i& a, Eigen::Vector3i& b) {
    Eigen::Vector3d l = mesh.V.row(mesh.F(f, 0)).transpose(), u = l;
    for (int k = 1; k < 3; ++k) {
      l = l.cwiseMin(mesh.V.row(mesh.F(f, k)).transpose());
      u = u.cwiseMax(mesh.V.row(mesh.F(f, k)).transpose());
    }
    a = g.cell_of(l);
    b = g.cell_of(u);
  };
  Eigen::Vector3i a, b;
  for (int pass = 0; pass < 2; ++pass) {
    std::vector<int> fill;
    if (pass == 1) {
      for (size_t c = 0; c < cells; ++c) g.start[c + 1] += g.start[c];
      g.faces.resize(static_cast<size_t>(g.start.back()));
      fill.assign(g.start.begin(), g.start.end() - 1);
    }
    for (int f = 0; f < nf; ++f) {
      box(f, a, b);
      for (int z = a.z(); z <= b.z(); ++z)
        for (int y = a.y(); y <= b.y(); ++y)
          for (int x = a.x(); x <= b.x(); ++x) {
            const size_t c = static_cast<size_t>(g.index({x, y, z}));
            if (pass == 0)
              ++g.start[c + 1];
            else
              g.faces[static_cast<size_t>(fill[c]++)] = f;
          }
    }
  }
  return g;
}

}  // namespace unfurl
