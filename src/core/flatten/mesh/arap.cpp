#include "core/flatten/mesh/arap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/shelf_layout.h"
#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"

namespace unfurl {

namespace {

double cotangent(const Eigen::Vector2d& e1, const Eigen::Vector2d& e2) {
  return e1.dot(e2) / std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}

}  // namespace

LocalGlobalTerms arap_terms(const TriMesh& mesh, const MatrixX3i& corners, double* area_used) {
  const int nf = mesh.num_faces();
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  // One group per triangle of positive area, one term per side: a = corner k+1, b = corner k+2,
  // w = cot of the angle at corner k, e = x_a - x_b in the triangle's plane.
  double total_area = 0;
  LocalGlobalTerms terms;
  terms.group_start.reserve(static_cast<size_t>(nf) + 1);
  for (auto* v : {&terms.a, &terms.b}) v->reserve(3 * static_cast<size_t>(nf));
  terms.w.reserve(3 * static_cast<size_t>(nf));
  terms.e.reserve(3 * static_cast<size_t>(nf));
  terms.group_start.push_back(0);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const std::array<Eigen::Vector2d, 3> x = triangle_local_frame(mesh, f);
    for (int k = 0; k < 3; ++k) {
      const int ka = (k + 1) % 3, kb = (k + 2) % 3;
      terms.a.push_back(corners(f, ka));
      terms.b.push_back(corners(f, kb));
      terms.w.push_back(cotangent(x[static_cast<size_t>(ka)] - x[static_cast<size_t>(k)],
                                  x[static_cast<size_t>(kb)] - x[static_cast<size_t>(k)]));
      terms.e.push_back(x[static_cast<size_t>(ka)] - x[static_cast<size_t>(kb)]);
    }
    terms.group_start.push_back(terms.num_terms());
    total_area += area[static_cast<size_t>(f)];
  }
  if (area_used) *area_used = total_area;
  return terms;
}

ArapResult arap_solve(const TriMesh& mesh, const ArapOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message("arap", "max_iterations must be >= 0"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("arap", "energy_tolerance must be >= 0"));
  LscmResult start;
  try {
    start = lscm_solve(mesh);  // validates the mesh and refuses non-discs
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message("arap", e.what()));
  }
  const int nv = mesh.num_vertices();
  double total_area = 0;
  LocalGlobalTerms terms = arap_terms(mesh, mesh.F, &total_area);

  // Unknowns: every used vertex but one held vertex per piece (its first LSCM pin).
  std::vector<bool> free(static_cast<size_t>(nv), false);
  for (int v = 0; v < nv; ++v) free[static_cast<size_t>(v)] = start.vertex_piece[static_cast<size_t>(v)] >= 0;
  for (const auto& p : start.pins) free[static_cast<size_t>(p[0])] = false;
  const LocalGlobalSolver solver(std::move(terms), nv, free);  // the cotangent Laplacian, factored once
  if (!solver.factored()) throw SolverError(error_message("arap", "the Laplacian could not be factored"));

  // The solver's E is sum cot |.|^2, twice the E above; the stopping rule is scale-free.
  const double scale = total_area > 0 ? 0.5 / total_area : 0.5;
  LocalGlobalOptions lg;
  lg.max_iterations = opts.max_iterations;
  lg.energy_tolerance = opts.energy_tolerance;
  lg.energy_floor = 2 * 1e-24 * std::max(total_area, 1e-300);
  if (opts.progress) {
    opts.progress->fraction = 0.1;
    lg.before_iterate = [&](int) { check_cancel(opts.progress, "arap"); };
    lg.on_iterate = [&](int n, const MatrixX2d&, double) {
      opts.progress->fraction = 0.1 + 0.9 * std::min(1.0, static_cast<double>(n) / std::max(1, opts.max_iterations));
    };
  }
  // The start as earlier releases laid it out (LSCM's pieces side by side), so that results stay
  // bit-identical: ARAP's energy does not depend on where a piece lies.
  MatrixX2d uv = start.uv;
  layout_vertex_pieces(start.vertex_piece, start.num_pieces, uv);
  LocalGlobalResult lr = solver.solve(uv, lg);
  if (lr.stop == LocalGlobalResult::Stop::SolveFailed || lr.stop == LocalGlobalResult::Stop::NonFinite)
    throw SolverError(error_message("arap", "the global step could not be solved"));

  ArapResult res;
  res.uv = std::move(lr.U);
  res.piece = start.piece;
  res.num_pieces = start.num_pieces;
  for (double E : lr.energy) res.energy.push_back(E * scale);
  res.iterations = lr.iterations;
  res.converged = lr.converged();
  return res;
}

Flattening flatten_arap(const TriMesh& mesh, const ArapOptions& opts) {
  const ArapResult r = arap_solve(mesh, opts);
  char line[160];
  std::snprintf(line, sizeof line, "arap (Liu et al. 2008) from lscm: E / area %.4g -> %.4g in %d iterations%s",
                r.energy.front(), r.energy.back(), r.iterations, r.converged ? "" : " (max iterations reached)");
  const std::uint64_t options_id = IdentityHash().add(opts.max_iterations).add(opts.energy_tolerance).value();
  return vertex_uv_flattening("arap", mesh, r.uv, r.piece, r.num_pieces, options_id, r.iterations, r.converged, {line});
}

Flattening flatten_arap(const SampledGrid& g, const ArapOptions& opts) {
  return weld_grid_flattening(g, flatten_arap(open_grid_mesh(g), opts));
}

}  // namespace unfurl
