#include "cli/report_json.h"

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/seam_length.h"
#include "core/flatten/grid/grid_piece.h"

namespace unfurl::cli {

namespace {
nlohmann::json mean_max(const MeanMax& m) { return {{"mean", m.mean}, {"max", m.max}}; }
}  // namespace

nlohmann::json distortion_json(const DistortionSummary& s) {
  return {{"uv_scale", s.uv_scale},
          {"scale_rule", s.scale_rule},
          {"area_3d_mm2", s.area3d},
          {"area_flat_mm2", s.area_flat},
          {"triangles", s.triangles},
          {"flipped", s.flipped},
          {"degenerate", s.degenerate},
          {"min_dp", s.min_dp},
          {"max_dp", s.max_dp},
          {"min_dq", s.min_dq},
          {"max_dq", s.max_dq},
          {"homogeneity_p", s.homogeneity_p},
          {"homogeneity_q", s.homogeneity_q},
          {"homogeneity", s.homogeneity},
          {"aspect_ratio", s.aspect_ratio},
          {"conformal", mean_max(s.conformal)},
          {"area", mean_max(s.area)},
          {"isometric", mean_max(s.isometric)},
          {"symmetric_dirichlet", mean_max(s.symmetric_dirichlet)},
          {"edge_length_error", mean_max(s.edge_length_error)}};
}

nlohmann::json curve_metric_json(const ChartFigures& p) {
  const CurveMetricSummary s = summarize_curve_metric(p.curve_metric);
  return {{"name", p.metric}, {"per_curve", p.curve_metric}, {"mean", s.mean}, {"max", s.max}};
}

nlohmann::json piece_details_json(const Flattening& f, const SeamLength& seams) {
  nlohmann::json out = nlohmann::json::array();
  for (int k = 0; k < f.num_pieces; ++k) {
    const ChartFigures& p = f.charts[static_cast<size_t>(k)].figures;
    nlohmann::json j = {{"index", k},
                        {"triangles", p.distortion.triangles},
                        {"seam_length_mm", seams.per_piece_mm[static_cast<size_t>(k)]}};
    if (!p.metric.empty()) {
      j["initial_curve"] = describe_chart_curve(p.initial_curve);
      j["grid_rect"] = {{"i", {p.i0, p.i1}}, {"j", {p.j0, p.j1}}};
      j["curve_metric"] = curve_metric_json(p);
      if (!p.dispersion.empty()) j["dispersion_mm2"] = p.dispersion;
      if (!p.curve_dispersion.empty()) j["curve_dispersion_mm2"] = p.curve_dispersion;
      j["iterations"] = p.iterations;
      j["converged"] = p.converged;
    }
    j["distortion"] = distortion_json(p.distortion);
    if (p.seam_match != ChartFigures::SeamMatch::None) {
      static constexpr const char* kOutcome[] = {"none", "matched", "partial", "kept"};
      j["seam_match"] = {{"outcome", kOutcome[static_cast<int>(p.seam_match)]},
                         {"step", p.seam_match_step},
                         {"seam_mismatch_mm", p.seam_mismatch_mm},
                         {"seam_mismatch_relative", p.seam_mismatch_rel}};
    }
    out.push_back(std::move(j));
  }
  return out;
}

nlohmann::json seam_figures_json(const SeamFigures& s) {
  return {{"seam_sides", s.seam_sides},
          {"max_side_error_mm", s.max_side_error_mm},
          {"max_side_error_relative", s.max_side_error_rel},
          {"area", mean_max(s.area)},
          {"conformal", mean_max(s.conformal)},
          {"isometric", mean_max(s.isometric)}};
}

nlohmann::json seam_match_json(const SeamMatchReport& r) {
  return {{"before", seam_figures_json(r.before)},
          {"after", seam_figures_json(r.after)},
          {"kept_pieces", r.kept},
          {"partial_pieces", r.partial},
          {"fold_free_pieces", r.fold_free},
          {"over_max_distortion", r.over_max_distortion},
          {"iterations", r.iterations},
          {"converged", r.converged},
          {"time_ms", r.ms}};
}

nlohmann::json problems_json(const std::vector<Problem>& problems) {
  nlohmann::json out = nlohmann::json::array();
  for (const Problem& p : problems)
    out.push_back({{"kind", problem_kind_name(p.kind)},
                   {"piece", p.piece < 0 ? nlohmann::json(nullptr) : nlohmann::json(p.piece)},
                   {"count", p.count},
                   {"message", p.text()}});
  return out;
}

nlohmann::json flatten_report(const Flattening& f, const std::string& input, LengthUnit input_units, double time_ms,
                              const DistortionSummary& s, const std::vector<Problem>& problems) {
  const SeamLength seams = seam_length(f);
  const TriMesh mesh = assembled_mesh(f);
  nlohmann::json j = {{"method", f.method},
                      {"input", input},
                      {"input_units", length_unit_name(input_units)},
                      {"vertices", mesh.num_vertices()},
                      {"triangles", mesh.num_faces()},
                      {"texture_coordinates", mesh.UV.rows()},
                      {"pieces", f.num_pieces},
                      {"seam_length_mm", seams.total_mm},
                      {"uv_units", f.uv_scale_is_physical ? "mm" : "parameter"},
                      {"time_ms", time_ms},
                      {"iterations", f.iterations},
                      {"converged", f.converged},
                      {"problems", problems_json(problems)},
                      {"notes", all_notes(f)},
                      {"distortion", distortion_json(s)},
                      {"piece_details", piece_details_json(f, seams)}};
  if (f.seam_match) j["seam_match"] = seam_match_json(*f.seam_match);
  return j;
}

nlohmann::json cuts_json(const std::string& file, const CutResult& cut, const CutSeams& seams) {
  nlohmann::json pieces = nlohmann::json::array();
  for (const CutPiece& p : cut.pieces) {
    std::vector<int> curves;
    for (const CurveSegmentRef& r : p.bounds)
      if (curves.empty() || curves.back() != r.curve) curves.push_back(r.curve);
    pieces.push_back({{"triangles", p.faces.size()}, {"curves", curves}});
  }
  return {{"file", file},
          {"curves", cut.curve_vertices.size()},
          {"pieces", cut.pieces.size()},
          {"seam_edges", seams.edges},
          {"seam_edges_open", seams.open},
          {"seam_length_mm", seams.length_mm},
          {"snapped", cut.snapped},
          {"piece_details", pieces}};
}

void write_json(OutputSet& outputs, const std::string& path, const nlohmann::json& j) {
  outputs.write(path, j.dump(2) + "\n");
}

}  // namespace unfurl::cli
