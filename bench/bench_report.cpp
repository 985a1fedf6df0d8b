// The report of a result of many pieces (issue 13; `unfurl flatten --report`): a triangle soup of a
// torus (every triangle its own part, as in assimp-testmodels' Wuson.ply: 3728 pieces) flattened by
// lscm, then what --report adds to the run: the per-piece figures, the pattern of the pieces (outlines,
// seams, notches, the overlap check of their cut lines) and the JSON. The flattening itself (with
// its self-check) is the baseline of the same run; the pattern's overlap check is also timed against
// the pairwise test it replaced. Table "Reports of many pieces" of bench/README.md, from
// bench/run_report_bench.sh.
#include <benchmark/benchmark.h>

#include <map>

#include "cli/pattern_output.h"
#include "cli/report_json.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/registry.h"
#include "core/pattern/clipper_paths.h"
#include "core/pattern/overlapping_regions.h"
#include "core/pattern/pattern.h"
#include "core/surface/sampled_grid.h"
#include "core/surface/torus.h"

namespace {

using unfurl::Flattening;

// The torus (R 60, r 20 mm) sampled nu x nv, every triangle with its own three vertices.
unfurl::TriMesh torus_soup(int nu, int nv) {
  const unfurl::TriMesh welded = unfurl::grid_to_mesh(unfurl::sample_grid(*unfurl::make_torus({60, 20}), nu, nv));
  unfurl::TriMesh m;
  m.V.resize(3 * welded.num_faces(), 3);
  m.F.resize(welded.num_faces(), 3);
  for (int t = 0; t < welded.num_faces(); ++t)
    for (int c = 0; c < 3; ++c) {
      m.V.row(3 * t + c) = welded.V.row(welded.F(t, c));
      m.F(t, c) = 3 * t + c;
    }
  return m;
}

// nu x nv of each case: 1024 and 4096 triangles, as many pieces.
std::pair<int, int> grid_of(int faces) { return faces == 1024 ? std::pair{33, 17} : std::pair{65, 33}; }

const Flattening& flattened(int faces) {
  static std::map<int, Flattening> made;
  auto it = made.find(faces);
  if (it == made.end()) {
    const auto [nu, nv] = grid_of(faces);
    it = made.emplace(faces, unfurl::flatten_mesh(torus_soup(nu, nv), "lscm")).first;
  }
  return it->second;
}

// The baseline: the flattening and its self-check, what `unfurl flatten` does without --report.
void BM_SoupFlatten(benchmark::State& state) {
  const auto [nu, nv] = grid_of(static_cast<int>(state.range(0)));
  const unfurl::TriMesh m = torus_soup(nu, nv);
  Flattening f;
  for (auto _ : state) {
    f = unfurl::flatten_mesh(m, "lscm");
    benchmark::DoNotOptimize(unfurl::check_flattening(f));
  }
  state.counters["pieces"] = f.num_pieces;
}
BENCHMARK(BM_SoupFlatten)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

// What --report adds (cmd_flatten.cpp): the per-piece figures, the distortion of the whole, the
// pattern of the report's seams and pieces, the JSON and its text.
void BM_SoupReport(benchmark::State& state) {
  const Flattening& made = flattened(static_cast<int>(state.range(0)));
  size_t bytes = 0;
  for (auto _ : state) {
    Flattening f = made;
    unfurl::measure_charts(f);
    const unfurl::DistortionSummary s =
        unfurl::summarize_distortion(unfurl::assembled_mesh(f), {.normalise_area = false});
    const unfurl::Pattern p = unfurl::make_pattern(f);
    nlohmann::json j = unfurl::cli::flatten_report(f, "soup", unfurl::LengthUnit::mm, 0, s, {});
    j["seams"] = unfurl::cli::seams_json(p);
    j["pattern_pieces"] = unfurl::cli::pattern_pieces_json(p);
    bytes = j.dump(2).size();
    benchmark::DoNotOptimize(bytes);
  }
  state.counters["pieces"] = made.num_pieces;
  state.counters["json_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_SoupReport)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

// The cut lines of the pattern of the pieces (no allowance: the outlines).
std::vector<std::vector<unfurl::MatrixX2d>> cuts_of(int faces) {
  const unfurl::Pattern p = unfurl::make_pattern(flattened(faces));
  std::vector<std::vector<unfurl::MatrixX2d>> cuts;
  for (const unfurl::PatternPiece& q : p.pieces) cuts.push_back(q.cut);
  return cuts;
}

// The pattern's overlap check of its cut lines: the sweep over their boxes (overlapping_regions.h).
void BM_CutOverlapSweep(benchmark::State& state) {
  const auto cuts = cuts_of(static_cast<int>(state.range(0)));
  size_t pairs = 0;
  for (auto _ : state) benchmark::DoNotOptimize(pairs = unfurl::overlapping_regions(cuts).size());
  state.counters["overlapping_pairs"] = static_cast<double>(pairs);
}
BENCHMARK(BM_CutOverlapSweep)->Arg(1024)->Arg(4096)->Unit(benchmark::kMillisecond);

// The same check by intersecting every pair, as make_pattern and nest_pieces did before.
void BM_CutOverlapEveryPair(benchmark::State& state) {
  const auto cuts = cuts_of(static_cast<int>(state.range(0)));
  size_t pairs = 0;
  for (auto _ : state) {
    pairs = 0;
    for (size_t a = 0; a < cuts.size(); ++a)
      for (size_t b = a + 1; b < cuts.size(); ++b) pairs += unfurl::intersection_area(cuts[a], cuts[b]) > 1e-6;
    benchmark::DoNotOptimize(pairs);
  }
  state.counters["overlapping_pairs"] = static_cast<double>(pairs);
}
BENCHMARK(BM_CutOverlapEveryPair)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace
