// Our LSCM (src/core/flatten/mesh/lscm.h) beside CGAL 5.5's LSCM_parameterizer_3 on the real disc meshes of
// libcgal-demo (nefertiti, mushroom, three_peaks). Both minimise the LSCM energy E with two pinned
// vertices, but pick other pins (ours: the two farthest-apart boundary vertices; CGAL's
// Two_vertices_parameterizer_3: the extremes along the longest bounding-box axis), and LSCM depends
// on the pins. Prints the Markdown table of bench/README.md, section "LSCM against CGAL": the residual
// after the best similarity (complex least squares), E of ours against E of CGAL's map moved by the
// similarity that puts our pins where ours are (<= 1 if ours is the minimiser for our pins), flipped
// triangles and conformal distortion of both, and the time ratio measured in the same run. Built only with
// -DUNFURL_BUILD_CGAL_COMPARE=ON (CGAL is heavy to compile); bench/run_cgal_compare.sh builds, runs and updates the
// table. usage: unfurl_cgal_compare MESH.off...
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/lscm.h"
#include "core/io/mesh_file.h"

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = boost::graph_traits<SurfaceMesh>::vertex_descriptor;
using halfedge_descriptor = boost::graph_traits<SurfaceMesh>::halfedge_descriptor;
namespace SMP = CGAL::Surface_mesh_parameterization;

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// CGAL's parameterization P of the OFF file: one UV per vertex in file order, and its time.
template <typename P>
unfurl::MatrixX2d cgal_parameterize(const std::string& path, double& ms, const P& parameterizer) {
  SurfaceMesh sm;
  std::ifstream in(path);
  if (!(in >> sm)) throw std::runtime_error(path + ": CGAL cannot read it");
  const halfedge_descriptor border = CGAL::Polygon_mesh_processing::longest_border(sm).first;
  auto uv = sm.add_property_map<vertex_descriptor, Kernel::Point_2>("v:uv").first;
  const auto t = std::chrono::steady_clock::now();
  const SMP::Error_code err = SMP::parameterize(sm, parameterizer, border, uv);
  ms = ms_since(t);
  if (err != SMP::OK) throw std::runtime_error(path + ": CGAL failed: " + SMP::get_error_message(err));
  unfurl::MatrixX2d out(static_cast<Eigen::Index>(sm.number_of_vertices()), 2);
  for (vertex_descriptor v : sm.vertices()) out.row(static_cast<Eigen::Index>(v.idx())) << uv[v].x(), uv[v].y();
  return out;
}

// `m` with one UV per vertex.
unfurl::TriMesh with_uv(const unfurl::TriMesh& m, const unfurl::MatrixX2d& uv) {
  unfurl::TriMesh out = m;
  out.UV = uv;
  out.FUV = m.F;
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace unfurl;
  using C = std::complex<double>;
  auto z = [](const MatrixX2d& uv, Eigen::Index v) { return C(uv(v, 0), uv(v, 1)); };
  std::vector<std::string> lscm_rows, arap_rows;
  char line[512];
  for (int a = 1; a < argc; ++a) {
    const std::string path = argv[a];
    const std::string name = std::filesystem::path(path).stem().string();
    const TriMesh m = read_mesh(path);
    const Eigen::Index n = m.V.rows();

    // LSCM.
    auto t = std::chrono::steady_clock::now();
    const LscmResult r = lscm_solve(m);
    double ours_ms = ms_since(t), cgal_ms = 0;
    const MatrixX2d theirs = cgal_parameterize(path, cgal_ms, SMP::LSCM_parameterizer_3<SurfaceMesh>());
    // Best similarity z -> c0 z + c1 from our UVs to CGAL's (complex linear least squares).
    Eigen::MatrixXcd A(n, 2);
    Eigen::VectorXcd b(n);
    for (Eigen::Index v = 0; v < n; ++v) {
      A(v, 0) = z(r.uv, v);
      A(v, 1) = 1.0;
      b[v] = z(theirs, v);
    }
    const Eigen::VectorXcd c = A.colPivHouseholderQr().solve(b);
    const double rms = std::sqrt((A * c - b).squaredNorm() / static_cast<double>(n));
    const Eigen::Vector2d lo = theirs.colwise().minCoeff().transpose(), hi = theirs.colwise().maxCoeff().transpose();
    DistortionSummary so = summarize_distortion(with_uv(m, r.uv));
    DistortionSummary sc = summarize_distortion(with_uv(m, theirs), {.normalise_area = true});
    // CGAL's map moved by the similarity that puts our two pins where ours are.
    const auto [p0, p1] = r.pins[0];
    const C s = (z(r.uv, p1) - z(r.uv, p0)) / (z(theirs, p1) - z(theirs, p0)), t0 = z(r.uv, p0) - s * z(theirs, p0);
    MatrixX2d aligned(n, 2);
    for (Eigen::Index v = 0; v < n; ++v) {
      const C w = s * z(theirs, v) + t0;
      aligned.row(v) << w.real(), w.imag();
    }
    const double e_ratio = lscm_energy(m, r.uv) / lscm_energy(m, aligned);
    std::snprintf(line, sizeof line, "| %s | %lld | %lld | %.2e | %.4f | %d, %d | %.4f, %.4f | %.1f | %.1f | %.2f |",
                  name.c_str(), static_cast<long long>(n), static_cast<long long>(m.F.rows()), rms / (hi - lo).norm(),
                  e_ratio, so.flipped, sc.flipped, so.conformal.mean, sc.conformal.mean, ours_ms, cgal_ms,
                  ours_ms / cgal_ms);
    lscm_rows.emplace_back(line);

    // ARAP: ours (from our LSCM, up to 100 iterations, tolerance 1e-6) against CGAL's
    // ARAP_parameterizer_3 with its defaults (lambda 1000, 50 iterations, tolerance 1e-6).
    t = std::chrono::steady_clock::now();
    const Flattening ours = flatten_arap(m);
    ours_ms = ms_since(t);
    const MatrixX2d theirs_arap = cgal_parameterize(path, cgal_ms, SMP::ARAP_parameterizer_3<SurfaceMesh>());
    so = summarize_distortion(assembled_mesh(ours));
    sc = summarize_distortion(with_uv(m, theirs_arap), {.normalise_area = true});
    std::snprintf(line, sizeof line, "| %s | %.4f, %.4f | %.4f, %.4f | %d, %d | %d%s | %.1f | %.1f | %.2f |",
                  name.c_str(), so.isometric.mean, sc.isometric.mean, so.area.mean, sc.area.mean, so.flipped,
                  sc.flipped, ours.iterations, ours.converged ? "" : " (cap)", ours_ms, cgal_ms, ours_ms / cgal_ms);
    arap_rows.emplace_back(line);
  }
  std::printf(
      "| mesh | vertices | triangles | RMS residual after similarity / diameter | E ours / E CGAL at our pins "
      "| flipped (ours, CGAL) | conformal mean (ours, CGAL) | ours ms | CGAL ms | ours / CGAL time |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& row : lscm_rows) std::printf("%s\n", row.c_str());
  std::printf(
      "\n| mesh | isometric mean (ours, CGAL) | area mean (ours, CGAL) | flipped (ours, CGAL) | ours iterations | "
      "ours ms | CGAL ms | ours / CGAL time |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for (const std::string& row : arap_rows) std::printf("%s\n", row.c_str());
  return 0;
}
