// Nesting the pieces of a pattern on a sheet (issue 15, part 3; core/pattern/nest_pieces.h): the shoe
// last's three regions and the automatic pieces of a closed mesh (the torus, ARAP, default
// --max-distortion); making the pattern itself (outlines, allowance, seams, notches) is the baseline
// of the same run. The counters are the sheet's length and
// the material used. Table "Nesting" of bench/README.md, from bench/run_nesting_bench.sh.
#include <benchmark/benchmark.h>

#include "core/flatten/grid/last_regions.h"
#include "core/flatten/registry.h"
#include "core/pattern/nest_pieces.h"
#include "core/pattern/pattern.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "core/surface/torus.h"

namespace {

using unfurl::Flattening;

// The pieces of each case, made once.
const Flattening& pieces(const std::string& which) {
  static const Flattening last = unfurl::flatten_last_regions(
      unfurl::sample_grid(*unfurl::make_builtin_surface("shoe-last"), 81, 41), "geodesic");
  static const Flattening torus =
      unfurl::flatten_mesh(unfurl::grid_to_mesh(unfurl::sample_grid(*unfurl::make_torus({60, 20}), 49, 25)), "arap");
  return which == "shoe_last" ? last : torus;
}

double sheet_width(const std::string& which) { return which == "shoe_last" ? 450 : 300; }

// nest_pieces with a 6 mm allowance and 5 mm spacing.
void BM_Nest(benchmark::State& state, const char* which) {
  const Flattening& f = pieces(which);
  const unfurl::NestOptions o{.sheet_width_mm = sheet_width(which), .spacing_mm = 5, .allowance_mm = 6};
  unfurl::NestResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = unfurl::nest_pieces(f, o));
  state.counters["pieces"] = static_cast<double>(f.charts.size());
  state.counters["sheet_width_mm"] = r.sheet_width_mm;
  state.counters["sheet_length_mm"] = r.sheet_length_mm;
  state.counters["material_percent"] = r.used_percent;
  state.counters["overlapping_pairs"] = r.overlapping_pairs;
}
BENCHMARK_CAPTURE(BM_Nest, shoe_last, "shoe_last")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Nest, torus_arap, "torus")->Unit(benchmark::kMillisecond);

// The baseline: the pattern of the same pieces in their own layout, 6 mm allowance.
void BM_MakePattern(benchmark::State& state, const char* which) {
  const Flattening& f = pieces(which);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::make_pattern(f, {.allowance_mm = 6}));
  state.counters["pieces"] = static_cast<double>(f.charts.size());
}
BENCHMARK_CAPTURE(BM_MakePattern, shoe_last, "shoe_last")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MakePattern, torus_arap, "torus")->Unit(benchmark::kMillisecond);

}  // namespace
