// The relaxation's defaults are the best the project makes: the convergent energy relaxation
// (Anderson-accelerated local/global), not the paper's centroid rule, and a finer grid of the same
// surface never gives a worse result than a coarser one.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/analysis/distortion.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/registry.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl {
namespace {

TEST(RelaxDefaults, TheDefaultIsTheEnergyRelaxationAndThePapersRuleStaysByName) {
  EXPECT_EQ(RelaxOptions{}.relaxation, RelaxOptions::Relaxation::Energy);
  const MethodInfo& relax = find_method("relax");
  ASSERT_NE(relax.option("relaxation"), nullptr);
  EXPECT_EQ(relax.option("relaxation")->format(FlattenOptions{}), "energy");
  FlattenOptions o;
  set_method_option(relax, "relaxation", "centroid", o);
  EXPECT_EQ(o.relax.relaxation, RelaxOptions::Relaxation::Centroid);
}

TEST(RelaxDefaults, AFinerShoeLastGridIsNeverWorse) {
  // The measurement with the paper's rule: mean conformal distortion 1.03 at 81x41, 1.18 at
  // 321x161, 2.65 at 400x200 (898 flipped triangles). With the defaults every grid converges
  // without a problem and the distortion does not grow with the grid.
  double previous = 0;
  for (auto [nu, nv] : {std::pair{61, 31}, std::pair{121, 61}, std::pair{241, 121}}) {
    const SampledGrid g = sample_grid(*make_builtin_surface("shoe-last"), nu, nv);
    const Flattening f = flatten_grid(g, "relax");
    for (const Problem& p : check_flattening(f)) ADD_FAILURE() << nu << "x" << nv << ": " << p.text();
    const DistortionSummary s = summarize_distortion(assembled_mesh(f));
    EXPECT_EQ(s.flipped, 0);
    std::printf("shoe-last %dx%d: %d pieces, conformal mean %.6f\n", nu, nv, f.num_pieces, s.conformal.mean);
    if (previous > 0) {
      EXPECT_LE(s.conformal.mean, previous) << nu << "x" << nv;
    }
    previous = s.conformal.mean;
  }
}

}  // namespace
}  // namespace unfurl
