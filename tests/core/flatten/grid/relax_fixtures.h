#pragma once
/// Grids, developments and options shared by the tests of the relaxation technique of Bennis,
/// Vezien and Igelsias 1991, section 4 (centroid stencil, development, dispersion, piece mesh,
/// relaxation).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <vector>

#include "core/flatten/grid/relax.h"
#include "core/surface/builtin_surfaces.h"

namespace unfurl::test {

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline const GrowOptions kWhole{kInf, kInf};

inline SampledGrid hemisphere(int n, double max_latitude = 60) {
  return sample_grid(*make_builtin_surface("hemisphere", {{"max_latitude", max_latitude}}), n, n);
}

// The centroid development (section 4.1) of the whole grid around the middle u curve.
inline GridPiece whole_development(const SampledGrid& g) {
  return develop_centroid(g, {InitialCurve::Family::U, g.nu / 2}, QuadMask::all_free(g.nu, g.nv), kWhole);
}

inline std::vector<Eigen::Vector2d> points(const MatrixX2d& P) {
  std::vector<Eigen::Vector2d> v;
  for (Eigen::Index k = 0; k < P.rows(); ++k) v.emplace_back(P.row(k).transpose());
  return v;
}

inline bool all_finite(const RelaxResult& r) {
  if (!r.piece.P.allFinite()) return false;
  for (double d : r.dispersion)
    if (!std::isfinite(d)) return false;
  for (double d : r.edge_error)
    if (!std::isfinite(d)) return false;
  return true;
}

/// The paper's centroid relaxation (section 4.2) with the 100-iteration cap these tests were made with.
inline RelaxOptions centroid_options() {
  RelaxOptions o;
  o.relaxation = RelaxOptions::Relaxation::Centroid;
  o.max_iterations = 100;
  return o;
}

inline RelaxOptions with_update(RelaxOptions::Update u) {
  RelaxOptions o = centroid_options();
  o.update = u;
  return o;
}

inline RelaxOptions energy_options(double tolerance = 1e-6, int max_iterations = 1000) {
  RelaxOptions o;
  o.relaxation = RelaxOptions::Relaxation::Energy;
  o.energy_tolerance = tolerance;
  o.max_iterations = max_iterations;
  return o;
}

}  // namespace unfurl::test
