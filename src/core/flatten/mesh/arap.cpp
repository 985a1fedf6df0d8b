#include "core/flatten/mesh/arap.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/charts/shelf_layout.h"
#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/lscm_solver.h"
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

namespace {

// Triangles of positive surface area whose flat image has signed area <= 0 (or is not finite).
int flipped_triangles(const TriMesh& mesh, const std::vector<bool>& keep, const MatrixX2d& uv) {
  int n = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const Eigen::Vector2d a = uv.row(mesh.F(f, 0)), b = uv.row(mesh.F(f, 1)), c = uv.row(mesh.F(f, 2));
    const double s = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    n += !(s > 0);
  }
  return n;
}

// Every interior vertex's angles (over the kept triangles) sum to 2 pi within kFlatAngle: the mesh
// is intrinsically flat and LSCM is its exact development. A vertex is interior when its fan
// closes: over its triangles, sum (next corner - previous corner) telescopes to 0 for a closed fan
// of a consistently oriented mesh and to (last - first) != 0 for an open one (a wrong verdict on a
// broken mesh only chooses the other start).
bool intrinsically_flat(const TriMesh& mesh, const std::vector<bool>& keep) {
  constexpr double kFlatAngle = 1e-9;
  const int nv = mesh.num_vertices();
  std::vector<double> angle(static_cast<size_t>(nv), 0.0);
  std::vector<long long> fan(static_cast<size_t>(nv), 0);
  std::vector<bool> used(static_cast<size_t>(nv), false);
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k), n = mesh.F(f, (k + 1) % 3), p = mesh.F(f, (k + 2) % 3);
      const Eigen::Vector3d e1 = mesh.V.row(n) - mesh.V.row(v), e2 = mesh.V.row(p) - mesh.V.row(v);
      angle[static_cast<size_t>(v)] += std::atan2(e1.cross(e2).norm(), e1.dot(e2));
      fan[static_cast<size_t>(v)] += static_cast<long long>(n) - p;
      used[static_cast<size_t>(v)] = true;
    }
  }
  constexpr double kTwoPi = 6.283185307179586476925;
  for (int v = 0; v < nv; ++v) {
    if (used[static_cast<size_t>(v)] && fan[static_cast<size_t>(v)] == 0 &&
        !(std::abs(angle[static_cast<size_t>(v)] - kTwoPi) <= kFlatAngle))
      return false;
  }
  return true;
}

struct ArapRun {
  LocalGlobalResult lr;
  int flipped = 0;
};

}  // namespace

