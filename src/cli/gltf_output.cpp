#include "cli/gltf_output.h"

#include "cli/parse/usage_error.h"
#include "cli/texture_spec.h"
#include "core/error.h"
#include "core/io/gltf_flattening.h"
#include "core/io/gltf_tile_image.h"
#include "core/io/mesh_file.h"
#include "render/hud.h"

namespace unfurl::cli {

std::vector<std::string> gltf_valued_flags() { return {"--texture", "--gltf-layout"}; }

const char* const kGltfHelp =
    "  --texture T       glTF output: the material's texture, checker:<mm> (a checker of <mm> squares)\n"
    "                    or an image file (PNG/JPEG), FILE.png:<mm> for its tile size; without <mm>\n"
    "                    the square `unfurl render` chooses (about 12 across the surface). TEXCOORD_0\n"
    "                    counts tiles (REPEAT sampler: the texture shows at its true size), TEXCOORD_1\n"
    "                    is the layout in [0,1] for baking; positions are in metres\n"
    "  --gltf-layout L   glTF output: 3d (the surface, default), flat (the pattern in the z = 0 plane)\n"
    "                    or both (scene 0 the surface, scene 1 the pattern); a node per piece\n";

namespace {

bool is_gltf(const std::string& out) {
  const std::string ext = mesh_file_extension(out);
  return ext == ".gltf" || ext == ".glb";
}

GltfLayout layout_flag(const ParsedArgs& a) {
  const auto l = a.value("--gltf-layout");
  if (!l) return GltfLayout::surface;
  const auto layout = gltf_layout_from_name(*l);
  if (!layout) throw UsageError("--gltf-layout: '" + *l + "' is not 3d, flat or both");
  return *layout;
}

}  // namespace

void check_gltf_flags(const ParsedArgs& a, const std::string& out) {
  for (const std::string& flag : gltf_valued_flags())
    if (a.value(flag) && !is_gltf(out)) throw UsageError(flag + " applies to glTF output: give --out FILE.glb or FILE.gltf");
  layout_flag(a);
  if (auto t = a.value("--texture")) {
    const TextureSpec spec = parse_texture_spec(*t);
    if (spec.kind == "stripes" || spec.kind == "grid")
      throw UsageError("--texture " + spec.kind + ": the glTF export draws checker:<mm> or an image file");
    if (spec.kind != "checker") read_gltf_tile_image(spec.kind);
  }
}

std::string gltf_output_bytes(const Flattening& f, const ParsedArgs& a, const std::string& out) {
  const TextureSpec spec = a.value("--texture") ? parse_texture_spec(*a.value("--texture")) : TextureSpec{};
  const double square = spec.square_mm > 0 ? spec.square_mm : default_checker_square(f);
  GltfExportOptions o;
  o.layout = layout_flag(a);
  o.tile_mm = spec.kind == "checker" ? 2 * square : square;
  if (spec.kind != "checker") o.image = read_gltf_tile_image(spec.kind);
  return gltf_flattening_bytes(f, mesh_file_extension(out) == ".glb", out, o);
}

double default_checker_square(const Flattening& f) {
  const TriMesh mesh = assembled_mesh(f);
  Eigen::AlignedBox3d box3;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) box3.extend(Eigen::Vector3d(mesh.V.row(i).transpose()));
  Eigen::AlignedBox2d box2;
  for (Eigen::Index i = 0; i < mesh.UV.rows(); ++i) box2.extend(Eigen::Vector2d(mesh.UV.row(i).transpose()));
  const auto extent = [](const auto& box) { return box.isEmpty() ? 0.0 : box.sizes().maxCoeff(); };
  return render::default_square(f.uv_scale_is_physical ? extent(box3) : extent(box2));
}

}  // namespace unfurl::cli
