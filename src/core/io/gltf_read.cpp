#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numeric>
#include <vector>

#include "core/error.h"
#include "core/io/first_occurrence_ids.h"
#include "core/io/glb_container.h"
#include "core/io/gltf.h"
#include "core/io/gltf_accessors.h"
#include "core/io/mesh_file.h"
#include "core/io/text_tokens.h"

namespace unfurl {

namespace {

using detail::component_name;
using detail::type_name;
constexpr int kFloat = detail::kGltfFloat;
constexpr int kU8 = detail::kGltfU8;
constexpr int kU16 = detail::kGltfU16;
constexpr int kU32 = detail::kGltfU32;

using text::non_finite_name;

const char* mode_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS:
      return "POINTS";
    case TINYGLTF_MODE_LINE:
      return "LINES";
    case TINYGLTF_MODE_LINE_LOOP:
      return "LINE_LOOP";
    case TINYGLTF_MODE_LINE_STRIP:
      return "LINE_STRIP";
    default:
      return "unknown";
  }
}

/// One primitive instance to read: mesh, primitive and the world transform of its node.
struct Instance {
  int mesh = 0;
  int primitive = 0;
  Eigen::Matrix4d world = Eigen::Matrix4d::Identity();
};

/// A decoded primitive in world space, indices local to it.
struct Piece {
  std::vector<double> P;   // 3n positions
  std::vector<double> uv;  // 2n (v flipped) or empty
  std::vector<int> vid;    // _UNFURL_VERTEX per glTF vertex or empty
  std::vector<int> uvid;   // _UNFURL_UV per glTF vertex or empty
  std::vector<int> tri;    // 3t local indices
  int n = 0;               // glTF vertices
};

class GltfReader {
 public:
  /// file_bytes: the size of the glTF / GLB file itself (external buffers are added here).
  GltfReader(const std::string& path, const tinygltf::Model& model, std::size_t file_bytes)
      : path_(path), model_(model), data_bytes_(file_bytes) {
    for (const tinygltf::Buffer& b : model_.buffers) {
      data_bytes_ += b.data.size();
    }
    const tinygltf::Value& extras = model_.asset.extras;
    if (extras.IsObject() && extras.Has("unfurl_texcoord_0_mm")) {
      const tinygltf::Value& s = extras.Get("unfurl_texcoord_0_mm");
      const double mm = s.IsNumber() ? s.GetNumberAsDouble() : 0.0;
      if (!(mm > 0) || !std::isfinite(mm)) {
        invalid("asset.extras.unfurl_texcoord_0_mm must be a positive number");
      }
      texcoord_scale_ = mm;
    }
  }

  TriMesh read(const GltfReadOptions& opts) {
    if (opts.primitive < -1) {
      invalid("primitive selection " + std::to_string(opts.primitive) + " is invalid (-1 merges, k >= 0 selects)");
    }
    std::vector<Instance> instances = collect_instances();
    if (instances.empty()) {
      invalid("no triangle primitives (the file has no mesh primitives)");
    }
    if (opts.primitive >= 0) {
      if (static_cast<std::size_t>(opts.primitive) >= instances.size()) {
        invalid("primitive " + std::to_string(opts.primitive) + " requested but the file has " +
                std::to_string(instances.size()) + " primitive instance" + (instances.size() == 1 ? "" : "s"));
      }
      instances = {instances[static_cast<std::size_t>(opts.primitive)]};
    }
    std::vector<Piece> pieces;
    pieces.reserve(instances.size());
    for (const Instance& inst : instances) {
      pieces.push_back(decode(inst));
    }
    return merge(pieces, opts);
  }

 private:
  [[noreturn]] void io_fail(const std::string& reason) const { throw IoError(error_message(path_, reason)); }
  [[noreturn]] void invalid(const std::string& reason) const { throw InvalidInput(error_message(path_, reason)); }

