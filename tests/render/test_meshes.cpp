#include "test_meshes.h"

#include <cmath>
#include <numbers>

namespace unfurl::render::test {

namespace {

// Grid faces over (nx + 1) x (ny + 1) vertices indexed i + (nx + 1) j, with an offset.
void add_grid_faces(MatrixX3i& F, int& row, int nx, int ny, int offset) {
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int a = offset + i + (nx + 1) * j;
      const int b = a + 1;
      const int c = a + (nx + 1) + 1;
      const int d = a + (nx + 1);
      F.row(row++) << a, b, c;
      F.row(row++) << a, c, d;
    }
  }
}

}  // namespace

TriMesh make_plane(double width, double height, int nx, int ny, double x0, double y0) {
  TriMesh m;
  m.V.resize((nx + 1) * (ny + 1), 3);
  m.UV.resize((nx + 1) * (ny + 1), 2);
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + width * i / nx, y = y0 + height * j / ny;
      m.V.row(i + (nx + 1) * j) << x, y, 0.0;
      m.UV.row(i + (nx + 1) * j) << x, y;
    }
  }
  m.F.resize(2 * nx * ny, 3);
  int row = 0;
  add_grid_faces(m.F, row, nx, ny, 0);
  m.FUV = m.F;
  return m;
}

TriMesh make_two_pieces(double width, double height, int nx, int ny, double gap) {
  const TriMesh left = make_plane(width, height, nx, ny, 0.0, 0.0);
  const TriMesh right = make_plane(width, height, nx, ny, width, 0.0);
  const int nv = left.num_vertices();
  TriMesh m;
  m.V.resize(2 * nv, 3);
  m.V << left.V, right.V;
  m.UV.resize(2 * nv, 2);
  m.UV << left.UV, right.UV;
  m.UV.bottomRows(nv).col(0).array() += gap;
  m.F.resize(2 * left.num_faces(), 3);
  int row = 0;
  add_grid_faces(m.F, row, nx, ny, 0);
  add_grid_faces(m.F, row, nx, ny, nv);
  m.FUV = m.F;
  return m;
}

TriMesh make_uv_sphere(double radius, int n_lon, int n_lat) {
  const double pi = std::numbers::pi;
  TriMesh m;
  // 3D vertices: the two poles and (n_lat - 1) rings of n_lon.
  const int rings = n_lat - 1;
  m.V.resize(2 + rings * n_lon, 3);
  m.V.row(0) << 0.0, 0.0, -radius;
  m.V.row(1) << 0.0, 0.0, radius;
  auto ring_vertex = [&](int ring, int k) { return 2 + ring * n_lon + (k % n_lon); };
  for (int r = 0; r < rings; ++r) {
    const double lat = -pi / 2 + pi * (r + 1) / n_lat;
    for (int k = 0; k < n_lon; ++k) {
      const double lon = 2 * pi * k / n_lon;
      m.V.row(ring_vertex(r, k)) << radius * std::cos(lat) * std::cos(lon), radius * std::cos(lat) * std::sin(lon),
          radius * std::sin(lat);
    }
  }
  // UVs: a full (n_lon + 1) x (n_lat + 1) grid, so the seam at u = 0 / 1 and each pole corner are split.
  m.UV.resize((n_lon + 1) * (n_lat + 1), 2);
  auto uv_index = [&](int j, int k) { return k + (n_lon + 1) * j; };
  for (int j = 0; j <= n_lat; ++j) {
    for (int k = 0; k <= n_lon; ++k)
      m.UV.row(uv_index(j, k)) << static_cast<double>(k) / n_lon, static_cast<double>(j) / n_lat;
  }
  auto vertex_at = [&](int j, int k) { return j == 0 ? 0 : (j == n_lat ? 1 : ring_vertex(j - 1, k)); };
  std::vector<std::array<int, 6>> faces;  // v0 v1 v2 t0 t1 t2
  for (int j = 0; j < n_lat; ++j) {
    for (int k = 0; k < n_lon; ++k) {
      const int a = vertex_at(j, k), b = vertex_at(j, k + 1), c = vertex_at(j + 1, k + 1), d = vertex_at(j + 1, k);
      const int ta = uv_index(j, k), tb = uv_index(j, k + 1), tc = uv_index(j + 1, k + 1), td = uv_index(j + 1, k);
      if (j == 0) {
        faces.push_back({a, c, d, ta, tc, td});  // south pole fan (a == b)
      } else if (j == n_lat - 1) {
        faces.push_back({a, b, c, ta, tb, tc});  // north pole fan (c == d)
      } else {
        faces.push_back({a, b, c, ta, tb, tc});
        faces.push_back({a, c, d, ta, tc, td});
      }
    }
  }
  m.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  m.FUV.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f) {
    m.F.row(static_cast<Eigen::Index>(f)) << faces[f][0], faces[f][1], faces[f][2];
    m.FUV.row(static_cast<Eigen::Index>(f)) << faces[f][3], faces[f][4], faces[f][5];
  }
  return m;
}

std::vector<Segment3> uv_sphere_seam(double radius, int n_lat) {
  const double pi = std::numbers::pi;
  std::vector<Segment3> seam;
  for (int j = 0; j < n_lat; ++j) {
    const double a = -pi / 2 + pi * j / n_lat, b = -pi / 2 + pi * (j + 1) / n_lat;
    seam.push_back({Eigen::Vector3d(radius * std::cos(a), 0.0, radius * std::sin(a)),
                    Eigen::Vector3d(radius * std::cos(b), 0.0, radius * std::sin(b))});
  }
  return seam;
}

TriMesh make_cylinder_patch(double radius, double height, double angle, int n_around, int n_up, bool catmull) {
  TriMesh m = make_plane(1.0, 1.0, n_around, n_up);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const double s = m.V(v, 0), t = m.V(v, 1);
    const double theta = angle * s;
    m.V.row(v) << radius * std::cos(theta), radius * std::sin(theta), height * t;
    if (catmull) {
      m.UV.row(v) << s, t;
    } else {
      m.UV.row(v) << radius * theta, height * t;
    }
  }
  return m;
}

}  // namespace unfurl::render::test
