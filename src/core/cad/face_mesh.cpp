#include "core/cad/face_mesh.h"

#include <algorithm>
#include <numeric>
#include <vector>

#include "core/cad/clip_to_trim.h"
#include "core/mesh/disjoint_sets.h"
#include "core/flatten/charts/chart.h"

namespace unfurl {

TriMesh free_quad_mesh(const FaceGrid& fg) {
  const SampledGrid& g = fg.grid;
  const Eigen::VectorXi weld = grid_weld_map(g);
  const MatrixX3i F = free_quad_triangles(fg);
  std::vector<int> index(static_cast<size_t>(weld.maxCoeff() + 1), -1);
  std::vector<int> row_of;
  TriMesh m;
  m.F.resize(F.rows(), 3);
  for (Eigen::Index t = 0; t < F.rows(); ++t)
    for (int k = 0; k < 3; ++k) {
      int& id = index[static_cast<size_t>(weld[F(t, k)])];
      if (id < 0) {
        id = static_cast<int>(row_of.size());
        row_of.push_back(F(t, k));
      }
      m.F(t, k) = id;
    }
  m.V.resize(static_cast<Eigen::Index>(row_of.size()), 3);
  m.UV.resize(static_cast<Eigen::Index>(row_of.size()), 2);
  for (size_t r = 0; r < row_of.size(); ++r) {
    const int k = row_of[r];
    m.V.row(static_cast<Eigen::Index>(r)) = g.M.row(k);
    m.UV.row(static_cast<Eigen::Index>(r)) << g.u[k / g.nv], g.v[k % g.nv];
  }
  m.FUV = m.F;
  return m;
}

TriMesh face_mesh(const CadFace& face, const FaceGrid& fg) {
  TriMesh m = free_quad_mesh(fg);
  if (!fg.trimmed()) return m;
  // Clipped as a chart whose flat coordinates are (u,v): the cut points get their (u,v) by the same
  // interpolation as their 3D facet points.
  Chart c;
  c.mesh = m;
  c.source_vertex.resize(static_cast<size_t>(m.V.rows()));
  std::iota(c.source_vertex.begin(), c.source_vertex.end(), 0);
  TrimCuts cuts;
  cuts.first_row = m.V.rows();
  const Chart clipped = clip_chart_to_trim(c, m.UV, face.surface->domain(), face.inside, face.trim_uv, cuts);
  double step = 0;  // the mean edge length of the grid's triangles
  for (Eigen::Index t = 0; t < m.F.rows(); ++t)
    for (int j = 0; j < 3; ++j) step += (m.V.row(m.F(t, j)) - m.V.row(m.F(t, (j + 1) % 3))).norm();
  step /= static_cast<double>(std::max<Eigen::Index>(1, 3 * m.F.rows()));
  const TriMesh& k = clipped.mesh;
  TriMesh out;
  out.V = k.V;
  out.F = k.F;
  out.UV.resize(k.V.rows(), 2);
  for (Eigen::Index t = 0; t < k.F.rows(); ++t)
    for (int j = 0; j < 3; ++j) out.UV.row(k.F(t, j)) = k.UV.row(k.FUV(t, j));
  out.FUV = out.F;
  for (Eigen::Index l = 0; l < out.V.rows(); ++l) {
    if (clipped.source_vertex[static_cast<size_t>(l)] < cuts.first_row) continue;
    const Eigen::Vector3d facet = out.V.row(l).transpose();
    const Eigen::Vector3d on_surface = face.surface->position(out.UV(l, 0), out.UV(l, 1));
    // A chord's sagitta is far below a grid step; a (u,v) interpolated across a periodic seam is not.
    if ((on_surface - facet).norm() < 0.25 * step) out.V.row(l) = on_surface.transpose();
  }
  // A grid point on the trim is cut at its own place (s = 0), and two triangles may cut the trim at
  // one point from either side of a grid point on it: points within 1e-6 of a grid step are one.
  DisjointSets same(static_cast<int>(out.V.rows()));
  std::vector<Eigen::Index> by_x(static_cast<size_t>(out.V.rows()));
  std::iota(by_x.begin(), by_x.end(), Eigen::Index{0});
  std::sort(by_x.begin(), by_x.end(), [&](Eigen::Index a, Eigen::Index b) { return out.V(a, 0) < out.V(b, 0); });
  const double eps = 1e-6 * step;
  for (size_t a = 0; a < by_x.size(); ++a)
    for (size_t b = a + 1; b < by_x.size() && out.V(by_x[b], 0) - out.V(by_x[a], 0) <= eps; ++b)
      if ((out.V.row(by_x[a]) - out.V.row(by_x[b])).norm() <= eps)
        same.unite(static_cast<int>(by_x[a]), static_cast<int>(by_x[b]));
  std::vector<int> row(static_cast<size_t>(out.V.rows()), -1);
  TriMesh welded;
  std::vector<Eigen::Index> keep_v;
  std::vector<Eigen::Vector3i> keep_f;
  for (Eigen::Index t = 0; t < out.F.rows(); ++t) {
    Eigen::Vector3i f;
    for (int j = 0; j < 3; ++j) {
      const int r = same.find(out.F(t, j));
      if (row[static_cast<size_t>(r)] < 0) {
        row[static_cast<size_t>(r)] = static_cast<int>(keep_v.size());
        keep_v.push_back(r);
      }
      f[j] = row[static_cast<size_t>(r)];
    }
    if (f[0] != f[1] && f[1] != f[2] && f[0] != f[2]) keep_f.push_back(f);
  }
  welded.V.resize(static_cast<Eigen::Index>(keep_v.size()), 3);
  welded.UV.resize(static_cast<Eigen::Index>(keep_v.size()), 2);
  for (size_t r = 0; r < keep_v.size(); ++r) {
    welded.V.row(static_cast<Eigen::Index>(r)) = out.V.row(keep_v[r]);
    welded.UV.row(static_cast<Eigen::Index>(r)) = out.UV.row(keep_v[r]);
  }
  welded.F.resize(static_cast<Eigen::Index>(keep_f.size()), 3);
  for (size_t t = 0; t < keep_f.size(); ++t) welded.F.row(static_cast<Eigen::Index>(t)) = keep_f[t].transpose();
  welded.FUV = welded.F;
  return welded;
}

}  // namespace unfurl
