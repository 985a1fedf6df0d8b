#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/io/first_occurrence_ids.h"
#include "core/io/gltf.h"
#include "core/io/gltf_buffer.h"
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
    const int nc = 3 * nf;
    auto key = [&](int c) { return static_cast<long long>(mesh.F(c / 3, c % 3)) * nt + mesh.FUV(c / 3, c % 3); };
    int ng = 0;
    const std::vector<int> gid = detail::first_occurrence_ids(
        nc, [&](int a, int b) { return key(a) < key(b); }, ng);
    gv.resize(static_cast<std::size_t>(ng));
    gt.resize(static_cast<std::size_t>(ng));
    std::vector<char> vused(static_cast<std::size_t>(nv), 0), tused(static_cast<std::size_t>(nt), 0);
    for (int c = 0; c < nc; ++c) {
      const int v = mesh.F(c / 3, c % 3), t = mesh.FUV(c / 3, c % 3);
      gv[gid[c]] = v;
      gt[gid[c]] = t;
      vused[v] = tused[t] = 1;
      indices[static_cast<std::size_t>(c)] = static_cast<std::uint32_t>(gid[c]);
    }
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

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "unfurl";
  model.buffers.resize(1);
  tinygltf::Primitive prim;
  prim.mode = TINYGLTF_MODE_TRIANGLES;

  // Indices: u16 when the largest index stays below the u16 restart value 65535.
  if (ng <= 65535) {
    const std::vector<std::uint16_t> small(indices.begin(), indices.end());
    prim.indices = add_accessor(model, small, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, TINYGLTF_TYPE_SCALAR,
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  } else {
    prim.indices = add_accessor(model, indices, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  }
  {
    std::vector<float> P(3 * ng);
    std::vector<double> lo(3, INFINITY), hi(3, -INFINITY);
    for (std::size_t g = 0; g < ng; ++g) {
      for (int c = 0; c < 3; ++c) {
        const float x = static_cast<float>(mesh.V(gv[g], c));
        if (!std::isfinite(x)) {
          throw InvalidInput(
              error_message(path, "vertex " + std::to_string(gv[g]) + " coordinate exceeds the float range"));
        }
        lo[c] = std::min(lo[c], static_cast<double>(x));
        hi[c] = std::max(hi[c], static_cast<double>(x));
        P[3 * g + c] = x;
      }
    }
    const int pos =
        add_accessor(model, P, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
    model.accessors[pos].minValues = lo;
    model.accessors[pos].maxValues = hi;
    prim.attributes["POSITION"] = pos;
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
  std::vector<unsigned char>& bin = model.buffers[0].data;
  bin.resize((bin.size() + 3) / 4 * 4, 0);

  model.meshes.resize(1);
  model.meshes[0].primitives.push_back(std::move(prim));
  model.nodes.resize(1);
  model.nodes[0].mesh = 0;
  model.scenes.resize(1);
  model.scenes[0].nodes = {0};
  model.defaultScene = 0;

  // Serialised in memory and written by write_file_bytes: tinygltf 2.7's WriteGltfSceneToFile reports
  // success for a .glb it could not open and checks no write error (see gltf.h).
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/true, /*writeBinary=*/glb) || !out) {
    throw IoError(error_message(path, "tinygltf could not serialise the glTF document"));
  }
  const std::string bytes = std::move(out).str();
  if (glb && bytes.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw InvalidInput(error_message(path, "mesh too large for a glTF binary (4 GiB)"));
  }
  return bytes;
}

}  // namespace unfurl
