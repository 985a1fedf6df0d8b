// One flattening of one mesh, by Unfurl or by CGAL 5.5's Surface_mesh_parameterization, measured the
// same way: pieces, seam length, flipped triangles, overlaps (check_flattening), area-weighted mean
// isometric max(d_p, 1/d_q) and conformal d_p/d_q distortion (Azariadis and Sapidis 2005, the affine
// map of eq. 25; CGAL's maps first scaled so their flat area is the surface area), wall and process
// CPU time of the flattening alone (reading excluded). Prints one JSON line; bench/run_cgal_compare.py
// runs it per mesh and method under a timeout and makes the tables of bench/README.md, section "Against
// the peers". Built only with -DUNFURL_BUILD_CGAL_COMPARE=ON (CGAL is heavy to compile).
//
// usage: unfurl_cgal_compare MESH METHOD
//   METHOD: an Unfurl mesh method with its pieces, NAME/one or NAME/auto (lscm/auto, flipfree/one, ...;
//           geodesic and relax, which grow their own pieces from automatic initial curves, only NAME/auto),
//           or cgal-lscm, cgal-arap (ARAP_parameterizer_3, lambda 1000, 50 iterations),
//           cgal-dcm (discrete conformal map, Eck et al. 1995), cgal-dap (discrete authalic, Desbrun et
//           al. 2002), cgal-iap (iterative authalic, Jin et al. 2021, 15 iterations), cgal-mvc (Floater's mean
//           value coordinates); the last four on a circle (Circular_border_arc_length_parameterizer_3).
// CGAL 5.5 parameterizes the component of one border and cuts nothing: a closed mesh, several parts or a
// face its Surface_mesh refuses (non-manifold, inconsistent orientation) are refused with the reason;
// the fixed-border methods also need a disc (one border).
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/ARAP_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Iterative_authalic_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "core/analysis/distortion.h"
#include "core/error.h"
#include "core/flatten/charts/check_flattening.h"
#include "core/flatten/charts/seam_length.h"
#include "core/flatten/mesh/vertex_uv_flattening.h"
#include "core/flatten/registry.h"
#include "core/io/mesh_file.h"
#include "core/mesh/topology.h"

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using SurfaceMesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = boost::graph_traits<SurfaceMesh>::vertex_descriptor;
using halfedge_descriptor = boost::graph_traits<SurfaceMesh>::halfedge_descriptor;
namespace SMP = CGAL::Surface_mesh_parameterization;

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  double wall_ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall).count();
  }
  double cpu_ms() const { return 1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC; }
};

std::string json_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    out += c;
  }
  return out + "\"";
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char b[64];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void print_refusal(const std::string& mesh, const std::string& method, const std::string& reason) {
  std::printf("{\"mesh\": %s, \"method\": %s, \"status\": \"refused\", \"reason\": %s}\n", json_text(mesh).c_str(),
              json_text(method).c_str(), json_text(reason).c_str());
}

void print_result(const std::string& mesh, const std::string& method, const unfurl::Flattening& f, double wall,
                  double cpu) {
  using unfurl::Problem;
  const unfurl::TriMesh fm = unfurl::assembled_mesh(f);
  const unfurl::DistortionSummary s = unfurl::summarize_distortion(fm, {.normalise_area = !f.uv_scale_is_physical});
  long long overlaps = 0;
  std::string other;
  for (const Problem& p : unfurl::check_flattening(f)) {
    if (p.kind == Problem::Kind::Overlap || p.kind == Problem::Kind::SelfOverlap)
      overlaps += p.count;
    else if (p.kind != Problem::Kind::Flipped && other.find(unfurl::problem_kind_name(p.kind)) == std::string::npos)
      other += std::string(other.empty() ? "" : ", ") + unfurl::problem_kind_name(p.kind);
  }
  std::printf(
      "{\"mesh\": %s, \"method\": %s, \"status\": \"flattened\", \"vertices\": %lld, \"faces\": %d, \"pieces\": %d, "
      "\"seam\": %s, \"flips\": %d, \"overlaps\": %lld, \"iso\": %s, \"conf\": %s, \"wall_ms\": %s, \"cpu_ms\": %s, "
      "\"other\": %s}\n",
      json_text(mesh).c_str(), json_text(method).c_str(), static_cast<long long>(fm.V.rows()), s.triangles,
      f.num_pieces, num(unfurl::seam_length(f).total_mm).c_str(), s.flipped, overlaps, num(s.isometric.mean).c_str(),
      num(s.conformal.mean).c_str(), num(wall).c_str(), num(cpu).c_str(), json_text(other).c_str());
}

