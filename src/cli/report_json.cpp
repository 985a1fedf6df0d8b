#include "cli/report_json.h"

#include <fstream>

#include "core/error.h"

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

nlohmann::json flatten_report(const Flattening& f, const std::string& input, double time_ms,
                              const DistortionSummary& s) {
  return {{"method", f.method},
          {"input", input},
          {"vertices", f.mesh.num_vertices()},
          {"triangles", f.mesh.num_faces()},
          {"texture_coordinates", f.mesh.UV.rows()},
          {"pieces", f.num_pieces},
          {"uv_units", f.uv_scale_is_physical ? "mm" : "parameter"},
          {"time_ms", time_ms},
          {"iterations", f.iterations},
          {"converged", f.converged},
          {"notes", f.notes},
          {"distortion", distortion_json(s)}};
}

void write_json(const std::string& path, const nlohmann::json& j) {
  std::ofstream out(path);
  if (!out) throw IoError(error_message(path, "cannot open for writing"));
  out << j.dump(2) << "\n";
  if (!out) throw IoError(error_message(path, "write failed"));
}

}  // namespace unfurl::cli