  Eigen::Matrix4d local_transform(int n) const {
    const tinygltf::Node& node = model_.nodes[static_cast<std::size_t>(n)];
    const std::string where = "node " + std::to_string(n);
    Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
    if (!node.matrix.empty()) {
      if (node.matrix.size() != 16) {
        invalid(where + ": matrix needs 16 numbers");
      }
      for (int i = 0; i < 16; ++i) {
        M(i % 4, i / 4) = node.matrix[static_cast<std::size_t>(i)];  // column-major
      }
    } else {
      if (!node.translation.empty() && node.translation.size() != 3) {
        invalid(where + ": translation needs 3 numbers");
      }
      if (!node.rotation.empty() && node.rotation.size() != 4) {
        invalid(where + ": rotation needs 4 numbers");
      }
      if (!node.scale.empty() && node.scale.size() != 3) {
        invalid(where + ": scale needs 3 numbers");
      }
      Eigen::Affine3d A = Eigen::Affine3d::Identity();
      if (!node.translation.empty()) {
        A.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
      }
      if (!node.rotation.empty()) {
        Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
        if (!(q.norm() > 0) || !std::isfinite(q.norm())) {
          invalid(where + ": rotation is not a unit quaternion");
        }
        A.rotate(q.normalized());
      }
      if (!node.scale.empty()) {
        A.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
      }
      M = A.matrix();
    }
    if (!M.allFinite()) {
      invalid(where + " has a non-finite transform");
    }
    return M;
  }

  void add_mesh_instances(int mesh, const Eigen::Matrix4d& world, std::vector<Instance>& out) const {
    const auto& prims = model_.meshes[static_cast<std::size_t>(mesh)].primitives;
    for (std::size_t p = 0; p < prims.size(); ++p) {
      out.push_back({mesh, static_cast<int>(p), world});
    }
  }

  std::vector<Instance> collect_instances() const {
    std::vector<Instance> out;
    const int num_nodes = static_cast<int>(model_.nodes.size());
    const int num_meshes = static_cast<int>(model_.meshes.size());
    if (!model_.scenes.empty()) {
      const int scene = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (scene >= static_cast<int>(model_.scenes.size())) {
        invalid("scene " + std::to_string(scene) + " does not exist (" + std::to_string(model_.scenes.size()) +
                " scenes)");
      }
      // Iterative depth-first traversal; a node reached twice is a cycle or a second parent.
      std::vector<char> state(static_cast<std::size_t>(num_nodes), 0);  // 0 new, 1 on the path, 2 done
      struct Frame {
        int node;
        Eigen::Matrix4d world;
        std::size_t next_child;
      };
      std::vector<Frame> stack;
      auto enter = [&](int n, const Eigen::Matrix4d& parent, const std::string& from) {
        if (n < 0 || n >= num_nodes) {
          invalid(from + " refers to node " + std::to_string(n) + ", which does not exist");
        }
        if (state[n] == 1) {
          invalid("node hierarchy has a cycle through node " + std::to_string(n));
        }
        if (state[n] == 2) {
          invalid("node " + std::to_string(n) + " is reached twice (a glTF node has at most one parent)");
        }
        state[n] = 1;
        const Eigen::Matrix4d world = parent * local_transform(n);
        const int mesh = model_.nodes[static_cast<std::size_t>(n)].mesh;
        if (mesh >= num_meshes) {
          invalid("node " + std::to_string(n) + " refers to mesh " + std::to_string(mesh) + ", which does not exist");
        }
        if (mesh >= 0) {
          add_mesh_instances(mesh, world, out);
        }
        stack.push_back({n, world, 0});
      };
      for (const int root : model_.scenes[static_cast<std::size_t>(scene)].nodes) {
        enter(root, Eigen::Matrix4d::Identity(), "scene " + std::to_string(scene));
        while (!stack.empty()) {
          Frame& top = stack.back();
          const auto& children = model_.nodes[static_cast<std::size_t>(top.node)].children;
          if (top.next_child < children.size()) {
            const int child = children[top.next_child++];
            const Eigen::Matrix4d parent = top.world;  // copy: enter may reallocate the stack
            enter(child, parent, "node " + std::to_string(top.node));
          } else {
            state[top.node] = 2;
            stack.pop_back();
          }
        }
      }
    }
    if (out.empty()) {
      for (int m = 0; m < num_meshes; ++m) {
        add_mesh_instances(m, Eigen::Matrix4d::Identity(), out);
      }
    }
    return out;
  }

  /// Reads accessor `index` (detail::read_accessor) as count x components doubles.
  std::vector<double> read_accessor(int index, const std::string& what, std::size_t& count, int& components) const {
    detail::AccessorValues a = detail::read_accessor(model_, index, what, path_, data_bytes_);
    count = a.count;
    components = a.components;
    return std::move(a.values);
  }

  const tinygltf::Accessor& accessor(int index) const { return model_.accessors[static_cast<std::size_t>(index)]; }

