#include "core/mesh/orientation.h"

#include <utility>
#include <vector>

#include "core/error.h"
#include "core/mesh/topology.h"

namespace unfurl {

namespace {

// The faces to reverse, and the number of parts connected through manifold edges.
std::vector<int> reorient_plan(const TriMesh& mesh, const std::string& where, int& parts) {
  std::vector<int> out;
  parts = 0;
  const int nf = mesh.num_faces();
  if (nf == 0) return out;
  const EdgeTopology topo = edge_topology(mesh);
  // flip[f]: reverse face f. Breadth-first over manifold edges: a neighbour keeps its order when it
  // runs along the shared edge opposite to f (as oriented), else it is reversed.
  std::vector<int> flip(static_cast<size_t>(nf), -1);
  std::vector<int> queue;
  queue.reserve(static_cast<size_t>(nf));
  auto runs_forward = [&](int h) {  // the directed side of half-edge h: from F(f,k) to F(f,k+1)
    const int f = h / 3, k = h % 3;
    return mesh.F(f, k) < mesh.F(f, (k + 1) % 3);
  };
  for (int seed = 0; seed < nf; ++seed) {
    if (flip[static_cast<size_t>(seed)] >= 0) continue;
    queue.clear();
    queue.push_back(seed);
    flip[static_cast<size_t>(seed)] = 0;
    int reversed = 0;
    for (size_t q = 0; q < queue.size(); ++q) {
      const int f = queue[q];
      for (int k = 0; k < 3; ++k) {
        const int e = topo.FE(f, k);
        if (e < 0 || topo.valence(e) != 2) continue;
        const int h0 = topo.edge_halfedges[static_cast<size_t>(topo.edge_start[static_cast<size_t>(e)])];
        const int h1 = topo.edge_halfedges[static_cast<size_t>(topo.edge_start[static_cast<size_t>(e)]) + 1];
        const int mine = h0 / 3 == f && h0 % 3 == k ? h0 : h1, other = mine == h0 ? h1 : h0;
        const int g = other / 3;
        if (g == f) continue;
        // Same direction along the edge (as stored) means opposite orientations.
        const int want = flip[static_cast<size_t>(f)] ^ (runs_forward(mine) == runs_forward(other) ? 1 : 0);
        if (flip[static_cast<size_t>(g)] < 0) {
          flip[static_cast<size_t>(g)] = want;
          reversed += want;
          queue.push_back(g);
        } else if (flip[static_cast<size_t>(g)] != want) {
          throw InvalidInput(error_message(where, "not orientable (a Moebius-like part): faces " + std::to_string(f) +
                                                      " and " + std::to_string(g) +
                                                      " cannot agree around their part; cut it first"));
        }
      }
    }
    // Keep the orientation most faces of the part already have.
    const bool invert = 2 * reversed > static_cast<int>(queue.size());
    if (invert)
      for (int f : queue) flip[static_cast<size_t>(f)] ^= 1;
    ++parts;
  }
  for (int f = 0; f < nf; ++f)
    if (flip[static_cast<size_t>(f)]) out.push_back(f);
  return out;
}

}  // namespace

std::vector<int> faces_to_reorient(const TriMesh& mesh, const std::string& where) {
  int parts = 0;
  return reorient_plan(mesh, where, parts);
}

OrientationFix orient_consistently(TriMesh& mesh, const std::string& where) {
  OrientationFix fix;
  const std::vector<int> faces = reorient_plan(mesh, where, fix.components);
  fix.flipped = static_cast<int>(faces.size());
  const bool uv = mesh.FUV.rows() == mesh.num_faces();
  for (int f : faces) {
    std::swap(mesh.F(f, 1), mesh.F(f, 2));
    if (uv) std::swap(mesh.FUV(f, 1), mesh.FUV(f, 2));
  }
  return fix;
}

}  // namespace unfurl
