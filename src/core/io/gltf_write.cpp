#include <tiny_gltf.h>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/io/gltf.h"
#include "core/io/gltf_buffer.h"
#include "core/io/gltf_corners.h"
#include "core/io/gltf_document.h"
#include "core/io/mesh_file.h"

namespace unfurl {

namespace {

using detail::add_accessor;

constexpr double kMaxExactFloatInt = 16777216.0;  // 2^24

std::vector<float> as_floats(const std::vector<int>& ids) { return {ids.begin(), ids.end()}; }

}  // namespace

void write_gltf(const std::string& path, const TriMesh& mesh) {
  write_file_bytes(path, gltf_bytes(mesh, mesh_file_extension(path) == ".glb", path));
}

std::string gltf_bytes(const TriMesh& mesh, bool glb, const std::string& path) {
  require_writable(mesh, path);
  const int nv = mesh.num_vertices();
  const int nf = mesh.num_faces();
  if (nf == 0) {
    throw InvalidInput(error_message(path, "cannot write a mesh without faces to glTF"));
  }
  const bool uv = mesh.has_uv();
  const int nt = uv ? static_cast<int>(mesh.UV.rows()) : 0;
  if (nv > kMaxExactFloatInt || nt > kMaxExactFloatInt) {
    throw InvalidInput(error_message(path, "too many vertices or UVs for glTF (at most 2^24 = 16777216)"));
  }

  // glTF vertices: distinct (vertex, UV) pairs of the corners in corner order, then unreferenced
  // vertices and UVs so that read_gltf gets every row back. Without UVs, glTF vertex i is vertex i.
  std::vector<int> gv, gt;  // TriMesh vertex and UV of each glTF vertex
  std::vector<std::uint32_t> indices(3 * static_cast<std::size_t>(nf));
  if (!uv) {
    gv.resize(static_cast<std::size_t>(nv));
    std::iota(gv.begin(), gv.end(), 0);
    for (int f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) {
        indices[3 * static_cast<std::size_t>(f) + k] = static_cast<std::uint32_t>(mesh.F(f, k));
      }
    }
  } else {
    detail::GltfCorners corners = detail::gltf_corners(mesh.F, mesh.FUV, nt);
    gv = std::move(corners.vertex);
    gt = std::move(corners.uv);
    indices = std::move(corners.indices);
    std::vector<char> vused(static_cast<std::size_t>(nv), 0), tused(static_cast<std::size_t>(nt), 0);
    for (std::size_t g = 0; g < gv.size(); ++g)
      vused[static_cast<std::size_t>(gv[g])] = tused[static_cast<std::size_t>(gt[g])] = 1;
    for (int v = 0; v < nv; ++v) {
      if (!vused[v]) {
        gv.push_back(v);
        gt.push_back(0);
      }
    }
    for (int t = 0; t < nt; ++t) {
      if (!tused[t]) {
        gv.push_back(mesh.F(0, 0));
        gt.push_back(t);
      }
    }
  }
  const std::size_t ng = gv.size();

  tinygltf::Model model = detail::new_gltf_model();
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;
  prim.indices = detail::add_indices(model, indices, ng);
  {
    std::vector<float> P(3 * ng);
    for (std::size_t g = 0; g < ng; ++g) {
      for (int c = 0; c < 3; ++c) {
        const float x = static_cast<float>(mesh.V(gv[g], c));
        if (!std::isfinite(x)) {
          throw InvalidInput(
              error_message(path, "vertex " + std::to_string(gv[g]) + " coordinate exceeds the float range"));
        }
        P[3 * g + c] = x;
      }
    }
    prim.attributes["POSITION"] = detail::add_positions(model, P);
  }
  if (uv) {
    std::vector<float> T(2 * ng);
    for (std::size_t g = 0; g < ng; ++g) {
      T[2 * g] = static_cast<float>(mesh.UV(gt[g], 0));
      T[2 * g + 1] = static_cast<float>(1.0 - mesh.UV(gt[g], 1));
      if (!std::isfinite(T[2 * g]) || !std::isfinite(T[2 * g + 1])) {
        throw InvalidInput(error_message(path, "UV " + std::to_string(gt[g]) + " exceeds the float range"));
      }
    }
    prim.attributes["TEXCOORD_0"] =
        add_accessor(model, T, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
  }
  prim.attributes["_UNFURL_VERTEX"] = add_accessor(model, as_floats(gv), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                   TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ARRAY_BUFFER);
  if (uv) {
    prim.attributes["_UNFURL_UV"] = add_accessor(model, as_floats(gt), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                                 TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ARRAY_BUFFER);
  }

  model.meshes.resize(1);
  model.meshes[0].primitives.push_back(std::move(prim));
  model.nodes.resize(1);
  model.nodes[0].mesh = 0;
  model.scenes.resize(1);
  model.scenes[0].nodes = {0};
  model.defaultScene = 0;
  return detail::gltf_document_bytes(model, glb, path, "mesh");
}

}  // namespace unfurl
