#include "core/flatten/mesh/mesh_relax.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <unordered_map>

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/relax_step_bound.h"
#include "core/flatten/mesh/triangle_frame.h"

namespace unfurl {

namespace {

// Local rows of the piece's vertices.
struct PieceAdjacency {
  std::unordered_map<int, int> local;
};

PieceAdjacency piece_adjacency(const MeshPiece& piece) {
  PieceAdjacency a;
  for (size_t i = 0; i < piece.vertices.size(); ++i) a.local[piece.vertices[i]] = static_cast<int>(i);
  return a;
}

LocalGlobalTerms mesh_terms(const MeshGraph& g, const MeshPiece& piece, const PieceAdjacency& adj) {
  LocalGlobalTerms s;
  const TriMesh& m = *g.mesh;
  s.group_start.assign(piece.faces.size() + 1, 0);
  for (size_t t = 0; t < piece.faces.size(); ++t) {
    const int f = piece.faces[t];
    const std::array<Eigen::Vector2d, 3> p = triangle_local_frame(m, f);
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector2d e = p[static_cast<size_t>((k + 1) % 3)] - p[static_cast<size_t>(k)];
      const double l = e.norm() > 1e-12 * g.mean_edge ? e.norm() : g.mean_edge;
      s.a.push_back(adj.local.at(m.F(f, (k + 1) % 3)));
      s.b.push_back(adj.local.at(m.F(f, k)));
      s.e.push_back(e);
      s.w.push_back(1.0 / (l * l));
    }
    s.group_start[t + 1] = s.num_terms();
  }
  return s;
}

std::string bound_note(const std::string& reason, double e0, double e1) {
  char line[240];
  std::snprintf(line, sizeof line, " where the fold bound holds it (%s); E %.4g -> %.4g kept",
                reason == "area" ? "a triangle at a tenth of its area" : "its outline about to cross itself", e0, e1);
  return line;
}

std::string energy_note(double e0, double e1) {
  char line[80];
  std::snprintf(line, sizeof line, " (E %.4g -> %.4g)", e0, e1);
  return line;
}

}  // namespace

double mesh_relax_energy(const MeshGraph& g, const MeshPiece& piece) {
  return local_global_energy(mesh_terms(g, piece, piece_adjacency(piece)), piece.P);
}

