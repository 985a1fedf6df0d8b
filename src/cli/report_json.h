#pragma once
/// The JSON report of `unfurl flatten --report` (fields documented in README.md, "Report fields").
#include <nlohmann/json.hpp>
#include <string>

#include "core/analysis/distortion.h"
#include "core/flatten/flattening.h"

namespace unfurl::cli {

/// The distortion figures as a JSON object (names as in DistortionSummary).
nlohmann::json distortion_json(const DistortionSummary& s);

/// The whole report: method, input, counts, pieces, time, convergence, distortion.
nlohmann::json flatten_report(const Flattening& f, const std::string& input, double time_ms,
                              const DistortionSummary& s);

/// Writes `j` to `path` (IoError naming the file on failure).
void write_json(const std::string& path, const nlohmann::json& j);

}  // namespace unfurl::cli
