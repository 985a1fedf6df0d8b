#include "core/flatten/mesh/lae.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/energy/flip_free_newton.h"
#include "core/flatten/energy/fold_barrier.h"
#include "core/flatten/energy/length_area_energy.h"
#include "core/flatten/energy/length_area_hessian.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/tutte_embedding.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"

namespace unfurl {

namespace {

// One piece as its own mesh: its vertices (ascending source index) and faces.
struct PieceMesh {
  TriMesh mesh;
  std::vector<int> source;  // local vertex -> vertex of the whole mesh
};

std::vector<PieceMesh> split_pieces(const TriMesh& mesh, const Eigen::VectorXi& piece, int num_pieces) {
  std::vector<PieceMesh> out(static_cast<size_t>(num_pieces));
  std::vector<std::vector<int>> faces(static_cast<size_t>(num_pieces));
  for (int f = 0; f < mesh.num_faces(); ++f) faces[static_cast<size_t>(piece[f])].push_back(f);
  std::vector<int> local(static_cast<size_t>(mesh.num_vertices()), -1);
  for (int k = 0; k < num_pieces; ++k) {
    PieceMesh& p = out[static_cast<size_t>(k)];
    for (int f : faces[static_cast<size_t>(k)])
      for (int j = 0; j < 3; ++j) local[static_cast<size_t>(mesh.F(f, j))] = 0;
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (local[static_cast<size_t>(v)] == 0) {
        local[static_cast<size_t>(v)] = static_cast<int>(p.source.size());
        p.source.push_back(v);
      }
    p.mesh.V.resize(static_cast<Eigen::Index>(p.source.size()), 3);
    for (size_t l = 0; l < p.source.size(); ++l) p.mesh.V.row(static_cast<Eigen::Index>(l)) = mesh.V.row(p.source[l]);
    p.mesh.F.resize(static_cast<Eigen::Index>(faces[static_cast<size_t>(k)].size()), 3);
    for (size_t i = 0; i < faces[static_cast<size_t>(k)].size(); ++i)
      for (int j = 0; j < 3; ++j)
        p.mesh.F(static_cast<Eigen::Index>(i), j) =
            local[static_cast<size_t>(mesh.F(faces[static_cast<size_t>(k)][i], j))];
    for (int v : p.source) local[static_cast<size_t>(v)] = -1;
  }
  return out;
}

bool all_positive(const MatrixX3i& F, const MatrixX2d& U) { return (signed_double_areas(F, U).array() > 0).all(); }

// The relative decrease of E + B per accepted step below which the Newton model turns exact.
constexpr double kExactFrom = 1e-4;

}  // namespace

LaeResult lae_solve(const TriMesh& mesh, const LaeOptions& opts) {
  if (!(opts.alpha > 0 && opts.alpha <= 1)) throw InvalidInput(error_message("lae", "alpha must be in (0, 1]"));
  if (opts.max_iterations < 0) throw InvalidInput(error_message("lae", "max_iterations must be >= 0"));
  if (!(opts.tolerance >= 0)) throw InvalidInput(error_message("lae", "tolerance must be >= 0"));
  LscmResult lscm;
  try {
    lscm = lscm_solve(mesh);  // validates the mesh, finds the pieces and refuses non-discs
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message("lae", e.what()));
  }
  LaeResult res;
  res.uv = MatrixX2d::Zero(mesh.num_vertices(), 2);
  res.piece = lscm.piece;
  res.num_pieces = lscm.num_pieces;
  res.converged = true;
  const std::vector<PieceMesh> pieces = split_pieces(mesh, lscm.piece, lscm.num_pieces);
  for (size_t k = 0; k < pieces.size(); ++k) {
    const PieceMesh& p = pieces[k];
    const LengthAreaEnergy E(p.mesh, opts.alpha);
    const double area = std::max(E.surface_area(), 1e-300);
    MatrixX2d start;
    std::string start_name = "tutte";
    MatrixX2d lscm_uv(static_cast<Eigen::Index>(p.source.size()), 2);
    for (size_t l = 0; l < p.source.size(); ++l) lscm_uv.row(static_cast<Eigen::Index>(l)) = lscm.uv.row(p.source[l]);
    const bool lscm_ok = all_positive(E.faces(), lscm_uv);
    if (opts.start == LaeOptions::Start::Lscm && lscm_ok) {
      start = lscm_uv;
      start_name = "lscm";
    } else {
      MatrixX2d tutte;
      try {
        tutte = tutte_embedding(p.mesh);
      } catch (const InvalidInput& e) {
        throw InvalidInput(error_message("lae", e.what()));
      }
      if (!all_positive(E.faces(), tutte))
        throw SolverError(error_message(
            "lae", "piece " + std::to_string(k) + ": the Tutte embedding has a flipped or degenerate triangle"));
      start = std::move(tutte);
      if (opts.start == LaeOptions::Start::Automatic && lscm_ok && E.value(lscm_uv) < E.value(start)) {
        start = lscm_uv;
        start_name = "lscm";
      }
    }
    if (opts.start == LaeOptions::Start::Lscm && !lscm_ok) start_name = "tutte (lscm flips)";
    FlipFreeNewtonOptions no;
    no.max_iterations = opts.max_iterations;
    no.tolerance = opts.tolerance;
    no.energy_floor = 1e-18 * area;
    no.progress = opts.progress;
    const FoldBarrier barrier{E.faces(), E.face_area2()};
    const LengthAreaHessian hessian(E);
    // The model: projected until an accepted step lowers E + B by less than kExactFrom of it, exact
    // from then on (the minimiser asks for H at the start and at each accepted iterate only).
    double previous = std::numeric_limits<double>::infinity();
    int hessians = 0, exact_from = -1;
    const FlipFreeMinimiserResult r = minimise_flip_free_newton(
        [&](const MatrixX2d& U, MatrixX2d* G, Eigen::SparseMatrix<double>* H) {
          const double e = (G ? E.value_and_gradient(U, *G) : E.value(U)) + barrier.value(U, G);
          if (H) {
            if (exact_from < 0 && previous - e < kExactFrom * e) exact_from = hessians;
            previous = e;
            ++hessians;
            hessian.assemble(
                U, barrier.x0, barrier.shape,
                exact_from >= 0 ? LengthAreaHessian::Curvature::Exact : LengthAreaHessian::Curvature::Projected, *H);
          }
          return e;
        },
        E.faces(), std::move(start), no);
    for (size_t l = 0; l < p.source.size(); ++l) res.uv.row(p.source[l]) = r.U.row(static_cast<Eigen::Index>(l));
    res.start.push_back(start_name);
    std::vector<double> e;
    for (double x : r.energy) e.push_back(x / area);
    res.energy.push_back(std::move(e));
    res.iterations = std::max(res.iterations, r.iterations);
    res.converged = res.converged && r.converged();
    res.capped_steps += r.capped_steps;
    res.factorizations += r.factorizations;
    res.piece_iterations.push_back(r.iterations);
    res.piece_converged.push_back(r.converged());
    res.piece_held.push_back(barrier.held(r.U));
    res.piece_exact_from.push_back(exact_from);
    res.held += res.piece_held.back();
  }
  if (opts.progress) opts.progress->fraction = 1.0;
  return res;
}

