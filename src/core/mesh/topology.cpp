#include "core/mesh/topology.h"

#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>

#include "core/error.h"
#include "core/mesh/disjoint_sets.h"
#include "core/mesh/validate.h"

namespace unfurl {

int EdgeTopology::find_edge(int a, int b) const {
  if (a > b) std::swap(a, b);
  int lo = 0, hi = num_edges();
  while (lo < hi) {
    const int mid = (lo + hi) / 2;
    if (std::make_pair(E(mid, 0), E(mid, 1)) < std::make_pair(a, b))
      lo = mid + 1;
    else
      hi = mid;
  }
  return lo < num_edges() && E(lo, 0) == a && E(lo, 1) == b ? lo : -1;
}

namespace {


/// Relabels roots to 0..count-1 in order of first appearance.
ComponentsResult label_components(const std::vector<int>& root_of_face, int num_labels_hint) {
  ComponentsResult r;
  const int nf = static_cast<int>(root_of_face.size());
  r.face_component.resize(nf);
  std::vector<int> label(static_cast<std::size_t>(num_labels_hint), -1);
  for (int f = 0; f < nf; ++f) {
    int& l = label[root_of_face[f]];
    if (l < 0) {
      l = r.count++;
    }
    r.face_component[f] = l;
  }
  return r;
}

}  // namespace

EdgeTopology edge_topology(const TriMesh& mesh) {
  require_valid_face_indices(mesh, "edge_topology");
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  if (static_cast<long long>(nf) * 3 > static_cast<long long>(INT32_MAX)) {
    throw InvalidInput(error_message("edge_topology", "too many faces (" + std::to_string(nf) + ")"));
  }
  const auto& F = mesh.F;

  EdgeTopology t;
  t.FE.resize(nf, 3);  // every entry is written below: -1 here for repeated-index sides, edge ids later

  // Counting sort of the face sides by their smaller endpoint.
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
  for (int f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      const int a = F(f, k), b = F(f, (k + 1) % 3);
      if (a != b) {
        ++start[static_cast<std::size_t>(std::min(a, b)) + 1];
      } else {
        t.FE(f, k) = -1;
      }
    }
  }
  for (int v = 0; v < nv; ++v) {
    start[v + 1] += start[v];
  }
  const int num_sides = start[nv];
  // Key: larger endpoint in the high 32 bits, half-edge id in the low 32 bits. Left uninitialised:
  // every slot is written by the scatter below.
  std::unique_ptr<std::uint64_t[]> keys(new std::uint64_t[static_cast<std::size_t>(num_sides)]);
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        const int a = F(f, k), b = F(f, (k + 1) % 3);
        if (a == b) {
          continue;
        }
        const int lo = std::min(a, b), hi = std::max(a, b);
        keys[fill[lo]++] = (static_cast<std::uint64_t>(hi) << 32) | static_cast<std::uint32_t>(3 * f + k);
      }
    }
  }

  // Sort each bucket by (larger endpoint, half-edge) and count the distinct edges.
  int ne = 0;
  for (int lo = 0; lo < nv; ++lo) {
    const int s = start[lo], e = start[lo + 1];
    if (s == e) {
      continue;
    }
    if (e - s <= 16) {  // typical vertex: a handful of sides, insertion sort beats std::sort's setup
      for (int i = s + 1; i < e; ++i) {
        const std::uint64_t key = keys[i];
        int j = i;
        for (; j > s && keys[j - 1] > key; --j) {
          keys[j] = keys[j - 1];
        }
        keys[j] = key;
      }
    } else {
      std::sort(keys.get() + s, keys.get() + e);
    }
    ++ne;
    for (int i = s + 1; i < e; ++i) {
      ne += (keys[i] >> 32) != (keys[i - 1] >> 32);
    }
  }

  t.E.resize(ne, 2);
  t.edge_start.resize(static_cast<std::size_t>(ne) + 1);
  t.edge_halfedges.resize(static_cast<std::size_t>(num_sides));
  int edge = -1;
  for (int lo = 0; lo < nv; ++lo) {
    const int s = start[lo], e = start[lo + 1];
    for (int i = s; i < e; ++i) {
      const int hi = static_cast<int>(keys[i] >> 32);
      const int h = static_cast<int>(keys[i] & 0xffffffffu);
      if (i == s || hi != static_cast<int>(keys[i - 1] >> 32)) {
        ++edge;
        t.edge_start[edge] = i;
        t.E(edge, 0) = lo;
        t.E(edge, 1) = hi;
      }
      t.edge_halfedges[i] = h;
      t.FE(h / 3, h % 3) = edge;
    }
  }
  t.edge_start[ne] = num_sides;
  return t;
}