MeshPiece relax_mesh_piece(const MeshGraph& g, const MeshPiece& piece, const RelaxOptions& opts) {
  if (opts.relaxation == RelaxOptions::Relaxation::Centroid)
    throw InvalidInput(error_message("--relaxation centroid",
                                     "the centroid rule (Bennis 4.2) is a grid stencil with no mesh form; on a mesh "
                                     "relax uses --relaxation energy"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("energy_tolerance", "must be >= 0"));
  if (opts.max_iterations < 0) throw InvalidInput(error_message("max_iterations", "must be >= 0"));
  MeshPiece out = piece;
  out.iterations = 0;
  out.converged = true;
  const int n = static_cast<int>(piece.vertices.size());
  if (opts.max_iterations == 0 || n < 3 || piece.faces.empty()) return out;
  const PieceAdjacency adj = piece_adjacency(piece);
  LocalGlobalTerms terms = mesh_terms(g, piece, adj);
  const double floor = static_cast<double>(terms.num_terms()) * 1e-18;
  std::vector<bool> free(static_cast<size_t>(n), true);
  int pin = 0;
  const int mid = piece.curve[piece.curve.size() / 2];
  if (auto it = adj.local.find(mid); it != adj.local.end()) pin = it->second;
  free[static_cast<size_t>(pin)] = false;
  std::optional<LocalGlobalSolver> solver(std::in_place, std::move(terms), n, free);
  if (!solver->factored()) {
    out.converged = false;
    out.notes.push_back("energy relaxation: the Laplacian could not be factored (piece not connected)");
    return out;
  }
  LocalGlobalOptions lg;
  lg.max_iterations = opts.max_iterations;
  lg.energy_tolerance = opts.energy_tolerance;
  lg.energy_floor = floor;
  lg.restart_on_reject = false;
  // The faces and 3D areas of the fold bound, if the relaxation needs it.
  std::vector<std::array<int, 3>> corners(piece.faces.size());
  std::vector<double> area3d(piece.faces.size());
  for (size_t t = 0; t < piece.faces.size(); ++t) {
    for (int j = 0; j < 3; ++j) corners[t][static_cast<size_t>(j)] = adj.local.at(g.mesh->F(piece.faces[t], j));
    const std::array<Eigen::Vector2d, 3> q = triangle_local_frame(*g.mesh, piece.faces[t]);
    const Eigen::Vector2d u = q[1] - q[0], v = q[2] - q[0];
    area3d[t] = 0.5 * std::abs(u.x() * v.y() - u.y() * v.x());
  }
  lg.before_iterate = [&](int) { check_cancel(opts.progress, "relax energy"); };
  std::vector<std::pair<int, MatrixX2d>> checkpoints;  // iterates 1, 2, 4, 8, ...
  lg.on_iterate = [&](int it, const MatrixX2d& U, double) {
    if ((it & (it - 1)) == 0) checkpoints.push_back({it, U});
  };
  auto non_finite = [&](const LocalGlobalResult& lr) {
    if (lr.stop != LocalGlobalResult::Stop::NonFinite && lr.stop != LocalGlobalResult::Stop::SolveFailed) return false;
    out.converged = false;
    out.diverged = true;
    out.notes.push_back("energy relaxation: non-finite at iteration " + std::to_string(lr.iterations + 1) +
                        "; the development is kept");
    return true;
  };
  // The relaxed points are kept only if the piece stays flip-free and free of self-overlap.
  TriMesh cm;
  cm.V.resize(n, 3);
  for (int i = 0; i < n; ++i) cm.V.row(i) = g.mesh->V.row(piece.vertices[static_cast<size_t>(i)]);
  cm.F.resize(static_cast<Eigen::Index>(piece.faces.size()), 3);
  for (size_t k = 0; k < piece.faces.size(); ++k)
    for (int j = 0; j < 3; ++j) cm.F(static_cast<Eigen::Index>(k), j) = adj.local.at(g.mesh->F(piece.faces[k], j));
  cm.FUV = cm.F;
  std::string fold_text;  // what the last folds() call found, e.g. "overlaps itself (2 outline crossings)"
  auto folds = [&](const MatrixX2d& U) {
    cm.UV = U;
    long long bad = 0;
    fold_text.clear();
    for (const Problem& p : check_flattening(single_chart_flattening("relax", cm, true)))
      if (p.kind == Problem::Kind::Flipped || p.kind == Problem::Kind::Degenerate ||
          p.kind == Problem::Kind::SelfOverlap || p.kind == Problem::Kind::NonFinite) {
        bad += std::max(1LL, p.count);
        fold_text += (fold_text.empty() ? "" : ", ") + p.what;
      }
    return bad;
  };
  auto max_iterations_note = [&](const LocalGlobalResult& lr) {
    if (lr.stop == LocalGlobalResult::Stop::MaxIterations)
      out.notes.push_back("energy relaxation: max iterations reached (" + std::to_string(lr.iterations) + ")");
  };
  // First the free relaxation: its minimum, where that does not fold the piece.
  const LocalGlobalResult lr = solver->solve(piece.P, lg);
  if (non_finite(lr)) return out;
  const long long bad = folds(lr.U);
  if (bad == 0) {
    out.P = lr.U;
    out.iterations = lr.iterations;
    out.converged = lr.converged();
    max_iterations_note(lr);
    return out;
  }
  // It folds: again with every step held by the fold bound (relax_step_bound.h: no step flips a face
  // or pulls the outline across itself), so the relaxation keeps what it gained up to the fold instead
  // of falling back to an early iterate. The held run starts from the free run's last fold-free
  // checkpoint (iterate 1, 2, 4, ...; else the development): up to there the bound would not have
  // held a step, so the iterations before it need not be run again. The area floors stay the
  // development's.
  std::string folded = "energy relaxation: its minimum folds the piece (at iteration " + std::to_string(lr.iterations) +
                       " it " + fold_text + ")";
  const double e_start = lr.energy.front();
  int done = 0;  // iterations before the current held run: the free run's up to its start, then the held runs'
  MatrixX2d start = piece.P;
  for (auto it = checkpoints.rbegin(); it != checkpoints.rend(); ++it)
    if (folds(it->second) == 0) {
      done = it->first;
      start = std::move(it->second);
      break;
    }
  folded += done > 0 ? "; held from iterate " + std::to_string(done) + ", its last fold-free one"
                     : std::string("; held from the development");
  RelaxStepBound bound(corners, area3d, piece.P);
  lg.step_bound = [&bound](const MatrixX2d& U, const MatrixX2d& U_try) { return bound(U, U_try); };
  checkpoints.clear();
  if (done > 0) checkpoints.push_back({done, start});
  lg.on_iterate = [&](int it, const MatrixX2d& U, double) {
    if ((it & (it - 1)) == 0) checkpoints.push_back({done + it, U});
  };
  lg.max_iterations = opts.max_iterations - done;
  LocalGlobalResult held = solver->solve(start, lg);
  // Where the outline is about to meet itself, the ends of the two segments in contact are held
  // where they are (fixed points of a new factorisation) and the relaxation goes on from there; where
  // a triangle is at its area floor, its three corners are held so (it can shrink no further): an
  // active set of contacts, until a whole step meets the stopping rule, the iteration budget is
  // spent, or kMaxContacts contacts are held.
  std::vector<bool> held_free = free;
  int contacts = 0, outline_contacts = 0;
  std::optional<LocalGlobalTerms> contact_terms;  // the first factor is released before the first contact's
  while (held.stop == LocalGlobalResult::Stop::Converged && held.last_bounded && contacts < kMaxContacts) {
    const std::string reason = bound.last_reason();
    if (reason != "outline" && reason != "area") break;
    bool added = false;
    for (const int v : bound.last_contact())
      if (v >= 0 && v < n && held_free[static_cast<size_t>(v)]) {
        held_free[static_cast<size_t>(v)] = false;
        added = true;
      }
    done += held.iterations;
    if (!added || done >= opts.max_iterations) break;
    if (!contact_terms) {
      contact_terms = solver->terms();
      solver.reset();
    }
    const LocalGlobalSolver contact(*contact_terms, n, held_free);
    if (!contact.factored()) break;
    ++contacts;
    outline_contacts += reason == "outline";
    lg.max_iterations = opts.max_iterations - done;
    const MatrixX2d from = held.U;
    held = contact.solve(from, lg);
    if (non_finite(held)) return out;
  }
  const int total = done + held.iterations;
  if (const long long still = folds(held.U); still > 0) {
    // The bound checks the outline at the ends of steps only: a step can still carry it across.
    out.iterations = 0;
    out.converged = false;
    for (auto it = checkpoints.rbegin(); it != checkpoints.rend(); ++it)
      if (it->first < total && folds(it->second) == 0) {
        out.P = it->second;
        out.iterations = it->first;
        break;
      }
    out.notes.push_back(folded + "; held by the fold bound it still folds (" + fold_text + "); " +
                        (out.iterations > 0 ? "iterate " + std::to_string(out.iterations) + ", the last fold-free one,"
                                            : std::string("the development")) +
                        " is kept");
    return out;
  }
  out.P = held.U;
  out.iterations = total;
  out.converged = held.converged() && !held.last_bounded;
  std::string held_at;
  if (outline_contacts > 0)
    held_at +=
        "; " + std::to_string(outline_contacts) + " contact(s) of the outline with itself held (their vertices fixed)";
  if (contacts > outline_contacts)
    held_at += "; " + std::to_string(contacts - outline_contacts) +
               " triangle(s) at a tenth of their area held (their corners fixed)";
  if (held.stop == LocalGlobalResult::Stop::MaxIterations)
    out.notes.push_back(folded + held_at + "; relaxed under the fold bound, it reached max iterations (" +
                        std::to_string(opts.max_iterations) + ")" + energy_note(e_start, held.energy.back()));
  else if (!out.converged)
    out.notes.push_back(folded + held_at + "; stopped at iteration " + std::to_string(total) +
                        bound_note(bound.last_reason(), e_start, held.energy.back()));
  else
    out.notes.push_back(folded + held_at + "; relaxed under the fold bound, it met its stopping rule without folding" +
                        energy_note(e_start, held.energy.back()));
  return out;
}

}  // namespace unfurl
