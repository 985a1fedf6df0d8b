#include "core/io/gltf_flattening.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/error.h"
#include "core/flatten/charts/chart_name.h"
#include "core/io/gltf_buffer.h"
#include "core/io/gltf_corners.h"
#include "core/io/gltf_document.h"
#include "core/io/png_encode.h"

namespace unfurl {

namespace {

using detail::add_accessor;
using detail::add_buffer_view;

constexpr std::size_t kMaxExactFloatInt = 16777216;  // 2^24

/// The checker tile: 2 x 2 squares of `px` pixels, light at the lower left and upper right.
std::string checker_png(int px) {
  const int n = 2 * px;
  std::vector<unsigned char> rgb(static_cast<std::size_t>(n) * n * 3);
  const unsigned char light[3] = {240, 240, 235}, dark[3] = {41, 46, 56};  // render TextureStyle's colours
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      // Row y from the top is t = y / n; v = 1 - t, so the lower half (y >= px) holds v in [0, 1/2).
      const bool is_light = (x < px) == (y >= px);
      for (int c = 0; c < 3; ++c) rgb[(static_cast<std::size_t>(y) * n + x) * 3 + c] = is_light ? light[c] : dark[c];
    }
  }
  return encode_png_rgb(n, n, rgb);
}

/// Unit area-weighted normals of the source vertices over every chart's faces; (0, 0, 1) where none.
MatrixX3d source_normals(const Flattening& f) {
  MatrixX3d N = MatrixX3d::Zero(f.source_V.rows(), 3);
  for (const Chart& c : f.charts) {
    for (Eigen::Index t = 0; t < c.mesh.F.rows(); ++t) {
      int s[3];
      for (int k = 0; k < 3; ++k) s[k] = c.source_vertex[static_cast<std::size_t>(c.mesh.F(t, k))];
      const Eigen::Vector3d a = f.source_V.row(s[0]), b = f.source_V.row(s[1]), d = f.source_V.row(s[2]);
      const Eigen::Vector3d n = (b - a).cross(d - a);
      for (int k = 0; k < 3; ++k) N.row(s[k]) += n.transpose();
    }
  }
  for (Eigen::Index v = 0; v < N.rows(); ++v) {
    const double len = N.row(v).norm();
    if (len > 0 && std::isfinite(len)) {
      N.row(v) /= len;
    } else {
      N.row(v) << 0, 0, 1;
    }
  }
  return N;
}

struct Writer {
  const Flattening& f;
  const std::string& name;
  const GltfExportOptions& opts;
  tinygltf::Model model;

  [[noreturn]] void invalid(const std::string& reason) const { throw InvalidInput(error_message(name, reason)); }

  float finite_float(double x, const std::string& what) const {
    const float v = static_cast<float>(x);
    if (!std::isfinite(v)) invalid(what + " is not finite in float (" + std::to_string(x) + ")");
    return v;
  }

  int add_image(const std::string& bytes, const std::string& mime, const std::string& image_name) {
    tinygltf::Image img;
    img.name = image_name;
    img.mimeType = mime;
    img.bufferView = add_buffer_view(model, bytes, 0);
    model.images.push_back(img);
    return static_cast<int>(model.images.size()) - 1;
  }

  int add_texture(int image, int sampler) {
    tinygltf::Texture tex;
    tex.source = image;
    tex.sampler = sampler;
    model.textures.push_back(tex);
    return static_cast<int>(model.textures.size()) - 1;
  }

  int add_sampler(int wrap, int min_filter) {
    tinygltf::Sampler s;
    s.magFilter = TINYGLTF_TEXTURE_FILTER_LINEAR;
    s.minFilter = min_filter;
    s.wrapS = s.wrapT = wrap;
    model.samplers.push_back(s);
    return static_cast<int>(model.samplers.size()) - 1;
  }

