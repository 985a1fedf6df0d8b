#pragma once
/// The JSON report of `unfurl flatten --report` (fields documented in README.md, "Report fields").
#include <nlohmann/json.hpp>
#include <string>

#include "cli/parse/output_file.h"
#include "core/analysis/distortion.h"
#include "core/curves/cut_along_curves.h"
#include "core/flatten/flatten_cut.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/seam_length.h"
#include "core/flatten/flattening.h"
#include "core/io/length_unit.h"

namespace unfurl::cli {

/// The distortion figures as a JSON object (names as in DistortionSummary).
nlohmann::json distortion_json(const DistortionSummary& s);

/// Bennis' metric of the curves of one piece (Cr of eq. 1 or C(C_i.) of section 4.1 of
/// Bennis et al. 1991): its name, one value per curve, their mean and maximum.
nlohmann::json curve_metric_json(const ChartFigures& p);

/// One object per piece: triangles, seam length on its outline (mm, 3D: seam_length.h) and
/// distortion of the piece alone (same global UV scale as the whole), and for grid piece methods the initial curve,
/// grid rectangle, per-curve metric, dispersion per relaxation iterate, iterations and convergence.
nlohmann::json piece_details_json(const Flattening& f, const SeamLength& seams);

/// The "seam_match" object of a run with --match-seams (match_seams.h): before and after, the seam sides,
/// the largest |flat - 3D| length of one (mm and relative) and the area, conformal and isometric
/// distortion (mean, max); the pieces kept as the method made them, the matched automatic pieces above
/// --max-distortion (over_max_distortion), iterations, convergence, time.
nlohmann::json seam_match_json(const SeamMatchReport& r);

/// The problems check_flattening found: one object each, {kind, piece (null: the whole result),
/// count, message}; an empty array for a result that passed.
nlohmann::json problems_json(const std::vector<Problem>& problems);

/// The whole report: method, input and the unit its coordinates were read in (input_units; built-in
/// surfaces: mm), counts, pieces, time, convergence, problems, distortion, piece details, seam length, seam_match (with --match-seams). Per-piece
/// distortion comes from each chart's figures.distortion: call measure_charts(f) first.
nlohmann::json flatten_report(const Flattening& f, const std::string& input, LengthUnit input_units, double time_ms,
                              const DistortionSummary& s, const std::vector<Problem>& problems);

/// The "cuts" object of a run with --cuts: the curves file, how many curves and pieces, the seam
/// edges on the curves, how many of them the result opens, their length, the curve points snapped by
/// the sliver rule, and per piece of the cut its faces and the curves bounding it.
nlohmann::json cuts_json(const std::string& file, const CutResult& cut, const CutSeams& seams);

/// Writes `j` to the declared output `path` of `outputs` (IoError naming the file on failure).
void write_json(OutputSet& outputs, const std::string& path, const nlohmann::json& j);

}  // namespace unfurl::cli
