#include "core/flatten/mesh/flip_free.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/energy/flip_free_step.h"
#include "core/flatten/energy/sparse_psd_solver.h"
#include "core/flatten/energy/symmetric_dirichlet.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/tutte_embedding.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"

namespace unfurl {

namespace {

const char* const kWhere = "flipfree";

bool has_flip(const MatrixX3i& F, const MatrixX2d& U) {
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector2d e = U.row(F(f, 1)) - U.row(F(f, 0)), g = U.row(F(f, 2)) - U.row(F(f, 0));
    if (!(e.x() * g.y() - e.y() * g.x() > 0)) return true;
  }
  return false;
}

}  // namespace

FlipFreeResult flip_free_solve(const TriMesh& disc, const FlipFreeOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message(kWhere, "max_iterations must be >= 0"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message(kWhere, "energy_tolerance must be >= 0"));
  MatrixX2d U;
  try {
    U = tutte_embedding(disc, {.weights = opts.start});
    if (has_flip(disc.F, U) && opts.start != TutteWeights::uniform)
      U = tutte_embedding(disc, {.weights = TutteWeights::uniform});
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message(kWhere, e.what()));
  }
  if (has_flip(disc.F, U)) {
    throw SolverError(error_message(kWhere, "the Tutte start has a degenerate triangle in floating point"));
  }
  const SymmetricDirichletEnergy energy(disc);
  const double area = energy.surface_area();
  if (!(area > 0)) throw InvalidInput(error_message(kWhere, "no face has area"));

  U *= energy.best_scale(U);  // the circle's size that E likes best (keeps every triangle as it is)
  FlipFreeResult res;
  res.faces_left_out = energy.faces_left_out();
  double E = energy.value(U);
  res.energy.push_back(E / area);
  if (opts.progress) opts.progress->fraction = 0.1;

  const Eigen::Index n = 2 * U.rows();
  MatrixX2d G, P(U.rows(), 2);
  Eigen::SparseMatrix<double> H;
  SparsePsdSolver solver;
  // A small multiple of the identity keeps the system definite: translations (and, where the
  // clamping removed them, rotations) are null directions of the projected Hessian.
  bool analyzed = false;
  double last_drop = 0;  // E's decrease in the previous step (0 before the first)
  int calm = 0;          // steps in a row within the tolerance
  for (int it = 0; it < opts.max_iterations; ++it) {
    check_cancel(opts.progress, kWhere);
    energy.derivatives(U, G, H);
    if (!analyzed) {
      solver.analyze(H);  // the pattern never changes
      analyzed = true;
    }
    const Eigen::Map<const Eigen::VectorXd> g(G.data(), n);
    Eigen::Map<Eigen::VectorXd> p(P.data(), n);
    const double mean_diag = mean_diagonal(H);
    bool solved = false;
    Eigen::VectorXd x;
    for (double eps = 1e-10; eps < 1e-1 && !solved; eps *= 100)
      solved = solver.factorize(H, eps * mean_diag) && solver.solve(-g, x);
    if (solved) p = x;
    if (!solved) throw SolverError(error_message(kWhere, "the Newton system could not be factored"));
    double slope = g.dot(p);
    if (!(slope < 0)) {  // not a descent direction in floating point: take the gradient
      p = -g;
      slope = -g.squaredNorm();
    }
    if (slope == 0) {
      res.converged = true;
      break;
    }
    // Below the flip-free bound, then Armijo backtracking (E is +inf on a flipped triangle anyway).
    // Far from the minimum the projected Hessian is stiffer than E (the clamped twist), and a full
    // step is accepted with room left below the bound: then longer steps are tried while E falls.
    const double bound = 0.8 * max_flip_free_step(disc.F, U, P);
    double alpha = std::min(1.0, bound);
    double E_new = E;
    MatrixX2d U_new;
    bool accepted = false;
    for (int k = 0; k < 60 && alpha > 0; ++k, alpha *= 0.5) {
      U_new = U + alpha * P;
      E_new = energy.value(U_new);
      if (E_new <= E + 1e-4 * alpha * slope) {
        accepted = true;
        break;
      }
    }
    for (int k = 0; k < 8 && accepted && alpha >= 1 && 2 * alpha < bound && opts.extrapolate; ++k) {
      MatrixX2d U_long = U + 2 * alpha * P;
      const double E_long = energy.value(U_long);
      if (!(E_long < E_new)) break;
      alpha *= 2;
      U_new = std::move(U_long);
      E_new = E_long;
    }
    if (!accepted || !(E_new < E)) {  // no step lowers E: a minimum up to rounding, if E is flat here
      res.converged = -slope <= 1e-9 * E;
      break;
    }
    U = std::move(U_new);
    const double drop = E - E_new;
    E = E_new;
    res.energy.push_back(E / area);
    res.iterations = it + 1;
    if (opts.progress) opts.progress->fraction = 0.1 + 0.9 * (it + 1) / opts.max_iterations;
    // The decreases still to come as a geometric series of ratio r (linear convergence): r / (1 - r) d;
    // none is estimated (infinite) after the first step or where the decreases do not shrink.
    const double r = last_drop > 0 ? drop / last_drop : 1;
    const double rest = r < 1 ? drop * r / (1 - r) : std::numeric_limits<double>::infinity();
    last_drop = drop;
    calm = std::max(drop, rest) <= opts.energy_tolerance * (E - 4 * area) ? calm + 1 : 0;
    if (calm == 2) {
      res.converged = true;
      break;
    }
  }
  if (opts.max_iterations == 0) res.converged = true;
  res.uv = std::move(U);
  return res;
}

Flattening flatten_flipfree(const TriMesh& disc, const FlipFreeOptions& opts) {
  const FlipFreeResult r = flip_free_solve(disc, opts);
  std::vector<std::string> notes;
  char line[200];
  std::snprintf(line, sizeof line,
                "flipfree: symmetric Dirichlet (Smith and Schaefer 2015) by projected Newton from Tutte, E / area "
                "%.6g -> %.6g (4 = isometry) in %d iterations%s",
                r.energy.front(), r.energy.back(), r.iterations, r.converged ? "" : " (max iterations reached)");
  notes.emplace_back(line);
  if (r.faces_left_out > 0) {
    notes.push_back("flipfree: " + std::to_string(r.faces_left_out) +
                    " zero-area triangles left out of the energy (kept unflipped)");
  }
  const std::uint64_t options_id = IdentityHash().add(opts.max_iterations).add(opts.energy_tolerance).value();
  const Eigen::VectorXi piece = Eigen::VectorXi::Zero(disc.num_faces());
  return vertex_uv_flattening("flipfree", disc, r.uv, piece, 1, options_id, r.iterations, r.converged,
                              std::move(notes));
}

Flattening flatten_flipfree(const SampledGrid& g, const FlipFreeOptions& opts) {
  return weld_grid_flattening(g, flatten_flipfree(open_grid_mesh(g), opts));
}

}  // namespace unfurl
