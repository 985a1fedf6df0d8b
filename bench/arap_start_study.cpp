// ARAP without its LSCM start (issue 13, part 6; bench/README.md, "Fourth pass"): arap_solve as it
// is (LSCM start: its own complex factor, then ARAP's real one), against ARAP from a start solved with
// ARAP's real factor alone. The start: the LSCM system H_ff z_f = -H_fp z_p (lscm_solver.h; pins
// p0, p1 the farthest boundary pair) by K steps of conjugate gradients preconditioned with Re H over
// ARAP's unknowns (every used vertex but p0: ARAP's own cotangent Laplacian, up to a factor), the p1
// entry held at 0 in the preconditioner; K = 0 is one preconditioner solve of the right-hand side.
// Times are process CPU; each start's "factor" is LocalGlobalSolver's, the one factor a combined
// method would keep (the study factors Re H a second time for its own use, not counted). One piece
// only (the first piece's pins): a mesh that LSCM splits into several pieces is out of its scope.
// usage: unfurl_arap_start_study MESH_FILE|N [K]   (N: the opened hemisphere of N x N samples)
#include <Eigen/CholmodSupport>
#include <chrono>
#include <complex>
#include <cstdio>
#include <ctime>
#include <string>

#include "core/flatten/energy/local_global.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/lscm.h"
#include "core/flatten/mesh/lscm_solver.h"
#include "core/flatten/mesh/open_grid.h"
#include "core/flatten/mesh/triangle_frame.h"
#include "core/io/mesh_file.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"

using namespace unfurl;
using cd = std::complex<double>;
static double cpu() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

int flips(const TriMesh& m, const MatrixX2d& uv) {
  int n = 0;
  const std::vector<double> area = triangle_areas(m);
  const std::vector<bool> keep = faces_with_area(area);
  for (int f = 0; f < m.num_faces(); ++f) {
    if (!keep[f]) continue;
    Eigen::Vector2d a = uv.row(m.F(f, 0)), b = uv.row(m.F(f, 1)), c = uv.row(m.F(f, 2));
    double s = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    n += s <= 0;
  }
  return n;
}

