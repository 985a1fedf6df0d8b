#include "core/flatten/arap.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"
#include "core/flatten/lscm.h"
#include "core/flatten/open_grid.h"
#include "core/flatten/shelf_layout.h"
#include "core/flatten/triangle_frame.h"

namespace unfurl {

namespace {

// One triangle's data: its corners, their plane coordinates and the cotangents of its angles.
struct ArapTriangle {
  std::array<int, 3> v;
  std::array<Eigen::Vector2d, 3> x;
  std::array<double, 3> cot;  // at corner k, weighting the opposite edge (k+1, k+2)
};

double cotangent(const Eigen::Vector2d& e1, const Eigen::Vector2d& e2) {
  return e1.dot(e2) / std::abs(e1.x() * e2.y() - e1.y() * e2.x());
}

// Local step: the best rotation of every triangle; returns E(U) = min_R E(U, R).
double fit_rotations(const std::vector<ArapTriangle>& tris, const MatrixX2d& uv, std::vector<Eigen::Matrix2d>& R) {
  double E = 0;
  for (size_t t = 0; t < tris.size(); ++t) {
    const ArapTriangle& tr = tris[t];
    Eigen::Matrix2d S = Eigen::Matrix2d::Zero();
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const Eigen::Vector2d du = (uv.row(tr.v[a]) - uv.row(tr.v[b])).transpose();
      S += tr.cot[k] * du * (tr.x[a] - tr.x[b]).transpose();
    }
    // argmax_R tr(R^T S) over SO(2): R = rot(theta), theta = atan2(S10 - S01, S00 + S11).
    const double p = S(0, 0) + S(1, 1), q = S(1, 0) - S(0, 1);
    const double r = std::hypot(p, q);
    Eigen::Matrix2d Rt = Eigen::Matrix2d::Identity();
    if (r > 0) Rt << p / r, -q / r, q / r, p / r;
    R[t] = Rt;
    for (int k = 0; k < 3; ++k) {
      const int a = (k + 1) % 3, b = (k + 2) % 3;
      const Eigen::Vector2d du = (uv.row(tr.v[a]) - uv.row(tr.v[b])).transpose();
      E += 0.5 * tr.cot[k] * (du - Rt * (tr.x[a] - tr.x[b])).squaredNorm();
    }
  }
  return E;
}

}  // namespace