ArapResult arap_solve(const TriMesh& mesh, const ArapOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message("arap", "max_iterations must be >= 0"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("arap", "energy_tolerance must be >= 0"));
  try {
    check_lscm_input(mesh);
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message("arap", e.what()));
  }
  const auto lscm_start = [&]() {  // validates the mesh and refuses non-discs
    try {
      LscmResult l = lscm_solve(mesh);
      layout_vertex_pieces(l.vertex_piece, l.num_pieces, l.uv);
      return l;
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message("arap", e.what()));
    }
  };
  const int nv = mesh.num_vertices();
  const std::vector<bool> keep = faces_with_area(triangle_areas(mesh));
  ArapStart start = opts.start;
  if (start == ArapStart::Automatic && (opts.max_iterations == 0 || intrinsically_flat(mesh, keep)))
    start = ArapStart::Lscm;

  // From LSCM: its map (its factor freed before the Laplacian's is made, as before the one-factor
  // start). Otherwise LSCM's checks, pieces, pins and right-hand side without its factor.
  LscmResult lscm;
  std::unique_ptr<LscmSolver> pins;
  MatrixX2d pin_uv, b;
  if (start == ArapStart::Lscm) {
    lscm = lscm_start();
  } else {
    try {
      pins = std::make_unique<LscmSolver>(LscmSolver::unfactored(mesh));
    } catch (const InvalidInput& e) {
      throw InvalidInput(error_message("arap", e.what()));
    }
    pin_uv = pins->default_pin_uv();
    b = pins->right_hand_side(pin_uv);
  }
  const std::vector<int>& vertex_piece = pins ? pins->vertex_piece() : lscm.vertex_piece;
  const int num_pieces = pins ? pins->num_pieces() : lscm.num_pieces;

  double total_area = 0;
  LocalGlobalTerms terms = arap_terms(mesh, mesh.F, &total_area);
  // Unknowns: every used vertex but one held vertex per piece (its first LSCM pin).
  std::vector<bool> free(static_cast<size_t>(nv), false);
  for (int v = 0; v < nv; ++v) free[static_cast<size_t>(v)] = vertex_piece[static_cast<size_t>(v)] >= 0;
  for (const auto& p : pins ? pins->farthest_pins() : lscm.pins) free[static_cast<size_t>(p[0])] = false;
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
  const auto failed = [](const LocalGlobalResult& r) {
    return r.stop == LocalGlobalResult::Stop::SolveFailed || r.stop == LocalGlobalResult::Stop::NonFinite;
  };
  // Each start laid out as earlier releases laid out the LSCM start (pieces side by side), so that
  // results from it stay bit-identical: ARAP's energy does not depend on where a piece lies.
  const auto from_lscm = [&](const LscmResult& l) {
    ArapRun run{solver.solve(l.uv, lg), 0};
    if (failed(run.lr)) throw SolverError(error_message("arap", "the global step could not be solved"));
    run.flipped = flipped_triangles(mesh, keep, run.lr.U);
    return run;
  };

  ArapResult res;
  ArapRun run;
  if (start == ArapStart::Lscm) {
    run = from_lscm(lscm);
    res.start = ArapStart::Lscm;
  } else {
    // L z = b with p1's row of b zero: one preconditioned step towards LSCM, then the pins' values.
    MatrixX2d uv = MatrixX2d::Zero(nv, 2);
    bool ok = solver.solve_laplacian(b, uv);
    for (size_t i = 0; i < pins->pinned().size(); ++i)
      uv.row(pins->pinned()[i]) = pin_uv.row(static_cast<Eigen::Index>(i));
    if (ok) {
      layout_vertex_pieces(vertex_piece, num_pieces, uv);
      run.lr = solver.solve(uv, lg);
      ok = !failed(run.lr);
    }
    res.start = ArapStart::OneFactor;
    if (!ok && start == ArapStart::OneFactor)
      throw SolverError(error_message("arap", "the global step could not be solved"));
    if (ok) run.flipped = flipped_triangles(mesh, keep, run.lr.U);
    if (start == ArapStart::Automatic && (!ok || run.flipped > 0)) {
      ArapRun other = from_lscm(lscm_start());  // both factors held at once here
      res.fell_back = true;
      if (!ok || other.flipped < run.flipped ||
          (other.flipped == run.flipped && other.lr.energy.back() <= run.lr.energy.back())) {
        run = std::move(other);
        res.start = ArapStart::Lscm;
      }
    }
  }
  LocalGlobalResult& lr = run.lr;
  res.uv = std::move(lr.U);
  res.piece = pins ? pins->piece() : lscm.piece;
  res.num_pieces = num_pieces;
  for (double E : lr.energy) res.energy.push_back(E * scale);
  res.iterations = lr.iterations;
  res.converged = lr.converged();
  return res;
}

Flattening flatten_arap(const TriMesh& mesh, const ArapOptions& opts) {
  const ArapResult r = arap_solve(mesh, opts);
  char line[160];
  std::snprintf(line, sizeof line, "arap (Liu et al. 2008) from %s: E / area %.4g -> %.4g in %d iterations%s",
                r.start == ArapStart::Lscm ? (r.fell_back ? "lscm (the one-factor start folded)" : "lscm")
                : r.fell_back              ? "one factor (lscm folded as much)"
                                           : "one factor",
                r.energy.front(), r.energy.back(), r.iterations, r.converged ? "" : " (max iterations reached)");
  IdentityHash id;
  id.add(opts.max_iterations).add(opts.energy_tolerance);
  if (opts.start != ArapStart::Automatic) id.add(static_cast<int>(opts.start));  // the default keeps its id
  const std::uint64_t options_id = id.value();
  return vertex_uv_flattening("arap", mesh, r.uv, r.piece, r.num_pieces, options_id, r.iterations, r.converged, {line});
}

Flattening flatten_arap(const SampledGrid& g, const ArapOptions& opts) {
  return weld_grid_flattening(g, flatten_arap(open_grid_mesh(g), opts));
}

}  // namespace unfurl
