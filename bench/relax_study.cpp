// Relaxation study (issue 3): prints the markdown table of bench/README.md, section "Relaxation
// study (issue 3)". Usage: relax_study [max_latitude ...] (default 60 85). Each case develops the
// whole hemisphere grid with the section 4.1 development (Bennis et al. 1991) around the
// central meridian or the equator, then relaxes it (section 4.2) with each update rule under the
// paper's stopping rule (variation threshold 1e-3), and again for 200 iterations without stopping
// rule or divergence test; and with the energy relaxation of relax_energy.h.
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/energy/relax_energy.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/relax.h"
#include "core/surface/builtin_surfaces.h"

namespace {

using namespace unfurl;

struct Figures {
  double dsp = 0, edge = 0, conformal = 0, area = 0;
};

Figures figures(const SampledGrid& g, const GridPiece& p) {
  const DistortionSummary s = summarize_distortion(piece_mesh(g, p));
  return {mean_dispersion(g, p), s.edge_length_error.mean, s.conformal.mean, s.area.mean};
}

// RMS distance between two flattenings of the same grid points after the best proper rigid motion.
double rigid_rms(const MatrixX2d& A, const MatrixX2d& B) {
  const Eigen::RowVector2d ca = A.colwise().mean(), cb = B.colwise().mean();
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  // R maximises sum_k a_k . (R b_k) = tr(R^T H), H = sum_k a_k b_k^T (the local step of relax_energy).
  for (Eigen::Index k = 0; k < A.rows(); ++k) H += (A.row(k) - ca).transpose() * (B.row(k) - cb);
  const double a = H(0, 0) + H(1, 1), b = H(1, 0) - H(0, 1), r = std::hypot(a, b);
  Eigen::Matrix2d R = Eigen::Matrix2d::Identity();
  if (r > 0) R << a / r, -b / r, b / r, a / r;
  double sum = 0;
  for (Eigen::Index k = 0; k < A.rows(); ++k)
    sum += ((R * (B.row(k) - cb).transpose()) - (A.row(k) - ca).transpose()).squaredNorm();
  return std::sqrt(sum / static_cast<double>(A.rows()));
}

const char* rule_name(RelaxOptions::Update u) {
  switch (u) {
    case RelaxOptions::Update::Jacobi:
      return "Jacobi";
    case RelaxOptions::Update::Damped:
      return "damped 0.5";
    case RelaxOptions::Update::GaussSeidel:
      return "Gauss-Seidel";
  }
  return "?";
}

}  // namespace

struct Case {
  GridPiece dev, geo, energy;
  std::vector<GridPiece> relaxed;  // paper rule, per update rule
};