ArapResult arap_solve(const TriMesh& mesh, const ArapOptions& opts) {
  if (opts.max_iterations < 0) throw InvalidInput(error_message("arap", "max_iterations must be >= 0"));
  if (!(opts.energy_tolerance >= 0)) throw InvalidInput(error_message("arap", "energy_tolerance must be >= 0"));
  LscmResult start;
  try {
    start = lscm_solve(mesh);  // validates the mesh and refuses non-discs
  } catch (const InvalidInput& e) {
    throw InvalidInput(error_message("arap", e.what()));
  }
  const int nv = mesh.num_vertices(), nf = mesh.num_faces();
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  double total_area = 0;
  std::vector<ArapTriangle> tris;
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    ArapTriangle t;
    t.x = triangle_local_frame(mesh, f);
    for (int k = 0; k < 3; ++k) {
      t.v[static_cast<size_t>(k)] = mesh.F(f, k);
      t.cot[static_cast<size_t>(k)] = cotangent(t.x[static_cast<size_t>((k + 1) % 3)] - t.x[static_cast<size_t>(k)],
                                                t.x[static_cast<size_t>((k + 2) % 3)] - t.x[static_cast<size_t>(k)]);
    }
    tris.push_back(t);
    total_area += area[static_cast<size_t>(f)];
  }

  // Unknowns: every used vertex but one held vertex per piece (its first LSCM pin).
  std::vector<bool> held(static_cast<size_t>(nv), false);
  for (const auto& p : start.pins) held[static_cast<size_t>(p[0])] = true;
  std::vector<int> var(static_cast<size_t>(nv), -1);
  int n = 0;
  for (int v = 0; v < nv; ++v)
    if (start.vertex_piece[static_cast<size_t>(v)] >= 0 && !held[static_cast<size_t>(v)]) var[static_cast<size_t>(v)] = n++;

  // Cotangent Laplacian over the unknowns, factored once.
  std::vector<Eigen::Triplet<double>> trip;
  for (const ArapTriangle& t : tris) {
    for (int k = 0; k < 3; ++k) {
      const int a = t.v[static_cast<size_t>((k + 1) % 3)], b = t.v[static_cast<size_t>((k + 2) % 3)];
      const double w = t.cot[static_cast<size_t>(k)];
      const int ia = var[static_cast<size_t>(a)], ib = var[static_cast<size_t>(b)];
      if (ia >= 0) trip.emplace_back(ia, ia, w);
      if (ib >= 0) trip.emplace_back(ib, ib, w);
      if (ia >= 0 && ib >= 0) {
        trip.emplace_back(ia, ib, -w);
        trip.emplace_back(ib, ia, -w);
      }
    }
  }
  Eigen::SparseMatrix<double> L(n, n);
  L.setFromTriplets(trip.begin(), trip.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  if (n > 0) {
    solver.compute(L);
    if (solver.info() != Eigen::Success) throw SolverError(error_message("arap", "the Laplacian could not be factored"));
  }

  ArapResult res;
  res.uv = start.uv;
  res.piece = start.piece;
  res.num_pieces = start.num_pieces;
  std::vector<Eigen::Matrix2d> R(tris.size());
  const double scale = total_area > 0 ? 1.0 / total_area : 1.0;
  double E = fit_rotations(tris, res.uv, R);
  res.energy.push_back(E * scale);
  const double floor = 1e-24 * std::max(total_area, 1e-300);
  res.converged = opts.max_iterations == 0 || E <= floor;
  for (int it = 1; it <= opts.max_iterations && !res.converged && n > 0; ++it) {
    // Global step: L u = b, b_a = sum over edges (a, b) of cot R_t (x_a - x_b), held vertices on the right.
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(n, 2);
    for (size_t ti = 0; ti < tris.size(); ++ti) {
      const ArapTriangle& t = tris[ti];
      for (int k = 0; k < 3; ++k) {
        const int ka = (k + 1) % 3, kb = (k + 2) % 3;
        const int a = t.v[static_cast<size_t>(ka)], b = t.v[static_cast<size_t>(kb)];
        const double w = t.cot[static_cast<size_t>(k)];
        const Eigen::Vector2d r = w * (R[ti] * (t.x[static_cast<size_t>(ka)] - t.x[static_cast<size_t>(kb)]));
        const int ia = var[static_cast<size_t>(a)], ib = var[static_cast<size_t>(b)];
        if (ia >= 0) {
          rhs.row(ia) += r.transpose();
          if (ib < 0) rhs.row(ia) += w * res.uv.row(b);
        }
        if (ib >= 0) {
          rhs.row(ib) -= r.transpose();
          if (ia < 0) rhs.row(ib) += w * res.uv.row(a);
        }
      }
    }
    const Eigen::MatrixXd x = solver.solve(rhs);
    if (solver.info() != Eigen::Success || !x.allFinite())
      throw SolverError(error_message("arap", "the global step could not be solved"));
    for (int v = 0; v < nv; ++v) {
      const int i = var[static_cast<size_t>(v)];
      if (i >= 0) res.uv.row(v) = x.row(i);
    }
    const double E_prev = E;
    E = fit_rotations(tris, res.uv, R);
    res.energy.push_back(E * scale);
    res.iterations = it;
    if (E <= floor || E_prev - E <= opts.energy_tolerance * E) res.converged = true;
  }

  layout_vertex_pieces(start.vertex_piece, res.num_pieces, res.uv);  // again: ARAP changed their shapes
  return res;
}

Flattening flatten_arap(const TriMesh& mesh, const ArapOptions& opts) {
  ArapResult r = arap_solve(mesh, opts);
  Flattening out = vertex_uv_flattening("arap", mesh, std::move(r.uv), std::move(r.piece), r.num_pieces);
  out.iterations = r.iterations;
  out.converged = r.converged;
  char line[160];
  std::snprintf(line, sizeof line, "arap (Liu et al. 2008) from lscm: E / area %.4g -> %.4g in %d iterations%s",
                r.energy.front(), r.energy.back(), r.iterations, r.converged ? "" : " (max iterations reached)");
  out.notes.push_back(line);
  return out;
}

Flattening flatten_arap(const SampledGrid& g, const ArapOptions& opts) {
  return weld_grid_flattening(g, flatten_arap(open_grid_mesh(g), opts));
}

}  // namespace unfurl