  /// Reads an integer id attribute (_UNFURL_VERTEX / _UNFURL_UV) of a primitive of n vertices: values in [0, 2^24).
  std::vector<int> read_ids(int index, const std::string& what, int n) const {
    std::size_t count = 0;
    int comps = 0;
    std::vector<double> raw = read_accessor(index, what, count, comps);
    const tinygltf::Accessor& acc = accessor(index);
    if (comps != 1 || acc.normalized ||
        (acc.componentType != kFloat && acc.componentType != kU8 && acc.componentType != kU16 &&
         acc.componentType != kU32)) {
      invalid(what + " must be an unnormalized SCALAR of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT");
    }
    if (count != static_cast<std::size_t>(n)) {
      invalid(what + " has " + std::to_string(count) + " elements but POSITION has " + std::to_string(n));
    }
    std::vector<int> ids(raw.size());
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const double x = raw[i];
      if (!(x >= 0) || x >= 16777216.0 || x != std::floor(x)) {  // ids are global: below 2^24 (exact in float)
        invalid(what + " value " + std::to_string(x) + " at vertex " + std::to_string(i) +
                " is not an index below 2^24 = 16777216");
      }
      ids[i] = static_cast<int>(x);
    }
    return ids;
  }

  Piece decode(const Instance& inst) const {
    const tinygltf::Primitive& prim =
        model_.meshes[static_cast<std::size_t>(inst.mesh)].primitives[static_cast<std::size_t>(inst.primitive)];
    const std::string where = "mesh " + std::to_string(inst.mesh) + " primitive " + std::to_string(inst.primitive);
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      invalid(where + ": non-triangle primitive (mode " + std::to_string(mode) + ", " + mode_name(mode) + ")");
    }
    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) {
      invalid(where + " has no POSITION attribute");
    }

    Piece piece;
    std::size_t count = 0;
    int comps = 0;
    std::vector<double> P = read_accessor(pos_it->second, where + " POSITION", count, comps);
    {
      const tinygltf::Accessor& acc = accessor(pos_it->second);
      if (acc.componentType != kFloat || comps != 3) {
        invalid(where + " POSITION must be FLOAT VEC3, not " + component_name(acc.componentType) + " " +
                type_name(acc.type));
      }
    }
    const int n = static_cast<int>(count);
    piece.n = n;
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (!std::isfinite(P[i])) {
        invalid(where + ": vertex " + std::to_string(i / 3) + " has a non-finite coordinate (" + non_finite_name(P[i]) +
                ")");
      }
    }
    piece.P.resize(P.size());
    const Eigen::Matrix4d& W = inst.world;
    for (int i = 0; i < n; ++i) {
      const std::size_t o = 3 * static_cast<std::size_t>(i);
      const Eigen::Vector4d p = W * Eigen::Vector4d(P[o], P[o + 1], P[o + 2], 1.0);
      const double w = std::abs(p.w() - 1.0) < 1e-12 ? 1.0 : p.w();
      for (int c = 0; c < 3; ++c) {
        const double x = p[c] / w;
        if (!std::isfinite(x)) {
          invalid(where + ": vertex " + std::to_string(i) + " has a non-finite coordinate after its node transform");
        }
        piece.P[o + c] = x;
      }
    }

    // Indices.
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
      std::vector<double> raw = read_accessor(prim.indices, where + " indices", count, comps);
      const tinygltf::Accessor& acc = accessor(prim.indices);
      if (comps != 1 || acc.normalized ||
          (acc.componentType != kU8 && acc.componentType != kU16 && acc.componentType != kU32)) {
        invalid(where + " indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT, not " +
                component_name(acc.componentType) + " " + type_name(acc.type));
      }
      idx.resize(raw.size());
      for (std::size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] >= n) {
          invalid(where + ": index " + std::to_string(static_cast<long long>(raw[i])) + " out of range (" +
                  std::to_string(n) + " vertices)");
        }
        idx[i] = static_cast<std::uint32_t>(raw[i]);
      }
    } else {
      idx.resize(static_cast<std::size_t>(n));
      std::iota(idx.begin(), idx.end(), 0u);
    }
    const std::size_t m = idx.size();
    const bool flip = W.topLeftCorner<3, 3>().determinant() < 0;
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (flip) {
        std::swap(b, c);
      }
      piece.tri.insert(piece.tri.end(), {static_cast<int>(a), static_cast<int>(b), static_cast<int>(c)});
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      if (m % 3 != 0) {
        invalid(where + ": " + std::to_string(m) + " vertices for TRIANGLES is not a multiple of 3");
      }
      piece.tri.reserve(m);
      for (std::size_t i = 0; i < m; i += 3) {
        emit(idx[i], idx[i + 1], idx[i + 2]);
      }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < m; ++i) {
        const std::uint32_t a = idx[i], b = idx[i + 1 + i % 2], c = idx[i + 2 - i % 2];
        if (a != b && b != c && a != c) {
          emit(a, b, c);
        }
      }
    } else {
      for (std::size_t i = 1; i + 1 < m; ++i) {
        const std::uint32_t a = idx[i], b = idx[i + 1], c = idx[0];
        if (a != b && b != c && a != c) {
          emit(a, b, c);
        }
      }
    }

    // Texture coordinates.
    const auto uv_it = prim.attributes.find("TEXCOORD_0");
    if (uv_it != prim.attributes.end()) {
      std::vector<double> T = read_accessor(uv_it->second, where + " TEXCOORD_0", count, comps);
      const tinygltf::Accessor& acc = accessor(uv_it->second);
      const bool ok_type =
          acc.componentType == kFloat || ((acc.componentType == kU8 || acc.componentType == kU16) && acc.normalized);
      if (comps != 2 || !ok_type) {
        invalid(where + " TEXCOORD_0 must be VEC2 of FLOAT or normalized UNSIGNED_BYTE / UNSIGNED_SHORT");
      }
      if (count != static_cast<std::size_t>(n)) {
        invalid(where + " TEXCOORD_0 has " + std::to_string(count) + " elements but POSITION has " + std::to_string(n));
      }
      for (std::size_t i = 0; i < T.size(); ++i) {
        if (!std::isfinite(T[i])) {
          invalid(where + ": texture coordinate " + std::to_string(i / 2) + " is not finite (" + non_finite_name(T[i]) +
                  ")");
        }
        if (i % 2 == 1) {
          T[i] = 1.0 - T[i];
        }
        T[i] *= texcoord_scale_;
      }
      piece.uv = std::move(T);
    }
    const auto vid_it = prim.attributes.find("_UNFURL_VERTEX");
    if (vid_it != prim.attributes.end()) {
      piece.vid = read_ids(vid_it->second, where + " _UNFURL_VERTEX", n);
    }
    const auto uvid_it = prim.attributes.find("_UNFURL_UV");
    if (uvid_it != prim.attributes.end() && !piece.uv.empty()) {
      piece.uvid = read_ids(uvid_it->second, where + " _UNFURL_UV", n);
    }
    return piece;
  }

  /// The rows of a table from (id, value) pairs: ids are global across the primitives read, and the
  /// distinct ids in increasing order become rows 0, 1, ... (so that one primitive read alone, whose
  /// ids need not start at 0, gets its own rows). row_of[p][i]: the row of piece p's vertex i.
  template <int Cols>
  Eigen::Matrix<double, Eigen::Dynamic, Cols, Eigen::RowMajor> gather(const std::vector<Piece>& pieces, bool uv,
                                                                      std::vector<std::vector<int>>& row_of) const {
    std::vector<int> ids_used;
    for (const Piece& pc : pieces) {
      const std::vector<int>& ids = uv ? pc.uvid : pc.vid;
      ids_used.insert(ids_used.end(), ids.begin(), ids.end());
    }
    std::sort(ids_used.begin(), ids_used.end());
    ids_used.erase(std::unique(ids_used.begin(), ids_used.end()), ids_used.end());
    const int total = static_cast<int>(ids_used.size());
    Eigen::Matrix<double, Eigen::Dynamic, Cols, Eigen::RowMajor> out(total, Cols);
    std::vector<char> seen(static_cast<std::size_t>(total), 0);
    row_of.assign(pieces.size(), {});
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const Piece& pc = pieces[p];
      const std::vector<int>& ids = uv ? pc.uvid : pc.vid;
      const std::vector<double>& val = uv ? pc.uv : pc.P;
      row_of[p].resize(static_cast<std::size_t>(pc.n));
      for (int i = 0; i < pc.n; ++i) {
        const int row = static_cast<int>(std::lower_bound(ids_used.begin(), ids_used.end(), ids[i]) - ids_used.begin());
        row_of[p][static_cast<std::size_t>(i)] = row;
        if (seen[row]) {
          continue;
        }
        seen[row] = 1;
        for (int c = 0; c < Cols; ++c) {
          out(row, c) = val[static_cast<std::size_t>(i) * Cols + c];
        }
      }
    }
    return out;
  }

  TriMesh merge(const std::vector<Piece>& pieces, const GltfReadOptions& opts) const {
    const bool all_uv = std::all_of(pieces.begin(), pieces.end(), [](const Piece& p) { return !p.uv.empty(); });
    const bool all_vid =
        std::all_of(pieces.begin(), pieces.end(), [](const Piece& p) { return !p.vid.empty() || p.n == 0; });
    const bool all_uvid =
        all_uv && std::all_of(pieces.begin(), pieces.end(), [](const Piece& p) { return !p.uvid.empty() || p.n == 0; });
    long long total_long = 0, faces_long = 0;
    for (const Piece& p : pieces) {
      total_long += p.n;
      faces_long += static_cast<long long>(p.tri.size() / 3);
    }
    if (total_long > std::numeric_limits<int>::max() / 4 || faces_long > std::numeric_limits<int>::max() / 4) {
      invalid("too many vertices or faces");
    }
    const int total = static_cast<int>(total_long);
    const int nf = static_cast<int>(faces_long);

    // Global glTF vertex numbering: piece p's vertex i is gbase[p] + i.
    std::vector<int> gbase;
    std::vector<double> P, UVraw;
    P.reserve(3 * static_cast<std::size_t>(total));
    for (const Piece& p : pieces) {
      gbase.push_back(static_cast<int>(P.size() / 3));
      P.insert(P.end(), p.P.begin(), p.P.end());
      if (all_uv) {
        UVraw.insert(UVraw.end(), p.uv.begin(), p.uv.end());
      }
    }
    // vertex_of[g]: TriMesh vertex of glTF vertex g.
    std::vector<int> vertex_of(static_cast<std::size_t>(total));
    TriMesh mesh;
    if (all_vid) {
      std::vector<std::vector<int>> row_of;
      mesh.V = gather<3>(pieces, false, row_of);
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        for (int i = 0; i < pieces[p].n; ++i) {
          vertex_of[gbase[p] + i] = row_of[p][static_cast<std::size_t>(i)];
        }
      }
    } else if (opts.weld_by_position) {
      int nv = 0;
      vertex_of = detail::first_occurrence_ids(
          total,
          [&](int a, int b) {
            const double* pa = &P[3 * static_cast<std::size_t>(a)];
            const double* pb = &P[3 * static_cast<std::size_t>(b)];
            return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
          },
          nv);
      mesh.V.resize(nv, 3);
      for (int g = total - 1; g >= 0; --g) {
        for (int c = 0; c < 3; ++c) {
          mesh.V(vertex_of[g], c) = P[3 * static_cast<std::size_t>(g) + c];
        }
      }
    } else {
      std::iota(vertex_of.begin(), vertex_of.end(), 0);
      mesh.V = Eigen::Map<const MatrixX3d>(P.data(), total, 3);
    }

    mesh.F.resize(nf, 3);
    {
      int f = 0;
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        const auto& tri = pieces[p].tri;
        for (std::size_t i = 0; i < tri.size(); i += 3, ++f) {
          for (int k = 0; k < 3; ++k) {
            mesh.F(f, k) = vertex_of[gbase[p] + tri[i + k]];
          }
        }
      }
    }
    if (!all_uv) {
      return mesh;
    }

    std::vector<int> uv_of(static_cast<std::size_t>(total));
    if (all_uvid) {
      std::vector<std::vector<int>> row_of;
      mesh.UV = gather<2>(pieces, true, row_of);
      for (std::size_t p = 0; p < pieces.size(); ++p) {
        for (int i = 0; i < pieces[p].n; ++i) {
          uv_of[gbase[p] + i] = row_of[p][static_cast<std::size_t>(i)];
        }
      }
    } else if (all_vid || opts.weld_by_position) {
      // One UV entry per (vertex, u, v).
      int nuv = 0;
      uv_of = detail::first_occurrence_ids(
          total,
          [&](int a, int b) {
            if (vertex_of[a] != vertex_of[b]) {
              return vertex_of[a] < vertex_of[b];
            }
            const double* ta = &UVraw[2 * static_cast<std::size_t>(a)];
            const double* tb = &UVraw[2 * static_cast<std::size_t>(b)];
            return std::lexicographical_compare(ta, ta + 2, tb, tb + 2);
          },
          nuv);
      mesh.UV.resize(nuv, 2);
      for (int g = total - 1; g >= 0; --g) {
        for (int c = 0; c < 2; ++c) {
          mesh.UV(uv_of[g], c) = UVraw[2 * static_cast<std::size_t>(g) + c];
        }
      }
    } else {
      std::iota(uv_of.begin(), uv_of.end(), 0);
      mesh.UV = Eigen::Map<const MatrixX2d>(UVraw.data(), total, 2);
    }
    mesh.FUV.resize(nf, 3);
    int f = 0;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const auto& tri = pieces[p].tri;
      for (std::size_t i = 0; i < tri.size(); i += 3, ++f) {
        for (int k = 0; k < 3; ++k) {
          mesh.FUV(f, k) = uv_of[gbase[p] + tri[i + k]];
        }
      }
    }
    return mesh;
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  std::size_t data_bytes_;  // bytes of the file and of every buffer it loaded
  double texcoord_scale_ = 1;  // TEXCOORD_0 units per UV unit: asset.extras.unfurl_texcoord_0_mm, else 1
};

bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;  // geometry only: images are not decoded
}

/// External buffers: tinygltf's own callbacks open what the URI names with fopen and ifstream, so a
/// directory gave std::bad_alloc and a FIFO (/dev/stdin) would block. Only regular files are read.
bool external_file_exists(const std::string& file, void*) {
  std::error_code ec;
  return std::filesystem::exists(file, ec);
}

std::string external_file_path(const std::string& file, void*) { return file; }

bool read_external_file(std::vector<unsigned char>* out, std::string* err, const std::string& file, void*) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) {
    if (err != nullptr) *err += "not a regular file";
    return false;
  }
  try {
    const std::string b = read_file_bytes(file);
    out->assign(b.begin(), b.end());
  } catch (const IoError& e) {
    if (err != nullptr) *err += e.what();
    return false;
  }
  return true;
}

std::string first_line(const std::string& s) {
  std::string out;
  for (const char c : s) {
    if (c == '\n' || c == '\r') {
      if (!out.empty()) {
        break;
      }
      continue;
    }
    out += c;
  }
  while (!out.empty() && (out.back() == ' ' || out.back() == '.')) {
    out.pop_back();
  }
  return out.empty() ? std::string("unknown error") : out;
}

}  // namespace

TriMesh read_gltf(const std::string& path, const GltfReadOptions& opts) {
  return read_gltf_bytes(read_file_bytes(path), path, opts);
}