int main(int argc, char** argv) {
  std::vector<double> lats;
  for (int a = 1; a < argc; ++a) lats.push_back(std::atof(argv[a]));
  if (lats.empty()) lats = {60, 85};
  const std::vector<int> grids = {17, 33, 65};
  const double inf = std::numeric_limits<double>::infinity();
  const GrowOptions whole{inf, inf};
  const RelaxOptions::Update rules[3] = {RelaxOptions::Update::Jacobi, RelaxOptions::Update::Damped,
                                         RelaxOptions::Update::GaussSeidel};

  std::printf(
      "Centroid relaxation (section 4.2) of the section 4.1 development of the whole grid. Paper's rule: "
      "variation threshold 1e-3, divergence test (2 x best, or 5 rises in a row). Long runs: no stopping "
      "rule, no divergence test.\n\n");
  std::printf(
      "| lat | grid | start | rule | iters, paper's rule (paper: 6 mer., 16 eq.) | diverged | "
      "Dsp start -> end (mm^2) | edge err start -> end | conformal start -> end | "
      "edge err / conformal @200 | edge err / conformal @1000 | Dsp @1000 | min edge err (iter) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<std::string> energy_rows, same_rows;
  for (double lat : lats)
    for (int n : grids) {
      const SampledGrid g = sample_grid(*make_builtin_surface("hemisphere", {{"max_latitude", lat}}), n, n);
      const SampledGrid gt = transpose_grid(g);
      Case cases[2];
      for (int start = 0; start < 2; ++start) {
        const SampledGrid& gg = start == 0 ? g : gt;
        Case& cs = cases[start];
        const InitialCurve c{InitialCurve::Family::U, (start == 0 ? g.nu : g.nv) / 2};
        const char* sname = start == 0 ? "meridian" : "equator";
        cs.dev = develop_centroid(gg, c, QuadMask::all_free(gg.nu, gg.nv), whole);
        const Figures f0 = figures(gg, cs.dev);
        for (auto rule : rules) {
          RelaxOptions o;
          o.update = rule;
          o.max_iterations = 1000;
          const RelaxResult r = relax_piece(gg, cs.dev, o);
          cs.relaxed.push_back(r.piece);
          const Figures f1 = figures(gg, r.piece);
          RelaxOptions lo = o;
          lo.variation_threshold = 0;
          lo.divergence_factor = inf;
          lo.divergence_patience = 0;
          lo.max_iterations = 200;
          const RelaxResult r200 = relax_piece(gg, cs.dev, lo);
          lo.max_iterations = 1000;
          const RelaxResult r1000 = relax_piece(gg, cs.dev, lo);
          std::string d = r.diverged ? "yes (it. " + std::to_string(r.piece.iterations) + "), best it. " +
                                           std::to_string(r.best_iteration) + " kept"
                                     : "no";
          std::printf("| %g | %dx%d | %s | %s | %d%s | %s | %.3g -> %.3g | %.4f -> %.4f | %.4f -> %.4f | ", lat, n, n,
                      sname, rule_name(rule), r.best_iteration, r.piece.converged ? "" : " (not conv.)", d.c_str(),
                      f0.dsp, f1.dsp, f0.edge, f1.edge, f0.conformal, f1.conformal);
          for (const RelaxResult* rr : {&r200, &r1000}) {
            if (rr->piece.P.allFinite()) {
              const Figures f = figures(gg, rr->piece);
              std::printf("%.4f / %.4f | ", f.edge, f.conformal);
            } else {
              std::printf("non-finite | ");
            }
          }
          const auto& eh = r1000.edge_error;
          const size_t kmin = static_cast<size_t>(std::min_element(eh.begin(), eh.end()) - eh.begin());
          std::printf("%.3g | %.4f (%zu) |\n", r1000.dispersion.back(), eh[kmin], kmin);
        }
        // Energy relaxation and the section-3 geodesic development of the same piece.
        RelaxOptions eo;
        eo.relaxation = RelaxOptions::Relaxation::Energy;
        eo.max_iterations = 5000;
        eo.energy_tolerance = 1e-9;
        const auto t0 = std::chrono::steady_clock::now();
        const RelaxResult er = relax_piece(gg, cs.dev, eo);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        cs.energy = er.piece;
        const Figures fe = figures(gg, er.piece);
        cs.geo = develop_geodesic(gg, c, QuadMask::all_free(gg.nu, gg.nv), whole);
        const Figures fg = figures(gg, cs.geo);
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "| %g | %dx%d | %s | %.4f / %.4f / %.4f | %.4f / %.4f / %.4f | %d%s, %.0f ms | "
                      "%.4f / %.4f / %.4f | %.4g -> %.4g |",
                      lat, n, n, sname, fg.edge, fg.conformal, fg.area, f0.edge, f0.conformal, f0.area,
                      er.piece.iterations, er.piece.converged ? "" : " (not conv.)", ms, fe.edge, fe.conformal, fe.area,
                      er.energy.front(), er.energy.back());
        energy_rows.push_back(buf);
      }
      // Meridian and equator starts compared on g's own indices.
      auto rms = [&](const GridPiece& a, const GridPiece& b_on_gt) {
        return rigid_rms(a.P, transpose_piece(b_on_gt).P);
      };
      char buf[512];
      std::snprintf(buf, sizeof buf, "| %g | %dx%d | %.3f | %.3f | %.3f | %.3f | %.3f | %.2g |", lat, n, n,
                    rms(cases[0].geo, cases[1].geo), rms(cases[0].dev, cases[1].dev),
                    rms(cases[0].relaxed[0], cases[1].relaxed[0]), rms(cases[0].relaxed[1], cases[1].relaxed[1]),
                    rms(cases[0].relaxed[2], cases[1].relaxed[2]), rms(cases[0].energy, cases[1].energy));
      same_rows.push_back(buf);
    }
  std::printf(
      "\nEnergy relaxation (relax_energy.h, tolerance 1e-9) of the section 4.1 development, against the "
      "developments of the same piece; edge err / conformal / area (means of summarize_distortion):\n\n");
  std::printf(
      "| lat | grid | start | geodesic (sec. 3) | sec. 4.1 development | energy iters, time | "
      "energy relaxed | E start -> end |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const auto& row : energy_rows) std::printf("%s\n", row.c_str());
  std::printf(
      "\nMeridian start against equator start: RMS distance (mm) of the flat points after the best rigid "
      "motion, on the grid's own indices (hemisphere radius 50 mm):\n\n");
  std::printf(
      "| lat | grid | geodesic | sec. 4.1 development | Jacobi (paper's rule) | damped | Gauss-Seidel | "
      "energy |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  for (const auto& row : same_rows) std::printf("%s\n", row.c_str());

  // A developable surface: the section 4.1 development against the exact (chord) development.
  std::printf(
      "\nCone (height 100 mm, half-angle 30 deg, sweep 120 deg, whole grid around the middle generatrix): "
      "the section 4.1 development against the geodesic one (exact for a developable surface up to the "
      "chord approximation), before and after the energy relaxation:\n\n");
  std::printf(
      "| grid | Dsp of the development (mm^2) | max edge err | RMS gap to geodesic (mm) | "
      "after energy: max edge err | after energy: RMS gap (mm) |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (int n : {17, 33, 65, 129}) {
    const SampledGrid g = sample_grid(*make_builtin_surface("cone", {{"sweep", 120}}), n, n);
    const InitialCurve c{InitialCurve::Family::U, n / 2};
    const GridPiece dev = develop_centroid(g, c, QuadMask::all_free(n, n), whole);
    const GridPiece geo = develop_geodesic(g, c, QuadMask::all_free(n, n), whole);
    RelaxOptions eo;
    eo.relaxation = RelaxOptions::Relaxation::Energy;
    eo.energy_tolerance = 1e-10;
    eo.max_iterations = 5000;
    const GridPiece rel = relax_piece(g, dev, eo).piece;
    std::printf("| %dx%d | %.3g | %.3g | %.3g | %.3g | %.3g |\n", n, n, mean_dispersion(g, dev),
                summarize_distortion(piece_mesh(g, dev)).edge_length_error.max, rigid_rms(dev.P, geo.P),
                summarize_distortion(piece_mesh(g, rel)).edge_length_error.max, rigid_rms(rel.P, geo.P));
  }
  return 0;
}