std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh) { return boundary_loops(mesh, edge_topology(mesh)); }

std::vector<std::vector<int>> boundary_loops(const TriMesh& mesh, const EdgeTopology& topo) {
  require_valid_face_indices(mesh, "boundary_loops");
  if (topo.FE.rows() != mesh.num_faces()) {
    throw InvalidInput(error_message("boundary_loops", "edge topology does not match the mesh"));
  }
  const int nv = mesh.num_vertices();
  const int ne = topo.num_edges();
  const auto& F = mesh.F;

  // Boundary edges incident to each vertex (CSR).
  std::vector<int> vstart(static_cast<std::size_t>(nv) + 1, 0);
  int num_boundary = 0;
  for (int e = 0; e < ne; ++e) {
    if (topo.valence(e) != 1) {
      continue;
    }
    ++num_boundary;
    ++vstart[topo.E(e, 0) + 1];
    ++vstart[topo.E(e, 1) + 1];
  }
  std::vector<std::vector<int>> loops;
  if (num_boundary == 0) {
    return loops;
  }
  for (int v = 0; v < nv; ++v) {
    vstart[v + 1] += vstart[v];
  }
  std::vector<int> vedges(static_cast<std::size_t>(vstart[nv]));
  {
    std::vector<int> fill(vstart.begin(), vstart.end() - 1);
    for (int e = 0; e < ne; ++e) {
      if (topo.valence(e) != 1) {
        continue;
      }
      vedges[fill[topo.E(e, 0)]++] = e;
      vedges[fill[topo.E(e, 1)]++] = e;
    }
  }
  auto tail_of = [&](int e) {  // vertex the edge's single half-edge leaves from
    const int h = topo.edge_halfedges[topo.edge_start[e]];
    return F(h / 3, h % 3);
  };

  std::vector<char> used(static_cast<std::size_t>(ne), 0);
  std::vector<int> pos(static_cast<std::size_t>(nv), -1);  // position of a vertex on the current stack
  std::vector<int> chain;
  for (int e0 = 0; e0 < ne; ++e0) {
    if (topo.valence(e0) != 1 || used[e0]) {
      continue;
    }
    used[e0] = 1;
    const int first = tail_of(e0);
    int cur = first == topo.E(e0, 0) ? topo.E(e0, 1) : topo.E(e0, 0);
    // Next unused boundary edge at v, preferring one whose half-edge leaves v (forward) or enters it.
    auto next_edge = [&](int v, bool forward) {
      int next = -1;
      for (int i = vstart[v]; i < vstart[v + 1]; ++i) {
        const int e = vedges[i];
        if (used[e]) {
          continue;
        }
        if ((tail_of(e) == v) == forward) {
          return e;
        }
        if (next < 0) {
          next = e;
        }
      }
      return next;
    };
    auto other_end = [&](int e, int v) { return topo.E(e, 0) == v ? topo.E(e, 1) : topo.E(e, 0); };
    chain.assign(1, first);
    bool closed = true;
    while (cur != first) {
      chain.push_back(cur);
      const int next = next_edge(cur, true);
      if (next < 0) {
        closed = false;  // open chain (non-manifold boundary)
        break;
      }
      used[next] = 1;
      cur = other_end(next, cur);
    }
    if (!closed) {  // extend the open chain backwards from its start
      std::vector<int> before;
      for (int v = first;;) {
        const int prev = next_edge(v, false);
        if (prev < 0) {
          break;
        }
        used[prev] = 1;
        v = other_end(prev, v);
        before.push_back(v);
      }
      chain.insert(chain.begin(), before.rbegin(), before.rend());
    }
    // Split the closed walk into simple loops at repeated vertices.
    std::vector<int> stack;
    for (const int v : chain) {
      if (pos[v] >= 0) {
        std::vector<int> loop(stack.begin() + pos[v], stack.end());
        for (std::size_t i = static_cast<std::size_t>(pos[v]) + 1; i < stack.size(); ++i) {
          pos[stack[i]] = -1;
        }
        stack.resize(static_cast<std::size_t>(pos[v]) + 1);
        loops.push_back(std::move(loop));
      } else {
        pos[v] = static_cast<int>(stack.size());
        stack.push_back(v);
      }
    }
    for (const int v : stack) {
      pos[v] = -1;
    }
    if (!stack.empty()) {
      loops.push_back(std::move(stack));
    }
  }
  return loops;
}