TriMesh read_gltf_bytes(const std::string& bytes, const std::string& path, const GltfReadOptions& opts) {
  if (bytes.empty()) {
    throw IoError(error_message(path, "empty file"));
  }
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) {
    throw IoError(error_message(path, "file too large (4 GiB or more)"));
  }
  const bool binary = detail::has_glb_magic(bytes);
  if (!binary && mesh_file_extension(path) == ".glb") {
    throw IoError(error_message(path, "not a glTF binary (bad magic)"));
  }

  std::string base_dir = std::filesystem::path(path).parent_path().string();
  if (base_dir.empty()) {
    base_dir = ".";
  }
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(skip_image, nullptr);
  loader.SetFsCallbacks({external_file_exists, external_file_path, read_external_file, nullptr, nullptr});
  tinygltf::Model model;
  std::string err, warn;
  bool ok = false;
  if (binary) {
    const std::size_t length = detail::check_glb_container(path, bytes);
    detail::check_glb_buffers(path, bytes);
    ok = loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(length), base_dir);
  } else {
    ok = loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                    base_dir);
  }
  if (!ok) {
    const bool draco = bytes.find("KHR_draco_mesh_compression") != std::string::npos;
    throw IoError(error_message(
        path, "cannot load glTF: " + first_line(err) + (draco ? " (Draco-compressed meshes are not supported)" : "")));
  }
  for (const std::string& ext : model.extensionsRequired) {
    if (ext == "KHR_draco_mesh_compression" || ext == "EXT_meshopt_compression" || ext == "KHR_mesh_quantization") {
      throw InvalidInput(error_message(path, "requires unsupported extension " + ext));
    }
  }
  return GltfReader(path, model, bytes.size()).read(opts);
}

}  // namespace unfurl
