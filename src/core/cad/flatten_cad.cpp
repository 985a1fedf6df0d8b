#include "core/cad/flatten_cad.h"

#include <algorithm>
#include <string>

#include "core/cad/clip_to_trim.h"
#include "core/cad/face_grid.h"
#include "core/cad/locate_on_charts.h"
#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/layout_charts.h"

namespace unfurl {
namespace {

/// The mesh of the free quads of a trimmed face: grid points welded (grid_weld_map) and compacted,
/// (u,v) as per-vertex texture coordinates.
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

}  // namespace

CadFlattening flatten_cad(const CadModel& model, const std::string& method, const FlattenOptions& opts,
                          const CadFlattenOptions& cad) {
  const MethodInfo& info = find_method(method);
  if (!info.on_grid) throw InvalidInput(error_message(model.path, method + " does not work on sampled surfaces"));
  std::vector<int> faces = cad.faces;
  if (faces.empty())
    for (const CadFace& f : model.faces) faces.push_back(f.index);
  for (int k : faces)
    if (k < 0 || k >= static_cast<int>(model.faces.size()))
      throw InvalidInput(error_message(model.path, "face " + std::to_string(k) + " is not in the model (it has " +
                                                       std::to_string(model.faces.size()) + " face(s), 0 to " +
                                                       std::to_string(model.faces.size() - 1) + ")"));
  CadFlattening out;
  std::vector<Chart> charts;
  std::vector<MatrixX3d> sources;
  Eigen::Index base = 0;
  std::vector<std::string> notes;
  bool physical = true;  // flat coordinates in mm on every face
  for (int k : faces) {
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
    physical = physical && f.uv_scale_is_physical;
    CadFaceResult r;
    r.face = k;
    r.kind = face.kind;
    r.first_chart = static_cast<int>(charts.size());
    r.num_charts = static_cast<int>(f.charts.size());
    r.outside_quads = fg.outside_quads;
    r.crossed_quads = fg.crossed_quads;
    out.faces.push_back(r);
    for (const std::string& n : f.notes) notes.push_back("face " + std::to_string(k) + ": " + n);
    for (Chart& c : f.charts) {
      for (int& s : c.source_vertex) s += static_cast<int>(base);
      std::string name = "face " + std::to_string(k);
      if (r.num_charts > 1) name.append(".").append(std::to_string(&c - f.charts.data()));
      c.figures.name = std::move(name);
      charts.push_back(std::move(c));
    }
    base += f.source_V.rows();
    sources.push_back(std::move(f.source_V));
  }
  layout_charts(charts);
  MatrixX3d V(base, 3);
  Eigen::Index row = 0;
  for (const MatrixX3d& s : sources) {
    V.middleRows(row, s.rows()) = s;
    row += s.rows();
  }
  out.result = assemble_flattening(method, V, std::move(charts), physical, std::move(notes));
  auto face_charts = [&](const CadFaceResult& r) {
    std::vector<const Chart*> cs;
    for (int c = r.first_chart; c < r.first_chart + r.num_charts; ++c) cs.push_back(&out.result.charts[static_cast<size_t>(c)]);
    return cs;
  };
  for (CadFaceResult& r : out.faces) {
    const std::vector<const Chart*> cs = face_charts(r);
    for (const CadBoundaryEdge& b : model.faces[static_cast<size_t>(r.face)].boundary) {
      const LocatedPolyline l = locate_on_charts(cs, b.points);
      r.flat_outline.push_back(l.flat);
      r.outline_gap_mm = std::max(r.outline_gap_mm, l.max_gap_mm);
      r.outline_mm += l.length_mm;
      r.flat_outline_mm += l.flat_length_mm;
    }
  }
  for (const CadEdge& e : model.edges) {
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
      s.flat_mm.push_back(locate_on_charts(face_charts(*r), e.points).flat_length_mm);
    }
    out.seams.push_back(std::move(s));
  }
  return out;
}

}  // namespace unfurl
