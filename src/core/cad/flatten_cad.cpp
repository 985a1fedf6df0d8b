#include "core/cad/flatten_cad.h"

#include <algorithm>
#include <functional>
#include <iterator>
#include <string>

#include "core/cad/clip_to_trim.h"
#include "core/cad/face_grid.h"
#include "core/cad/face_mesh.h"
#include "core/cad/join_faces.h"
#include "core/cad/locate_on_charts.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/layout_charts.h"

namespace unfurl {
namespace {

/// The (u,v) of each welded grid row (grid_weld_map): the source rows of a grid method's result.
MatrixX2d welded_grid_uv(const SampledGrid& g) {
  const Eigen::VectorXi weld = grid_weld_map(g);
  MatrixX2d uv(weld.maxCoeff() + 1, 2);
  for (Eigen::Index k = weld.size() - 1; k >= 0; --k) uv.row(weld[k]) << g.u[k / g.nv], g.v[k % g.nv];
  return uv;
}

/// The charts of a trimmed face's flattening clipped to its trim (clip_to_trim.h), the cut points
/// appended to its source vertices.
void clip_to_face_trim(Flattening& f, const MatrixX2d& source_uv, const CadFace& face) {
  if (source_uv.rows() != f.source_V.rows())
    throw InvalidInput(error_message(face.surface->name(), "the flattening's vertices are not the face's samples"));
  TrimCuts cuts;
  cuts.first_row = f.source_V.rows();
  std::vector<Chart> kept;
  for (const Chart& c : f.charts) {
    Chart clipped = clip_chart_to_trim(c, source_uv, face.surface->domain(), face.inside, face.trim_uv, cuts);
    if (clipped.mesh.F.rows() > 0) kept.push_back(std::move(clipped));  // a piece wholly outside the trim goes
  }
  f.charts = std::move(kept);
  f.source_V.conservativeResize(cuts.first_row + static_cast<Eigen::Index>(cuts.points.size()), 3);
  for (size_t k = 0; k < cuts.points.size(); ++k)
    f.source_V.row(cuts.first_row + static_cast<Eigen::Index>(k)) = cuts.points[k].transpose();
}

Flattening flatten_face(const CadFace& face, const FaceGrid& fg, const MethodInfo& info, const FlattenOptions& opts) {
  if (!fg.trimmed()) return flatten_grid(fg.grid, info.name, opts);
  Flattening f;
  if (info.pieces) {
    // The pieces grow over the whole (u,v) box, the surface beyond the trim included, and are then
    // clipped: grown over the quads inside the trim only, the rectangles of the grid methods cannot
    // cover a disc-like face as one piece (a disc of 65x65 quads took 61).
    f = flatten_grid(fg.grid, info.name, opts);
    clip_to_face_trim(f, welded_grid_uv(fg.grid), face);
  } else {
    const TriMesh m = free_quad_mesh(fg);
    f = flatten_mesh(m, info.name, opts);
    clip_to_face_trim(f, m.UV, face);
  }
  return f;
}

/// The model face of each triangle of `c` (a join's chart): the one face all three of its source
/// vertices lie on (`vertex_faces`, source rows of the join's mesh).
Eigen::VectorXi chart_triangle_faces(const Chart& c, const std::vector<std::vector<int>>& vertex_faces) {
  Eigen::VectorXi out(c.mesh.F.rows());
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    std::vector<int> common = vertex_faces[static_cast<size_t>(c.source_vertex[static_cast<size_t>(c.mesh.F(t, 0))])];
    for (int k = 1; k < 3; ++k) {
      const std::vector<int>& on = vertex_faces[static_cast<size_t>(c.source_vertex[static_cast<size_t>(c.mesh.F(t, k))])];
      std::vector<int> both;
      std::set_intersection(common.begin(), common.end(), on.begin(), on.end(), std::back_inserter(both));
      common = std::move(both);
    }
    out[t] = common.empty() ? -1 : common.front();
  }
  return out;
}

/// `c` with only the triangles of face `face` (`tri_face`: the face of each triangle).
Chart face_part(const Chart& c, const Eigen::VectorXi& tri_face, int face) {
  Chart p = c;
  Eigen::Index n = 0;
  const bool err = c.curve_error.size() == c.mesh.F.rows();
  for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
    if (tri_face[t] != face) continue;
    p.mesh.F.row(n) = c.mesh.F.row(t);
    if (c.mesh.FUV.rows() == c.mesh.F.rows()) p.mesh.FUV.row(n) = c.mesh.FUV.row(t);
    if (err) p.curve_error[n] = c.curve_error[t];
    ++n;
  }
  p.mesh.F.conservativeResize(n, 3);
  if (c.mesh.FUV.rows() == c.mesh.F.rows()) p.mesh.FUV.conservativeResize(n, 3);
  if (err) p.curve_error.conservativeResize(n);
  return p;
}

}  // namespace

