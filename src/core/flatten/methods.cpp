#include "core/flatten/methods.h"

#include "core/error.h"
#include "core/flatten/catmull.h"

namespace unfurl {

const std::vector<MethodInfo>& flatten_methods() {
  static const std::vector<MethodInfo> kMethods = {
      {"catmull", "parameter-space mapping onto a rectangle (Catmull), the baseline", true, true},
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

Flattening flatten_grid(const SampledGrid& g, const std::string& method) {
  find_method(method);
  return flatten_catmull(g);
}

Flattening flatten_mesh(const TriMesh& m, const std::string& method) {
  find_method(method);
  if (!m.has_uv())
    throw InvalidInput(error_message("catmull", "needs a parametric surface or a mesh with texture coordinates (vt)"));
  Flattening out;
  out.method = method;
  out.mesh = m;
  out.piece = Eigen::VectorXi::Zero(m.num_faces());
  out.num_pieces = 1;
  out.uv_scale_is_physical = false;
  out.notes.push_back("catmull on a mesh uses the mesh's own texture coordinates as its parameter space");
  return out;
}

}  // namespace unfurl