  void add_material() {
    const int repeat = add_sampler(TINYGLTF_TEXTURE_WRAP_REPEAT, TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR);
    const int clamp = add_sampler(TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE, TINYGLTF_TEXTURE_FILTER_LINEAR);
    const int tile = opts.image ? add_image(opts.image->bytes, opts.image->mime_type, opts.image->name)
                                : add_image(checker_png(opts.checker_square_px), "image/png", "checker");
    const int white = add_image(encode_png_rgb(1, 1, {255, 255, 255}), "image/png", "no occlusion");
    tinygltf::Material m;
    m.name = opts.image ? opts.image->name : "checker";
    m.pbrMetallicRoughness.baseColorTexture.index = add_texture(tile, repeat);
    m.pbrMetallicRoughness.baseColorTexture.texCoord = 0;
    m.pbrMetallicRoughness.metallicFactor = 0;
    m.pbrMetallicRoughness.roughnessFactor = 1;
    m.occlusionTexture.index = add_texture(white, clamp);
    m.occlusionTexture.texCoord = 1;
    m.doubleSided = true;
    model.materials.push_back(m);
  }

  std::string bytes(bool binary) {
    if (opts.layout != GltfLayout::flat && f.source_V.rows() == 0) invalid("the flattening has no source vertices");
    if (f.charts.empty()) invalid("cannot write a flattening without pieces to glTF");
    if (!(opts.tile_mm > 0) || !std::isfinite(opts.tile_mm))
      invalid("texture tile " + std::to_string(opts.tile_mm) + " must be positive");
    model = detail::new_gltf_model();
    tinygltf::Value::Object extras;
    extras["unfurl_texcoord_0_mm"] = tinygltf::Value(opts.tile_mm);
    model.asset.extras = tinygltf::Value(extras);
    add_material();

    // The layout's bounding box, for TEXCOORD_1.
    std::vector<MatrixX2d> placed(f.charts.size());
    Eigen::AlignedBox2d box;
    for (std::size_t k = 0; k < f.charts.size(); ++k) {
      const Chart& c = f.charts[k];
      if (!c.mesh.has_uv() || c.mesh.F.rows() == 0) invalid(chart_name(c, k) + " has no faces or no flat coordinates");
      placed[k] = c.placement.apply(c.mesh.UV);
      for (Eigen::Index i = 0; i < placed[k].rows(); ++i) box.extend(Eigen::Vector2d(placed[k].row(i).transpose()));
    }
    const double side = box.isEmpty() ? 1.0 : std::max(box.sizes().maxCoeff(), 1e-300);
    const MatrixX3d normals = source_normals(f);

    std::vector<int> surface_nodes, flat_nodes;
    std::size_t uv_base = 0;
    for (std::size_t k = 0; k < f.charts.size(); ++k) {
      const Chart& c = f.charts[k];
      const std::string piece = chart_name(c, k);
      const int nt = static_cast<int>(c.mesh.UV.rows());
      // glTF vertices: the distinct (vertex, UV) corners, in corner order.
      const detail::GltfCorners corners = detail::gltf_corners(c.mesh.F, c.mesh.FUV, nt);
      const std::vector<int>& gv = corners.vertex;
      const std::vector<int>& gt = corners.uv;
      const std::vector<std::uint32_t>& indices = corners.indices;
      if (f.source_V.rows() > static_cast<Eigen::Index>(kMaxExactFloatInt) || uv_base + nt > kMaxExactFloatInt)
        invalid("too many vertices or UVs for glTF (at most 2^24 = 16777216)");
      const std::size_t n = gv.size();
      std::vector<float> P3(3 * n), N3(3 * n), Pf(3 * n), Nf(3 * n), T0(2 * n), T1(2 * n), vid(n), uvid(n);
      for (std::size_t g = 0; g < n; ++g) {
        const int s = c.source_vertex[static_cast<std::size_t>(gv[g])];
        const Eigen::Vector2d uv = placed[k].row(gt[g]).transpose();
        for (int d = 0; d < 3; ++d) {
          P3[3 * g + d] = finite_float(f.source_V(s, d) / 1000.0, piece + ": vertex " + std::to_string(s));
          N3[3 * g + d] = static_cast<float>(normals(s, d));
          Nf[3 * g + d] = d == 2 ? 1.0f : 0.0f;
        }
        const std::string where = piece + ": UV " + std::to_string(gt[g]);
        Pf[3 * g] = finite_float(uv.x() / 1000.0, where);
        Pf[3 * g + 1] = finite_float(uv.y() / 1000.0, where);
        Pf[3 * g + 2] = 0.0f;
        T0[2 * g] = finite_float(uv.x() / opts.tile_mm, where);
        T0[2 * g + 1] = finite_float(1.0 - uv.y() / opts.tile_mm, where);
        T1[2 * g] = static_cast<float>((uv.x() - box.min().x()) / side);
        T1[2 * g + 1] = static_cast<float>(1.0 - (uv.y() - box.min().y()) / side);
        vid[g] = static_cast<float>(s);
        uvid[g] = static_cast<float>(uv_base + static_cast<std::size_t>(gt[g]));
      }
      uv_base += static_cast<std::size_t>(nt);

      tinygltf::Primitive prim;
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      prim.material = 0;
      prim.indices = detail::add_indices(model, indices, n);
      const auto vec2 = [&](const std::vector<float>& v) {
        return add_accessor(model, v, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, TINYGLTF_TARGET_ARRAY_BUFFER);
      };
      const auto scalar = [&](const std::vector<float>& v) {
        return add_accessor(model, v, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, TINYGLTF_TARGET_ARRAY_BUFFER);
      };
      const auto vec3 = [&](const std::vector<float>& v) {
        return add_accessor(model, v, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, TINYGLTF_TARGET_ARRAY_BUFFER);
      };
      prim.attributes["TEXCOORD_0"] = vec2(T0);
      prim.attributes["TEXCOORD_1"] = vec2(T1);
      prim.attributes["_UNFURL_VERTEX"] = scalar(vid);
      prim.attributes["_UNFURL_UV"] = scalar(uvid);

      const auto add_piece = [&](const std::vector<float>& P, const std::vector<float>& N, std::vector<int>& nodes,
                                 int indices_accessor) {
        tinygltf::Primitive p = prim;
        p.indices = indices_accessor;
        p.attributes["POSITION"] = detail::add_positions(model, P);
        p.attributes["NORMAL"] = vec3(N);
        tinygltf::Mesh mesh;
        mesh.name = piece;
        mesh.primitives.push_back(std::move(p));
        model.meshes.push_back(std::move(mesh));
        tinygltf::Node node;
        node.name = piece;
        node.mesh = static_cast<int>(model.meshes.size()) - 1;
        model.nodes.push_back(std::move(node));
        nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
      };
      if (opts.layout != GltfLayout::flat) add_piece(P3, N3, surface_nodes, prim.indices);
      if (opts.layout != GltfLayout::surface) {
        // A mirrored piece's layout triangles are clockwise: turned back to face +z, as its normal.
        int flat_indices = prim.indices;
        if (c.placement.mirror) {
          std::vector<std::uint32_t> turned = indices;
          for (std::size_t t = 0; t < turned.size(); t += 3) std::swap(turned[t + 1], turned[t + 2]);
          flat_indices = detail::add_indices(model, turned, n);
        }
        add_piece(Pf, Nf, flat_nodes, flat_indices);
      }
    }
    if (!surface_nodes.empty()) {
      tinygltf::Scene s;
      s.name = "surface";
      s.nodes = surface_nodes;
      model.scenes.push_back(s);
    }
    if (!flat_nodes.empty()) {
      tinygltf::Scene s;
      s.name = "pattern";
      s.nodes = flat_nodes;
      model.scenes.push_back(s);
    }
    model.defaultScene = 0;
    return detail::gltf_document_bytes(model, binary, name, "flattening");
  }
};

}  // namespace

std::string gltf_layout_name(GltfLayout layout) {
  switch (layout) {
    case GltfLayout::surface:
      return "3d";
    case GltfLayout::flat:
      return "flat";
    case GltfLayout::both:
      return "both";
  }
  return "3d";
}

std::optional<GltfLayout> gltf_layout_from_name(const std::string& name) {
  for (GltfLayout l : {GltfLayout::surface, GltfLayout::flat, GltfLayout::both})
    if (name == gltf_layout_name(l)) return l;
  return std::nullopt;
}

std::string gltf_flattening_bytes(const Flattening& f, bool binary, const std::string& name,
                                  const GltfExportOptions& opts) {
  Writer w{f, name, opts, {}};
  return w.bytes(binary);
}

}  // namespace unfurl
