// The formula box (formula_box.h): compiled as typed; a good text re-samples, a bad one keeps the
// shown surface and says where the fault is; and a formula surface through the viewer's flatten job.
#include "formula_box.h"

#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "render/osmesa_context.h"

namespace unfurl::viewer {
namespace {

void apply_next(AppState& state) {
  while (!apply_worker_result(state, 800, 600)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

const char* const kSaddle = "x = u; y = v; z = h*u*v; h = 0.5; domain = -10:10, -10:10; grid = 11x9";

TEST(FormulaBox, AGoodTextReSamplesABadOneKeepsTheShownSurfaceWithTheColumn) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  ASSERT_TRUE(apply_formula_text(state, kSaddle));
  EXPECT_TRUE(state.use_formula);
  EXPECT_EQ(state.formula_error, "");
  ASSERT_EQ(state.formula_params.size(), 1u);
  EXPECT_EQ(state.formula_params[0].name, "h");
  apply_next(state);
  ASSERT_TRUE(state.result);
  EXPECT_EQ(state.result->source->grid->nu, 11);
  EXPECT_EQ(assembled_mesh(state.result->flat).num_faces(), 2 * 10 * 8);
  const auto shown = state.result->source;

  EXPECT_FALSE(apply_formula_text(state, "x = u; y = v; z = h*u*v +; h = 0.5; domain = -10:10, -10:10"));
  EXPECT_EQ(state.formula_error, "formula:1: z = h*u*v +: column 12: expected a number, a name or '('");
  EXPECT_EQ(state.surface.formula, kSaddle);  // the shown surface stays
  EXPECT_EQ(state.result->source, shown);
  EXPECT_FALSE(state.worker.busy());

  // Singular on its grid: refused before sampling, with where.
  EXPECT_FALSE(apply_formula_text(state, "x = u*cos(v); y = u*sin(v); z = u; domain = 0:1, 0:6"));
  EXPECT_NE(state.formula_error.find("singular at u=0, v=0"), std::string::npos) << state.formula_error;

  // A parameter set in the panel survives an edit that keeps it.
  state.surface.params["h"] = 2;
  ASSERT_TRUE(apply_formula_text(state, std::string(kSaddle) + "; name = saddle"));
  EXPECT_EQ(state.surface.params.at("h"), 2);
  EXPECT_EQ(state.surface.name, "saddle");
  apply_next(state);
  EXPECT_NEAR(state.result->source->grid->M.col(2).maxCoeff(), 2 * 10 * 10, 1e-9);
}

TEST(FormulaBox, TheMoebiusBandCarriesItsNote) {
  render::OsmesaContext gl(64, 64);
  AppState state;
  ASSERT_TRUE(apply_formula_text(state,
                                 "x = (50 + v*cos(u/2))*cos(u); y = (50 + v*cos(u/2))*sin(u); z = v*sin(u/2);"
                                 "domain = 0:2*pi, -10:10; grid = 33x9"));
  apply_next(state);
  ASSERT_TRUE(state.result);
  EXPECT_NE(state.result->source->note.find("non-orientable"), std::string::npos);
  EXPECT_TRUE(state.result->problems.empty());
}

}  // namespace
}  // namespace unfurl::viewer