CadFlattening flatten_cad(const CadModel& model, const std::string& method, const FlattenOptions& opts,
                          const CadFlattenOptions& cad) {
  const MethodInfo& info = find_method(method);
  auto check_index = [&](int k) {
    if (k < 0 || k >= static_cast<int>(model.faces.size()))
      throw InvalidInput(error_message(model.path, "face " + std::to_string(k) + " is not in the model (it has " +
                                                       std::to_string(model.faces.size()) + " face(s), 0 to " +
                                                       std::to_string(model.faces.size() - 1) + ")"));
  };
  std::vector<int> group_of(model.faces.size(), -1);
  for (size_t g = 0; g < cad.join.size(); ++g)
    for (int k : cad.join[g]) {
      check_index(k);
      if (group_of[static_cast<size_t>(k)] >= 0 && group_of[static_cast<size_t>(k)] != static_cast<int>(g))
        throw InvalidInput(error_message(model.path, "face " + std::to_string(k) + " is in two joins (" +
                                                         join_name(cad.join[static_cast<size_t>(group_of[static_cast<size_t>(k)])]) +
                                                         " and " + join_name(cad.join[g]) + ")"));
      group_of[static_cast<size_t>(k)] = static_cast<int>(g);
    }
  std::vector<int> faces = cad.faces;
  if (faces.empty())
    for (const CadFace& f : model.faces) faces.push_back(f.index);
  for (int k : faces) check_index(k);
  for (const std::vector<int>& g : cad.join)
    for (int k : g)
      if (std::find(faces.begin(), faces.end(), k) == faces.end()) faces.push_back(k);
  for (int k : faces)
    if (group_of[static_cast<size_t>(k)] < 0 && !info.on_grid)
      throw InvalidInput(error_message(model.path, method + " does not work on sampled surfaces"));
  if (!cad.join.empty() && !info.on_mesh)
    throw InvalidInput(error_message(model.path + ": " + join_name(cad.join.front()),
                                     method + " " + info.mesh_refusal + " (joined faces are one mesh)"));
  CadFlattening out;
  std::vector<Chart> charts;
  std::vector<Eigen::VectorXi> chart_face;  // the model face of each triangle of each chart
  std::vector<MatrixX3d> sources;
  Eigen::Index base = 0;
  std::vector<std::string> notes;
  bool physical = true;  // flat coordinates in mm on every face
  auto add_charts = [&](Flattening& f, const std::string& name, const std::function<Eigen::VectorXi(const Chart&)>& tri_face) {
    physical = physical && f.uv_scale_is_physical;
    for (const std::string& n : f.notes) notes.push_back(name + ": " + n);
    const size_t count = f.charts.size();
    for (size_t c = 0; c < count; ++c) {
      Chart& chart = f.charts[c];
      chart_face.push_back(tri_face(chart));
      for (int& s : chart.source_vertex) s += static_cast<int>(base);
      chart.figures.name = count > 1 ? name + "." + std::to_string(c) : name;
      charts.push_back(std::move(chart));
    }
    base += f.source_V.rows();
    sources.push_back(std::move(f.source_V));
  };
  std::vector<bool> done(model.faces.size(), false);
  for (int k : faces) {
    if (done[static_cast<size_t>(k)]) continue;
    const int g = group_of[static_cast<size_t>(k)];
    if (g >= 0) {
      const std::vector<int>& group = cad.join[static_cast<size_t>(g)];
      const std::string name = join_name(group);
      const std::string where = model.path + ": " + name;
      const JoinedFaces j = join_faces(model, group, {.grid = cad.grid});
      Flattening f;
      try {
        f = flatten_mesh(j.mesh, info.name, opts);
      } catch (const InvalidInput& e) {
        throw InvalidInput(error_message(where + " joined", e.what()));
      } catch (const SolverError& e) {
        throw SolverError(error_message(where + " joined", e.what()));
      }
      if (f.source_V.rows() != j.mesh.V.rows())
        throw InvalidInput(error_message(where, "the flattening's vertices are not the joined mesh's"));
      std::vector<std::vector<int>> vertex_faces(static_cast<size_t>(j.mesh.V.rows()));
      for (Eigen::Index t = 0; t < j.mesh.F.rows(); ++t)
        for (int c = 0; c < 3; ++c) {
          std::vector<int>& on = vertex_faces[static_cast<size_t>(j.mesh.F(t, c))];
          if (std::find(on.begin(), on.end(), j.triangle_face[t]) == on.end()) on.push_back(j.triangle_face[t]);
        }
      for (std::vector<int>& on : vertex_faces) std::sort(on.begin(), on.end());
      if (!j.disc())
        f.notes.push_back("the joined faces are no disc (" + std::to_string(j.boundary_loops) +
                          " boundary loop(s), Euler characteristic " + std::to_string(j.euler_characteristic) +
                          "): the method's automatic pieces cut it");
      CadJoin cj;
      cj.faces = group;
      cj.joined_edges = j.joined_edges;
      cj.open_edges = j.open_edges;
      cj.first_chart = static_cast<int>(charts.size());
      cj.num_charts = static_cast<int>(f.charts.size());
      cj.vertices = j.mesh.num_vertices();
      cj.triangles = j.mesh.num_faces();
      cj.boundary_loops = j.boundary_loops;
      cj.euler_characteristic = j.euler_characteristic;
      cj.disc = j.disc();
      for (size_t m = 0; m < group.size(); ++m) {
        CadFaceResult r;
        r.face = group[m];
        r.kind = model.faces[static_cast<size_t>(group[m])].kind;
        r.first_chart = cj.first_chart;
        r.num_charts = cj.num_charts;
        r.join = static_cast<int>(out.joins.size());
        r.outside_quads = j.outside_quads[m];
        r.crossed_quads = j.crossed_quads[m];
        out.faces.push_back(r);
        done[static_cast<size_t>(group[m])] = true;
      }
      out.joins.push_back(std::move(cj));
      add_charts(f, name, [&](const Chart& c) { return chart_triangle_faces(c, vertex_faces); });
      continue;
    }
    const CadFace& face = model.faces[static_cast<size_t>(k)];
    const std::string where = model.path + ": face " + std::to_string(k) + " (" + face.kind + ")";
    Flattening f;
    FaceGrid fg;
    try {
      fg = sample_face(face, cad.grid.first, cad.grid.second);
      f = flatten_face(face, fg, info, opts);
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message(where, e.what()));
    } catch (const SolverError& e) {
      throw SolverError(error_message(where, e.what()));
    }
    CadFaceResult r;
    r.face = k;
    r.kind = face.kind;
    r.first_chart = static_cast<int>(charts.size());
    r.num_charts = static_cast<int>(f.charts.size());
    r.outside_quads = fg.outside_quads;
    r.crossed_quads = fg.crossed_quads;
    out.faces.push_back(r);
    done[static_cast<size_t>(k)] = true;
    add_charts(f, "face " + std::to_string(k),
               [k](const Chart& c) { return Eigen::VectorXi::Constant(c.mesh.F.rows(), k).eval(); });
  }
  layout_charts(charts);
  MatrixX3d V(base, 3);
  Eigen::Index row = 0;
  for (const MatrixX3d& s : sources) {
    V.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  out.result = assemble_flattening(method, V, std::move(charts), physical, std::move(notes));
  // A face's part of its charts: all of them for a face alone, its own triangles in a join's.
  auto face_charts = [&](const CadFaceResult& r, std::vector<Chart>& storage) {
    storage.clear();
    for (int c = r.first_chart; c < r.first_chart + r.num_charts; ++c)
      storage.push_back(face_part(out.result.charts[static_cast<size_t>(c)], chart_face[static_cast<size_t>(c)], r.face));
    std::vector<const Chart*> cs;
    for (const Chart& c : storage) cs.push_back(&c);
    return cs;
  };
  std::vector<Chart> storage;
  for (CadFaceResult& r : out.faces) {
    const std::vector<const Chart*> cs = face_charts(r, storage);
    for (const CadBoundaryEdge& b : model.faces[static_cast<size_t>(r.face)].boundary) {
      const LocatedPolyline l = locate_on_charts(cs, b.points);
      r.flat_outline.push_back(l.flat);
      r.outline_gap_mm = std::max(r.outline_gap_mm, l.max_gap_mm);
      r.outline_mm += l.length_mm;
      r.flat_outline_mm += l.flat_length_mm;
    }
  }
  for (const CadEdge& e : model.edges) {
    bool joined = false;
    for (const CadJoin& j : out.joins)
      joined = joined || std::find(j.joined_edges.begin(), j.joined_edges.end(), e.index) != j.joined_edges.end();
    if (joined) continue;  // welded: no seam
    std::vector<const CadFaceResult*> on;
    for (int fi : e.faces)
      for (const CadFaceResult& r : out.faces)
        if (r.face == fi) on.push_back(&r);
    if (on.size() < 2) continue;
    CadSeam s;
    s.edge = e.index;
    s.length_mm = e.length_mm;
    for (const CadFaceResult* r : on) {
      s.faces.push_back(r->face);
      s.flat_mm.push_back(locate_on_charts(face_charts(*r, storage), e.points).flat_length_mm);
    }
    out.seams.push_back(std::move(s));
  }
  return out;
}

}  // namespace unfurl