Flattening flatten_lae(const TriMesh& mesh, const LaeOptions& opts) {
  const LaeResult r = lae_solve(mesh, opts);
  char line[320];
  std::snprintf(
      line, sizeof line,
      "lae (Azariadis and Sapidis 2005, eq. 38, a = %g): %d Newton iterations (Gauss-Newton, then exact) at most "
      "per piece%s, "
      "%d factorisations, %d steps cut short of a flip, %d triangle(s) held by the fold barrier (under a "
      "tenth of their area)",
      opts.alpha, r.iterations, r.converged ? "" : " (not converged)", r.factorizations, r.capped_steps, r.held);
  const std::uint64_t options_id = IdentityHash()
                                       .add(opts.alpha)
                                       .add(opts.max_iterations)
                                       .add(opts.tolerance)
                                       .add(static_cast<int>(opts.start))
                                       .value();
  Flattening f =
      vertex_uv_flattening("lae", mesh, r.uv, r.piece, r.num_pieces, options_id, r.iterations, r.converged, {line});
  // Each chart is piece k (vertex_uv_flattening keeps the piece order): its own figures.
  for (size_t k = 0; k < f.charts.size() && k < r.energy.size(); ++k) {
    ChartFigures& fig = f.charts[k].figures;
    fig.iterations = r.piece_iterations[k];
    fig.converged = r.piece_converged[k];
    char exact[64] = "";
    if (r.piece_exact_from[k] >= 0)
      std::snprintf(exact, sizeof exact, ", exact Hessian from iteration %d", r.piece_exact_from[k]);
    std::snprintf(line, sizeof line, "lae from %s: E / area %.4g -> %.4g in %d iterations%s, %d held%s",
                  r.start[k].c_str(), r.energy[k].front(), r.energy[k].back(), r.piece_iterations[k],
                  r.piece_converged[k] ? "" : " (not converged)", r.piece_held[k], exact);
    fig.notes.emplace_back(line);
  }
  return f;
}

Flattening flatten_lae(const SampledGrid& g, const LaeOptions& opts) {
  return weld_grid_flattening(g, flatten_lae(open_grid_mesh(g), opts));
}

}  // namespace unfurl
