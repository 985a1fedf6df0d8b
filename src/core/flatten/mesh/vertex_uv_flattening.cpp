#include "core/flatten/mesh/vertex_uv_flattening.h"

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/layout_charts.h"

namespace unfurl {

std::uint64_t mesh_identity(const TriMesh& mesh) {
  return IdentityHash().add(std::string("mesh")).add_matrix(mesh.V).add_matrix(mesh.F).value();
}

Flattening vertex_uv_flattening(const std::string& method, const TriMesh& mesh, const MatrixX2d& uv,
                                const Eigen::VectorXi& piece, int num_pieces, std::uint64_t options_id, int iterations,
                                bool converged, std::vector<std::string> notes) {
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (piece.size() != nf || uv.rows() != nv)
    throw InvalidInput(error_message(method, "needs one piece per face and one UV per vertex"));
  std::vector<std::vector<int>> faces(static_cast<size_t>(std::max(num_pieces, 0)));
  for (int f = 0; f < nf; ++f) {
    if (piece[f] < 0 || piece[f] >= num_pieces)
      throw InvalidInput(error_message(method, "piece id outside the pieces"));
    faces[static_cast<size_t>(piece[f])].push_back(f);
  }
  const std::uint64_t mesh_id = mesh_identity(mesh);
  std::vector<int> local(static_cast<size_t>(nv), -1);
  std::vector<Chart> charts(faces.size());
  for (size_t k = 0; k < faces.size(); ++k) {
    Chart& c = charts[k];
    for (int f : faces[k])
      for (int j = 0; j < 3; ++j) local[static_cast<size_t>(mesh.F(f, j))] = 0;
    for (int v = 0; v < nv; ++v)
      if (local[static_cast<size_t>(v)] == 0) {
        local[static_cast<size_t>(v)] = static_cast<int>(c.source_vertex.size());
        c.source_vertex.push_back(v);
      }
    const Eigen::Index n = static_cast<Eigen::Index>(c.source_vertex.size());
    c.mesh.V.resize(n, 3);
    c.mesh.UV.resize(n, 2);
    for (Eigen::Index l = 0; l < n; ++l) {
      c.mesh.V.row(l) = mesh.V.row(c.source_vertex[static_cast<size_t>(l)]);
      c.mesh.UV.row(l) = uv.row(c.source_vertex[static_cast<size_t>(l)]);
    }
    c.mesh.F.resize(static_cast<Eigen::Index>(faces[k].size()), 3);
    for (size_t i = 0; i < faces[k].size(); ++i)
      for (int j = 0; j < 3; ++j)
        c.mesh.F(static_cast<Eigen::Index>(i), j) = local[static_cast<size_t>(mesh.F(faces[k][i], j))];
    c.mesh.FUV = c.mesh.F;
    for (int v : c.source_vertex) local[static_cast<size_t>(v)] = -1;
    c.figures.method = method;
    c.figures.iterations = iterations;
    c.figures.converged = converged;
    c.faces_id = IdentityHash().add(mesh_id).add(faces[k]).value();
    c.id = IdentityHash().add(c.faces_id).add(method).add(options_id).value();
  }
  layout_charts(charts);
  return assemble_flattening(method, mesh.V, std::move(charts), true, std::move(notes));
}

}  // namespace unfurl