// CGAL's mesh of `m`, or the reason it has none: CGAL 5.5 parameterizes one component from one border.
std::string cgal_mesh(const unfurl::TriMesh& m, bool fixed_border, SurfaceMesh& sm, halfedge_descriptor& border) {
  const unfurl::ComponentsResult parts = unfurl::connected_components(m);
  if (parts.count != 1) return std::to_string(parts.count) + " parts: CGAL parameterizes one, cutting nothing";
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) sm.add_vertex(Kernel::Point_3(m.V(v, 0), m.V(v, 1), m.V(v, 2)));
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (sm.add_face(vertex_descriptor(m.F(f, 0)), vertex_descriptor(m.F(f, 1)), vertex_descriptor(m.F(f, 2))) ==
        SurfaceMesh::null_face())
      return "CGAL's Surface_mesh refuses face " + std::to_string(f) +
             " (non-manifold, inconsistently oriented or degenerate)";
  const auto [h, length] = CGAL::Polygon_mesh_processing::longest_border(sm);
  if (h == SurfaceMesh::null_halfedge()) return "closed: CGAL needs a border, it cuts no seam itself";
  const size_t borders = unfurl::boundary_loops(m).size();
  if (fixed_border && borders != 1) return std::to_string(borders) + " borders: a fixed-border method needs a disc";
  border = h;
  return "";
}

// `solve(sm, border, uv)` runs the parameterizer (CGAL's free parameterize copies it, and the iterative
// authalic one cannot be copied).
template <typename Solve>
void run_cgal(const std::string& mesh, const std::string& method, const unfurl::TriMesh& m, bool fixed_border,
              const Solve& solve) {
  SurfaceMesh sm;
  halfedge_descriptor border;
  if (const std::string why = cgal_mesh(m, fixed_border, sm, border); !why.empty())
    return print_refusal(mesh, method, why);
  auto uv = sm.add_property_map<vertex_descriptor, Kernel::Point_2>("v:uv").first;
  const Clock c;
  const SMP::Error_code err = solve(sm, border, uv);
  const double wall = c.wall_ms(), cpu = c.cpu_ms();
  if (err != SMP::OK) return print_refusal(mesh, method, std::string("CGAL: ") + SMP::get_error_message(err));
  unfurl::MatrixX2d out(m.V.rows(), 2);
  for (vertex_descriptor v : sm.vertices()) out.row(static_cast<Eigen::Index>(v.idx())) << uv[v].x(), uv[v].y();
  // One chart in CGAL's frame (its scale is arbitrary: measured area-normalised).
  unfurl::Flattening f = unfurl::vertex_uv_flattening(method, m, out, Eigen::VectorXi::Zero(m.F.rows()), 1);
  f.uv_scale_is_physical = false;
  print_result(mesh, method, f, wall, cpu);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: unfurl_cgal_compare MESH METHOD\n");
    return 2;
  }
  const std::string path = argv[1], method = argv[2];
  const std::string mesh = std::filesystem::path(path).filename().string();
  try {
    const unfurl::TriMesh m = unfurl::read_mesh(path);
    using SM = SurfaceMesh;
    using Circle = SMP::Circular_border_arc_length_parameterizer_3<SM>;
    using UvMap = SM::Property_map<vertex_descriptor, Kernel::Point_2>;
    auto with = [](auto parameterizer) {
      return [parameterizer](SM& sm, halfedge_descriptor b, UvMap uv) {
        return SMP::parameterize(sm, parameterizer, b, uv);
      };
    };
    if (method == "cgal-lscm")
      run_cgal(mesh, method, m, false, with(SMP::LSCM_parameterizer_3<SM>()));
    else if (method == "cgal-arap")
      run_cgal(mesh, method, m, false, with(SMP::ARAP_parameterizer_3<SM>()));
    else if (method == "cgal-dcm")
      run_cgal(mesh, method, m, true, with(SMP::Discrete_conformal_map_parameterizer_3<SM, Circle>()));
    else if (method == "cgal-dap")
      run_cgal(mesh, method, m, true, with(SMP::Discrete_authalic_parameterizer_3<SM, Circle>()));
    else if (method == "cgal-mvc")
      run_cgal(mesh, method, m, true, with(SMP::Mean_value_coordinates_parameterizer_3<SM, Circle>()));
    else if (method == "cgal-iap")
      run_cgal(mesh, method, m, true, [](SM& sm, halfedge_descriptor b, UvMap uv) {
        SMP::Iterative_authalic_parameterizer_3<SM, Circle> p;
        return p.parameterize(sm, b, uv, 15u);
      });
    else {
      const auto slash = method.find('/');
      if (slash == std::string::npos)
        throw unfurl::InvalidInput("method '" + method + "': expected NAME/one or NAME/auto");
      unfurl::FlattenOptions opts;
      const std::string pieces = method.substr(slash + 1);
      if (pieces != "one" && pieces != "auto")
        throw unfurl::InvalidInput("method '" + method + "': pieces one or auto");
      // geodesic and relax grow their own pieces from automatic initial curves: they have no one-piece form.
      if (pieces == "one" && unfurl::find_method(method.substr(0, slash)).pieces)
        throw unfurl::InvalidInput("method '" + method + "': it grows its own pieces, use " + method.substr(0, slash) +
                                   "/auto");
      opts.charts.mode =
          pieces == "one" ? unfurl::AutoPiecesOptions::Mode::One : unfurl::AutoPiecesOptions::Mode::Automatic;
      const Clock c;
      const unfurl::Flattening f = unfurl::flatten_mesh(m, method.substr(0, slash), opts);
      print_result(mesh, method, f, c.wall_ms(), c.cpu_ms());
    }
  } catch (const std::exception& e) {
    print_refusal(mesh, method, e.what());
  }
  return 0;
}