int main(int argc, char** argv) {
  const std::string arg = argc > 1 ? argv[1] : "225";
  const TriMesh m =
      std::isdigit(static_cast<unsigned char>(arg[0]))
          ? open_grid_mesh(sample_grid(*make_builtin_surface("hemisphere"), std::stoi(arg), std::stoi(arg)))
          : read_mesh(arg);
  const int nv = m.num_vertices();
  double t0 = cpu();
  ArapResult ref = arap_solve(m);
  double t_ref = cpu() - t0;
  std::printf("faces %d  reference arap: %.3f s CPU, E %.6f -> %.6f, %d it, flips %d\n", m.num_faces(), t_ref,
              ref.energy.front(), ref.energy.back(), ref.iterations, flips(m, ref.uv));
  // The LSCM form and pins.
  t0 = cpu();
  const LscmSolver ls(m);
  const int p0 = ls.farthest_pins()[0][0], p1 = ls.farthest_pins()[0][1];
  const MatrixX2d pin_uv = ls.default_pin_uv();
  double t_ls = cpu() - t0;
  const Eigen::SparseMatrix<cd> H = lscm_energy_form(m);
  // free for ARAP: used vertices but p0; for LSCM: also not p1
  std::vector<int> va(nv, -1);
  int na = 0;
  for (int v = 0; v < nv; ++v)
    if (ls.vertex_piece()[v] >= 0 && v != p0) va[v] = na++;
  // ARAP's matrix: Re H over ARAP's free set (the cotangent Laplacian, times 2)
  std::vector<Eigen::Triplet<double>> tr;
  for (int k = 0; k < H.outerSize(); ++k)
    for (Eigen::SparseMatrix<cd>::InnerIterator it(H, k); it; ++it)
      if (va[it.row()] >= 0 && va[it.col()] >= 0) tr.emplace_back(va[it.row()], va[it.col()], it.value().real());
  Eigen::SparseMatrix<double> L(na, na);
  L.setFromTriplets(tr.begin(), tr.end());
  t0 = cpu();
  Eigen::CholmodDecomposition<Eigen::SparseMatrix<double>, Eigen::Lower> fac;
  fac.setMode(Eigen::CholmodSupernodalLLt);
  fac.compute(L);
  double t_fac = cpu() - t0;
  std::printf("LscmSolver build %.3f s; real factor %.3f s info %d\n", t_ls, t_fac, int(fac.info()));
  // LSCM system on va minus p1: H_ff z = -H_fp z_p. Work in va space, with the p1 entry constrained.
  const int i1 = va[p1];
  cd z0(pin_uv(0, 0), pin_uv(0, 1)), z1(pin_uv(1, 0), pin_uv(1, 1));
  // rhs b = -(H_{f,p0} z0 + H_{f,p1} z1), on va rows except i1
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(na);
  Eigen::SparseMatrix<cd> Hc(na, na);
  {
    std::vector<Eigen::Triplet<cd>> t;
    for (int k = 0; k < H.outerSize(); ++k)
      for (Eigen::SparseMatrix<cd>::InnerIterator it(H, k); it; ++it) {
        const int r = it.row(), c = it.col();
        if (va[r] < 0 || r == p1) continue;
        if (c == p0)
          b[va[r]] -= it.value() * z0;
        else if (c == p1)
          b[va[r]] -= it.value() * z1;
        else if (va[c] >= 0)
          t.emplace_back(va[r], va[c], it.value());
      }
    Hc.setFromTriplets(t.begin(), t.end());
  }
  auto precond = [&](const Eigen::VectorXcd& r) {
    Eigen::VectorXcd rr = r;
    rr[i1] = 0;
    Eigen::VectorXd re = fac.solve(Eigen::VectorXd(rr.real())), im = fac.solve(Eigen::VectorXd(rr.imag()));
    Eigen::VectorXcd z(na);
    z.real() = re;
    z.imag() = im;
    z[i1] = 0;
    return z;
  };
  std::vector<int> Ks = {0, 2, 5};
  if (argc > 2) Ks = {std::atoi(argv[2])};
  for (int K : Ks) {
    t0 = cpu();
    Eigen::VectorXcd x = Eigen::VectorXcd::Zero(na);  // z_f; x[i1] stays 0 (the pin is set after)
    Eigen::VectorXcd r = b - Hc * x;
    r[i1] = 0;
    Eigen::VectorXcd z = precond(r), p = z;
    cd rz = r.dot(z);
    for (int k = 0; k < K; ++k) {
      Eigen::VectorXcd Ap = Hc * p;
      Ap[i1] = 0;
      const cd alpha = rz / p.dot(Ap);
      x += alpha * p;
      r -= alpha * Ap;
      z = precond(r);
      const cd rz2 = r.dot(z);
      p = z + (rz2 / rz) * p;
      rz = rz2;
    }
    if (K == 0) x = precond(b);
    MatrixX2d uv = MatrixX2d::Zero(nv, 2);
    for (int v = 0; v < nv; ++v)
      if (va[v] >= 0) uv.row(v) << x[va[v]].real(), x[va[v]].imag();
    uv.row(p0) << z0.real(), z0.imag();
    uv.row(p1) << z1.real(), z1.imag();
    double t_cg = cpu() - t0;
    // ARAP from it
    t0 = cpu();  // the terms and the factor
    double area = 0;
    LocalGlobalTerms terms = arap_terms(m, m.F, &area);
    std::vector<bool> fr(nv, false);
    for (int v = 0; v < nv; ++v) fr[v] = ls.vertex_piece()[v] >= 0 && v != p0;
    const LocalGlobalSolver solver(std::move(terms), nv, fr);
    double t_sf = cpu() - t0;
    t0 = cpu();
    LocalGlobalOptions lg;
    lg.max_iterations = 1000;
    lg.energy_tolerance = 1e-6;
    lg.energy_floor = 2 * 1e-24 * area;
    LocalGlobalResult lr = solver.solve(uv, lg);
    double t_it = cpu() - t0;
    std::printf(
        "K %2d: cg %.3f s, start flips %d; arap terms + factor %.3f s iterations %.3f s (%d it): E %.6f -> %.6f flips "
        "%d%s\n",
        K, t_cg, flips(m, uv), t_sf, t_it, lr.iterations, lr.energy.front() * 0.5 / area, lr.energy.back() * 0.5 / area,
        flips(m, lr.U), solver.factored() ? "" : " (not factored)");
  }
}
