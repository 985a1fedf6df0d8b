#include "core/flatten/mesh/lscm.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/flatten/mesh/lscm_solver.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"

namespace unfurl {

namespace {

using Complex = std::complex<double>;

// The corners of triangle f in its plane as complex numbers (triangle_frame.h).
std::array<Complex, 3> local_frame(const TriMesh& m, int f) {
  const std::array<Eigen::Vector2d, 3> p = triangle_local_frame(m, f);
  return {Complex(p[0].x(), p[0].y()), Complex(p[1].x(), p[1].y()), Complex(p[2].x(), p[2].y())};
}

}  // namespace

double lscm_energy(const TriMesh& mesh, const MatrixX2d& uv) {
  check_lscm_input(mesh);
  if (uv.rows() != mesh.V.rows()) {
    throw InvalidInput(error_message("lscm_energy", "uv has " + std::to_string(uv.rows()) + " rows for " +
                                                        std::to_string(mesh.V.rows()) + " vertices"));
  }
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  double e = 0;
  for (int f = 0; f < mesh.num_faces(); ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const std::array<Complex, 3> z = local_frame(mesh, f);
    Complex r = 0;
    for (int k = 0; k < 3; ++k) {
      const int v = mesh.F(f, k);
      r += (z[(k + 2) % 3] - z[(k + 1) % 3]) * Complex(uv(v, 0), uv(v, 1));
    }
    e += std::norm(r) / (2 * area[static_cast<size_t>(f)]);
  }
  return e;
}

LscmResult lscm_solve(const TriMesh& mesh) {
  // The conformal energy as a Hermitian form, factored and solved for the default pins
  // (lscm_solver.h); the same minimiser as the least-squares form's normal equations.
  const LscmSolver solver(mesh);
  return lscm_result(mesh, solver, solver.solve(solver.default_pin_uv()));
}

LscmResult lscm_result(const TriMesh& mesh, const LscmSolver& solver, MatrixX2d uv) {
  const int nf = mesh.num_faces(), nv = mesh.num_vertices(), nc = solver.num_pieces();
  if (uv.rows() != nv || static_cast<Eigen::Index>(solver.vertex_piece().size()) != nv || solver.piece().size() != nf) {
    throw InvalidInput(error_message("lscm", "uv has " + std::to_string(uv.rows()) + " rows and the solver " +
                                                 std::to_string(solver.vertex_piece().size()) + " vertices for " +
                                                 std::to_string(nv) + " vertices"));
  }
  const std::vector<double> area = triangle_areas(mesh);
  const std::vector<bool> keep = faces_with_area(area);
  const Eigen::VectorXi& piece = solver.piece();
  const std::vector<int>& comp = solver.vertex_piece();

  // Scale each piece to its surface area (each in its own frame: layout is the charts').
  std::vector<double> area3(static_cast<size_t>(nc), 0.0), area2(static_cast<size_t>(nc), 0.0);
  for (int f = 0; f < nf; ++f) {
    if (!keep[static_cast<size_t>(f)]) continue;
    const Eigen::Vector2d a = uv.row(mesh.F(f, 0)), b = uv.row(mesh.F(f, 1)), c = uv.row(mesh.F(f, 2));
    const Eigen::Vector2d e = b - a, g = c - a;
    area2[static_cast<size_t>(piece[f])] += 0.5 * (e.x() * g.y() - e.y() * g.x());
    area3[static_cast<size_t>(piece[f])] += area[static_cast<size_t>(f)];
  }
  std::vector<double> scale(static_cast<size_t>(nc));
  for (int c = 0; c < nc; ++c) {
    if (!(area2[static_cast<size_t>(c)] > 0)) {
      throw SolverError(error_message("lscm", "piece " + std::to_string(c) + " has no positive flat area"));
    }
    scale[static_cast<size_t>(c)] = std::sqrt(area3[static_cast<size_t>(c)] / area2[static_cast<size_t>(c)]);
  }
  for (int v = 0; v < nv; ++v) {
    const int c = comp[static_cast<size_t>(v)];
    if (c >= 0) uv.row(v) *= scale[static_cast<size_t>(c)];
  }
  LscmResult r;
  r.uv = std::move(uv);
  r.piece = piece;
  r.vertex_piece = comp;
  r.num_pieces = nc;
  r.pins = solver.farthest_pins();
  r.dropped = solver.dropped();
  return r;
}

Flattening flatten_lscm(const TriMesh& mesh) {
  const LscmResult r = lscm_solve(mesh);
  std::vector<std::string> notes;
  notes.push_back("lscm (Levy et al. 2002): each piece scaled so that its flat area equals its surface area");
  for (int c = 0; c < r.num_pieces; ++c) {
    notes.push_back("lscm piece " + std::to_string(c) + ": vertices " +
                    std::to_string(r.pins[static_cast<size_t>(c)][0]) + " and " +
                    std::to_string(r.pins[static_cast<size_t>(c)][1]) + " pinned");
  }
  if (r.dropped > 0)
    notes.push_back("lscm: " + std::to_string(r.dropped) + " zero-area triangles left out of the energy");
  return vertex_uv_flattening("lscm", mesh, r.uv, r.piece, r.num_pieces, 0, 0, true, std::move(notes));
}

Flattening flatten_lscm(const SampledGrid& g) { return weld_grid_flattening(g, flatten_lscm(open_grid_mesh(g))); }

}  // namespace unfurl
