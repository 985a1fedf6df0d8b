#include "core/flatten/methods.h"

#include "core/error.h"
#include "core/flatten/charts/assemble_flattening.h"
#include "core/flatten/charts/identity.h"
#include "core/flatten/grid/catmull.h"
#include "core/flatten/grid/geodesic.h"
#include "core/flatten/grid/revolution.h"
#include "core/flatten/mesh/arap.h"
#include "core/flatten/mesh/lscm.h"

namespace unfurl {

const std::vector<MethodInfo>& flatten_methods() {
  static const std::vector<MethodInfo> kMethods = {
      {"catmull", "parameter-space mapping onto a rectangle (Catmull), the baseline", true, true, false},
      {"revolution", "Bennis 2.2: initial curve and its transversals onto orthogonal straight lines", true, false,
       true},
      {"geodesic", "Bennis 3: geodesic curvature and chord lengths kept, grown left and right", true, false, true},
      {"relax", "Bennis 4: angles kept at every processed neighbour (centroid), then relaxation", true, false, true},
      {"lscm", "least squares conformal maps (Levy et al. 2002, as libigl, CGAL, Blender), one piece per part", true,
       true, false},
      {"arap", "as-rigid-as-possible (Liu et al. 2008, as CGAL, libigl), local/global from lscm", true, true, false},
  };
  return kMethods;
}

const MethodInfo& find_method(const std::string& name) {
  for (const MethodInfo& m : flatten_methods())
    if (m.name == name) return m;
  std::string list;
  for (const MethodInfo& m : flatten_methods()) list += (list.empty() ? "" : ", ") + m.name;
  throw InvalidInput(error_message("--method " + name, "unknown method (methods: " + list + ")"));
}

std::uint64_t options_identity(const FlattenOptions& opts) {
  const RelaxOptions& r = opts.relax;
  return IdentityHash()
      .add(static_cast<int>(r.relaxation))
      .add(static_cast<int>(r.update))
      .add(r.omega)
      .add(r.variation_threshold)
      .add(r.max_iterations)
      .add(r.divergence_factor)
      .add(r.divergence_patience)
      .add(r.energy_tolerance)
      .value();
}

DevelopFn develop_function(const std::string& method, const RelaxOptions& relax) {
  const MethodInfo& info = find_method(method);
  if (!info.pieces) throw InvalidInput(error_message(method, "is not a piecewise grid method"));
  if (method == "relax")
    return [relax](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
      return develop_relax(g, c, m, o, relax);
    };
  if (method == "revolution")
    return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
      return develop_revolution(g, c, m, o);
    };
  return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
    return develop_geodesic(g, c, m, o);
  };
}

DevelopFn probe_function(const std::string& method) {
  if (method == "relax")
    return [](const SampledGrid& g, const InitialCurve& c, const QuadMask& m, const GrowOptions& o) {
      return develop_centroid(g, c, m, o);
    };
  return develop_function(method);
}

Flattening flatten_grid(const SampledGrid& g, const std::string& method, const FlattenOptions& opts) {
  const MethodInfo& info = find_method(method);
  if (method == "catmull") return flatten_catmull(g);
  if (method == "lscm") return flatten_lscm(g);
  if (method == "arap") return flatten_arap(g);
  if (!info.grids) throw InvalidInput(error_message(method, "does not work on sampled surfaces"));
  return grid_flattening(g,
                         flatten_pieces(g, develop_function(method, opts.relax), opts.pieces, probe_function(method)),
                         method, options_identity(opts));
}

Flattening flatten_mesh(const TriMesh& m, const std::string& method) {
  const MethodInfo& info = find_method(method);
  if (!info.meshes) throw InvalidInput(error_message(method, "works on parametric surfaces only, not on meshes"));
  if (method == "lscm") return flatten_lscm(m);
  if (method == "arap") return flatten_arap(m);
  if (!m.has_uv())
    throw InvalidInput(error_message("catmull", "needs a parametric surface or a mesh with texture coordinates (vt)"));
  return single_chart_flattening(method, m, false,
                                 {"catmull on a mesh uses the mesh's own texture coordinates as its parameter space"});
}

}  // namespace unfurl