ComponentsResult connected_components(const TriMesh& mesh, const ComponentsOptions& opts) {
  if (opts.connectivity == FaceConnectivity::shared_edge) {
    return connected_components(mesh, edge_topology(mesh), opts);
  }
  return connected_components(mesh, EdgeTopology{}, opts);
}

ComponentsResult connected_components(const TriMesh& mesh, const EdgeTopology& topo, const ComponentsOptions& opts) {
  require_valid_face_indices(mesh, "connected_components");
  const int nf = mesh.num_faces();
  const auto& F = mesh.F;
  std::vector<int> root(static_cast<std::size_t>(nf));
  if (opts.connectivity == FaceConnectivity::shared_vertex) {
    const int nv = mesh.num_vertices();
    DisjointSets sets(nv);
    for (int f = 0; f < nf; ++f) {
      sets.unite(F(f, 0), F(f, 1));
      sets.unite(F(f, 0), F(f, 2));
    }
    for (int f = 0; f < nf; ++f) {
      root[f] = sets.find(F(f, 0));
    }
    return label_components(root, nv);
  }
  if (topo.FE.rows() != nf) {
    throw InvalidInput(error_message("connected_components", "edge topology does not match the mesh"));
  }
  DisjointSets sets(nf);
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int f0 = topo.edge_halfedges[topo.edge_start[e]] / 3;
    for (int i = topo.edge_start[e] + 1; i < topo.edge_start[e + 1]; ++i) {
      sets.unite(f0, topo.edge_halfedges[i] / 3);
    }
  }
  for (int f = 0; f < nf; ++f) {
    root[f] = sets.find(f);
  }
  return label_components(root, nf);
}

int euler_characteristic(const TriMesh& mesh) {
  const EdgeTopology topo = edge_topology(mesh);
  return mesh.num_vertices() - topo.num_edges() + mesh.num_faces();
}

std::vector<int> seam_edge_ids(const TriMesh& mesh, const EdgeTopology& topo) {
  require_valid_indices(mesh, "seam_edges");
  if (topo.FE.rows() != mesh.num_faces()) {
    throw InvalidInput(error_message("seam_edges", "edge topology does not match the mesh"));
  }
  const bool uv = mesh.has_uv();
  const auto& F = mesh.F;
  const auto& FUV = mesh.FUV;
  std::vector<int> ids;
  for (int e = 0; e < topo.num_edges(); ++e) {
    const int s = topo.edge_start[e], end = topo.edge_start[e + 1];
    if (end - s == 1) {
      ids.push_back(e);
      continue;
    }
    if (!uv) {
      continue;
    }
    // UV indices at (E(e,0), E(e,1)) as seen from half-edge h.
    auto uv_pair = [&](int h) {
      const int f = h / 3, k = h % 3, k1 = (k + 1) % 3;
      return F(f, k) == topo.E(e, 0) ? std::pair{FUV(f, k), FUV(f, k1)} : std::pair{FUV(f, k1), FUV(f, k)};
    };
    const auto ref = uv_pair(topo.edge_halfedges[s]);
    for (int i = s + 1; i < end; ++i) {
      if (uv_pair(topo.edge_halfedges[i]) != ref) {
        ids.push_back(e);
        break;
      }
    }
  }
  return ids;
}

MatrixX2i seam_edges(const TriMesh& mesh) {
  const EdgeTopology topo = edge_topology(mesh);
  const std::vector<int> ids = seam_edge_ids(mesh, topo);
  MatrixX2i S(static_cast<Eigen::Index>(ids.size()), 2);
  for (std::size_t i = 0; i < ids.size(); ++i) {
    S.row(static_cast<Eigen::Index>(i)) = topo.E.row(ids[i]);
  }
  return S;
}

}  // namespace unfurl
