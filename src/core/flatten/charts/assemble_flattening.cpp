#include "core/flatten/charts/assemble_flattening.h"

#include <algorithm>
#include <numeric>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/identity.h"

namespace unfurl {

namespace {

void check_chart(const Chart& c, size_t k, Eigen::Index num_source) {
  const std::string where = "chart " + std::to_string(k);
  if (static_cast<Eigen::Index>(c.source_vertex.size()) != c.mesh.V.rows())
    throw InvalidInput(error_message(where, "source_vertex must have one entry per chart vertex"));
  for (int v : c.source_vertex)
    if (v < 0 || v >= num_source) throw InvalidInput(error_message(where, "source vertex outside the source"));
  if (c.mesh.FUV.rows() != c.mesh.F.rows()) throw InvalidInput(error_message(where, "needs one FUV row per face"));
}

// True when the charts share no source vertex and each has one UV per vertex with FUV = F.
bool one_uv_per_vertex(const std::vector<Chart>& charts, Eigen::Index num_source) {
  std::vector<unsigned char> seen(static_cast<size_t>(num_source), 0);
  for (const Chart& c : charts) {
    if (c.mesh.UV.rows() != c.mesh.V.rows() || c.mesh.FUV != c.mesh.F) return false;
    for (int v : c.source_vertex) {
      if (seen[static_cast<size_t>(v)]) return false;
      seen[static_cast<size_t>(v)] = 1;
    }
  }
  return true;
}

}  // namespace

std::vector<std::string> all_notes(const Flattening& f) {
  std::vector<std::string> out;
  for (size_t k = 0; k < f.charts.size(); ++k)
    for (const std::string& note : f.charts[k].figures.notes) out.push_back("piece " + std::to_string(k) + ": " + note);
  out.insert(out.end(), f.notes.begin(), f.notes.end());
  return out;
}

Flattening assemble_flattening(std::string method, const MatrixX3d& source_V, std::vector<Chart> charts,
                               bool uv_scale_is_physical, std::vector<std::string> notes) {
  for (size_t k = 0; k < charts.size(); ++k) check_chart(charts[k], k, source_V.rows());
  Flattening out;
  out.method = std::move(method);
  out.uv_scale_is_physical = uv_scale_is_physical;
  out.num_pieces = static_cast<int>(charts.size());
  out.source_V = source_V;
  Eigen::Index nf = 0;
  bool all_curve_error = !charts.empty();
  for (const Chart& c : charts) {
    nf += c.mesh.F.rows();
    all_curve_error = all_curve_error && c.curve_error.size() == c.mesh.F.rows();
  }
  out.piece.resize(nf);
  if (all_curve_error) out.curve_error.resize(nf);
  Eigen::Index f0 = 0;
  for (size_t k = 0; k < charts.size(); ++k) {
    const Chart& c = charts[k];
    out.piece.segment(f0, c.mesh.F.rows()).setConstant(static_cast<int>(k));
    if (all_curve_error) out.curve_error.segment(f0, c.mesh.F.rows()) = c.curve_error;
    f0 += c.mesh.F.rows();
    out.iterations = std::max(out.iterations, c.figures.iterations);
    out.converged = out.converged && c.figures.converged;
  }
  out.notes = std::move(notes);
  out.charts = std::move(charts);
  return out;
}

TriMesh assembled_mesh(const Flattening& f) {
  const std::vector<Chart>& charts = f.charts;
  const MatrixX3d& source_V = f.source_V;
  Eigen::Index nf = 0, nuv = 0;
  for (const Chart& c : charts) {
    nf += c.mesh.F.rows();
    nuv += c.mesh.UV.rows();
  }
  const bool per_vertex = one_uv_per_vertex(charts, source_V.rows());
  TriMesh out;
  out.V = source_V;
  out.F.resize(nf, 3);
  out.FUV.resize(nf, 3);
  out.UV = per_vertex ? MatrixX2d::Zero(source_V.rows(), 2) : MatrixX2d(nuv, 2);
  Eigen::Index f0 = 0, uv0 = 0;
  for (const Chart& c : charts) {
    const MatrixX2d placed = c.placement.apply(c.mesh.UV);
    for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
      for (int j = 0; j < 3; ++j) {
        const int sv = c.source_vertex[static_cast<size_t>(c.mesh.F(t, j))];
        out.F(f0 + t, j) = sv;
        out.FUV(f0 + t, j) = per_vertex ? sv : static_cast<int>(uv0 + c.mesh.FUV(t, j));
      }
    }
    if (per_vertex) {
      for (Eigen::Index v = 0; v < placed.rows(); ++v)
        out.UV.row(c.source_vertex[static_cast<size_t>(v)]) = placed.row(v);
    } else {
      out.UV.middleRows(uv0, placed.rows()) = placed;
    }
    f0 += c.mesh.F.rows();
    uv0 += c.mesh.UV.rows();
  }
  return out;
}

TriMesh unmirrored_mesh(const Flattening& f) {
  bool any = false;
  for (const Chart& c : f.charts) any = any || c.placement.mirror;
  if (!any) return assembled_mesh(f);
  Flattening g = f;
  for (Chart& c : g.charts) c.placement.mirror = false;
  return assembled_mesh(g);
}

void measure_charts(Flattening& f) {
  if (f.piece.size() == 0) return;
  const std::vector<DistortionSummary> s =
      summarize_pieces(unmirrored_mesh(f), f.piece, f.num_pieces, {.normalise_area = !f.uv_scale_is_physical});
  for (size_t k = 0; k < f.charts.size(); ++k) f.charts[k].figures.distortion = s[k];
}

Flattening single_chart_flattening(const std::string& method, const TriMesh& mesh, bool uv_scale_is_physical,
                                   std::vector<std::string> notes) {
  Chart c;
  c.mesh = mesh;
  c.source_vertex.resize(static_cast<size_t>(mesh.num_vertices()));
  std::iota(c.source_vertex.begin(), c.source_vertex.end(), 0);
  c.figures.method = method;
  c.faces_id = IdentityHash().add(std::string("mesh")).add_matrix(mesh.V).add_matrix(mesh.F).value();
  c.id = IdentityHash().add(c.faces_id).add(method).add_matrix(mesh.UV).add_matrix(mesh.FUV).value();
  std::vector<Chart> charts;
  charts.push_back(std::move(c));
  return assemble_flattening(method, mesh.V, std::move(charts), uv_scale_is_physical, std::move(notes));
}

}  // namespace unfurl
