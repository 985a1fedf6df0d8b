// CAD faces against the built-in surfaces (issue 16, part 4): a B-spline face (bicubic, as
// GeomAPI_PointsToBSplineSurface makes from points near a cylinder) and a rational one (Open
// CASCADE's exact NURBS of a cylinder), evaluated with position, first and second derivatives by the
// project's own B-spline evaluation (bspline_from_occt.h, what read_cad_model uses) and by Open
// CASCADE's D2 per point (OcctSurface), beside the built-in cylinder and torus in the same run.
// Table "CAD faces" of bench/README.md, from bench/run_cad_bench.sh.
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <GeomConvert.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_CylindricalSurface.hxx>
#include <Geom_RectangularTrimmedSurface.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <benchmark/benchmark.h>
#include <cmath>
#include <gp_Ax3.hxx>
#include <memory>
#include <numbers>
#include <string>

#include "core/cad/bspline_from_occt.h"
#include "core/cad/occt_surface.h"
#include "core/surface/builtin_surfaces.h"
#include "core/surface/sampled_grid.h"
#include "derivative_sweep.h"

namespace {

using unfurl::SurfacePtr;

opencascade::handle<Geom_Surface> bspline_patch() {
  const int n = 21;
  const double R = 40, L = 60;
  TColgp_Array2OfPnt pts(1, n, 1, n);
  for (int a = 1; a <= n; ++a)
    for (int b = 1; b <= n; ++b) {
      const double s = L * (a - 1) / (n - 1), t = L * (b - 1) / (n - 1);
      pts(a, b) = gp_Pnt(R * std::sin(s / R), t, R * std::cos(s / R) + 0.002 * s * t);
    }
  const opencascade::handle<Geom_BSplineSurface> b = GeomAPI_PointsToBSplineSurface(pts, 3, 3, GeomAbs_C2, 1e-3).Surface();
  return opencascade::handle<Geom_Surface>(b);
}

opencascade::handle<Geom_Surface> nurbs_cylinder() {
  const opencascade::handle<Geom_Surface> c = new Geom_CylindricalSurface(gp_Ax3(), 50);
  const opencascade::handle<Geom_Surface> t = new Geom_RectangularTrimmedSurface(c, 0.0, 1.5 * std::numbers::pi, 0.0, 120.0);
  const opencascade::handle<Geom_BSplineSurface> b = GeomConvert::SurfaceToBSplineSurface(t);
  return opencascade::handle<Geom_Surface>(b);
}

// "bspline" / "nurbs": the project's evaluation; "bspline_occt" / "nurbs_occt": Open CASCADE's D2.
SurfacePtr make(const std::string& which) {
  if (which.rfind("bspline", 0) == 0 || which.rfind("nurbs", 0) == 0) {
    const opencascade::handle<Geom_Surface> s = which.rfind("bspline", 0) == 0 ? bspline_patch() : nurbs_cylinder();
    unfurl::ParamDomain d;
    s->Bounds(d.u0, d.u1, d.v0, d.v1);
    if (which.find("occt") != std::string::npos) return std::make_shared<unfurl::OcctSurface>(which, s, d);
    return unfurl::bspline_from_occt(which, s, d);
  }
  return unfurl::make_builtin_surface(which);
}

// x, x_u, x_v, x_uu, x_uv, x_vv at n x n points: the evaluation alone.
void BM_CadDerivatives(benchmark::State& state, const char* which) {
  const int n = static_cast<int>(state.range(0));
  const SurfacePtr s = make(which);
  unfurl::bench::derivative_sweep(state, *s, n);
}
BENCHMARK_CAPTURE(BM_CadDerivatives, cylinder_builtin, "cylinder")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadDerivatives, torus_builtin, "torus")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadDerivatives, bspline_face, "bspline")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadDerivatives, nurbs_face, "nurbs")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadDerivatives, bspline_face_occt_d2, "bspline_occt")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadDerivatives, nurbs_face_occt_d2, "nurbs_occt")->Arg(300)->Unit(benchmark::kMillisecond);

// sample_grid as every command samples: positions, normals, the weld.
void BM_CadSampleGrid(benchmark::State& state, const char* which) {
  const int n = static_cast<int>(state.range(0));
  const SurfacePtr s = make(which);
  for (auto _ : state) benchmark::DoNotOptimize(unfurl::sample_grid(*s, n, n));
  state.counters["points/s"] = benchmark::Counter(double(n) * n, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK_CAPTURE(BM_CadSampleGrid, cylinder_builtin, "cylinder")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadSampleGrid, bspline_face, "bspline")->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CadSampleGrid, nurbs_face, "nurbs")->Arg(300)->Unit(benchmark::kMillisecond);

}  // namespace
