#include "core/flatten/flatten_cut.h"

#include <algorithm>
#include <array>
#include <map>

#include "core/flatten/charts/assemble_flattening.h"
#include "core/mesh/topology.h"

namespace unfurl {

Flattening flatten_cut(const CutResult& cut, const std::string& method, const FlattenOptions& opts) {
  FlattenOptions inner = opts;
  inner.seams.match = false;  // the seams across the curves appear once the pieces are back on cut.refined
  Flattening split = flatten_mesh(cut.mesh, method, inner);
  std::vector<Chart> charts = std::move(split.charts);
  for (Chart& c : charts)
    for (int& v : c.source_vertex) v = cut.refined_vertex[static_cast<size_t>(v)];
  std::vector<std::string> notes = std::move(split.notes);
  notes.push_back("cut along the curves into " + std::to_string(cut.pieces.size()) + " piece(s), " +
                 std::to_string(cut.refined.num_vertices()) + " vertices with the curves' points" +
                 (cut.snapped ? ", " + std::to_string(cut.snapped) + " point(s) snapped to a vertex or edge" : ""));
  Flattening f = assemble_flattening(split.method, cut.refined.V, std::move(charts), split.uv_scale_is_physical,
                                     std::move(notes));
  return opts.seams.match ? match_seams(f, opts.seams) : f;
}

CutSeams cut_seams(const CutResult& cut, const Flattening& f) {
  // The flat point of each corner of f, keyed by (refined face, refined vertex): f's faces are the
  // charts' faces in chart order, each found among the refined faces by its vertices.
  std::map<std::pair<int, int>, Eigen::RowVector2d> corner;
  std::map<std::array<int, 3>, int> face_of;
  for (int r = 0; r < cut.refined.num_faces(); ++r) {
    std::array<int, 3> k = {cut.refined.F(r, 0), cut.refined.F(r, 1), cut.refined.F(r, 2)};
    std::sort(k.begin(), k.end());
    face_of[k] = r;
  }
  const TriMesh fm = assembled_mesh(f);
  for (int g = 0; g < fm.num_faces(); ++g) {
    std::array<int, 3> k = {fm.F(g, 0), fm.F(g, 1), fm.F(g, 2)};
    std::sort(k.begin(), k.end());
    const auto it = face_of.find(k);
    if (it == face_of.end()) continue;
    for (int c = 0; c < 3; ++c) corner[{it->second, fm.F(g, c)}] = fm.UV.row(fm.FUV(g, c));
  }
  const EdgeTopology topo = edge_topology(cut.refined);
  CutSeams out;
  int last0 = -1, last1 = -1;
  for (const SeamEdge& s : cut.seams) {
    if (s.v0 == last0 && s.v1 == last1) continue;
    last0 = s.v0;
    last1 = s.v1;
    ++out.edges;
    out.length_mm += (cut.refined.V.row(s.v0) - cut.refined.V.row(s.v1)).norm();
    const int e = topo.find_edge(s.v0, s.v1);  // a seam is an edge of the refined mesh
    std::vector<int> faces;
    for (int i = topo.edge_start[static_cast<size_t>(e)]; i < topo.edge_start[static_cast<size_t>(e) + 1]; ++i)
      faces.push_back(topo.edge_halfedges[static_cast<size_t>(i)] / 3);
    // Open when the two sides have different flat points at one end at least (a slit's end is shared).
    bool open = false;
    for (size_t i = 1; i < faces.size(); ++i)
      for (int v : {s.v0, s.v1}) {
        const auto a = corner.find({faces[0], v}), b = corner.find({faces[i], v});
        if (a == corner.end() || b == corner.end() || a->second != b->second) open = true;
      }
    out.open += open;
  }
  return out;
}

}  // namespace unfurl
