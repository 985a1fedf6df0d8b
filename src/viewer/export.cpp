#include "export.h"

#include <cctype>
#include <cstdio>
#include <filesystem>

#include "cli/parse/output_file.h"
#include "core/io/gltf_flattening.h"
#include "core/io/gltf_tile_image.h"
#include "core/io/mesh_file.h"
#include "render/hud.h"
#include "core/error.h"

namespace unfurl::viewer {

void export_flattening(const Flattening& flat, const std::string& path, const GltfChoice& gltf) {
  const TriMesh mesh = assembled_mesh(flat);
  if (mesh.num_faces() == 0) throw InvalidInput(error_message(path, "nothing to export (no piece flattened)"));
  cli::OutputSet out;
  out.declare("export", path, cli::OutputKind::mesh);
  const std::string ext = mesh_file_extension(path);
  if (ext == ".gltf" || ext == ".glb") {
    GltfExportOptions o;  // the texture shown: a checker (two squares a tile) or the image (one square)
    const double extent = (mesh.V.colwise().maxCoeff() - mesh.V.colwise().minCoeff()).maxCoeff();
    const double square = gltf.square_mm > 0 ? gltf.square_mm : render::default_square(extent);
    o.layout = gltf.layout;
    o.tile_mm = gltf.image_path.empty() ? 2 * square : square;
    if (!gltf.image_path.empty()) o.image = read_gltf_tile_image(gltf.image_path);
    out.write(path, gltf_flattening_bytes(flat, ext == ".glb", path, o));
  } else {
    out.write(path, cli::mesh_output_bytes(mesh, path));
  }
  out.commit();
}

GltfChoice shown_gltf_choice(const render::TextureStyle& shown, const std::string& image_path, GltfLayout layout) {
  GltfChoice c;
  c.layout = layout;
  c.square_mm = shown.square;
  if (shown.kind == render::TextureKind::image) c.image_path = image_path;
  return c;
}

std::string gltf_choice_line(const GltfChoice& choice) {
  char square[32];
  std::snprintf(square, sizeof square, "%.3g mm", choice.square_mm);
  const std::string layout = " (" + gltf_layout_name(choice.layout) + ")";
  if (choice.image_path.empty()) return "glTF texture: checker of " + std::string(square) + " squares" + layout;
  return "glTF texture: " + std::filesystem::path(choice.image_path).filename().string() + " over " + square + layout;
}

void save_screenshot(const render::Image& image, const std::string& path) {
  cli::OutputSet out;
  out.declare("screenshot", path, cli::OutputKind::png);
  out.write(path, render::png_bytes(image, path));
  out.commit();
}

std::string next_free_path(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return path;
  const std::filesystem::path p(path);
  std::string stem = p.stem().string();
  // "name-3" continues as name-4, not name-3-2.
  if (const auto dash = stem.rfind('-'); dash != std::string::npos && dash + 1 < stem.size() &&
                                         stem.find_first_not_of("0123456789", dash + 1) == std::string::npos)
    stem.resize(dash);
  for (int k = 2;; ++k) {
    const std::filesystem::path q = p.parent_path() / (stem + "-" + std::to_string(k) + p.extension().string());
    if (!std::filesystem::exists(q, ec)) return q.string();
  }
}

std::string suggest_output_path(const std::string& source, const std::string& method, const std::string& ext,
                                const std::string& dir) {
  std::string stem = std::filesystem::path(source).stem().string() + "_" + method;
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_' && c != '.') c = '_';
  const std::filesystem::path base = dir.empty() ? std::filesystem::path() : std::filesystem::path(dir);
  return next_free_path((base / (stem + ext)).string());
}

std::string follow_suggestion(const std::string& path, const std::string& last_suggestion,
                              const std::string& suggestion) {
  return path.empty() || path == last_suggestion ? suggestion : path;
}

}  // namespace unfurl::viewer
