#include "core/io/mesh_file.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/io/obj.h"
#include "core/io/off.h"
#include "core/io/ply.h"
#include "core/io/stl.h"
#include "core/mesh/validate.h"

namespace unfurl {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

[[noreturn]] void unknown_extension(const std::string& path, const char* expected) {
  const std::string ext = mesh_file_extension(path);
  throw IoError(error_message(path, "unknown mesh format '" + (ext.empty() ? std::string("(no extension)") : ext) +
                                        "' (expected " + expected + ")"));
}

}  // namespace

std::string mesh_file_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) {
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return ext;
}

std::string read_file_bytes(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw IoError(error_message(path, "is a directory"));
  }
  errno = 0;
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) {
    throw IoError(error_message(path, std::string("cannot open (") + std::strerror(errno) + ")"));
  }
  std::string bytes;
  char buf[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buf, 1, sizeof buf, f.get());
    bytes.append(buf, n);
    if (n < sizeof buf) {
      break;
    }
  }
  if (std::ferror(f.get())) {
    throw IoError(error_message(path, std::string("read error (") + std::strerror(errno) + ")"));
  }
  return bytes;
}

void write_file_bytes(const std::string& path, std::string_view bytes) {
  errno = 0;
  File f(std::fopen(path.c_str(), "wb"));
  if (!f) {
    throw IoError(error_message(path, std::string("cannot open for writing (") + std::strerror(errno) + ")"));
  }
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size()) {
    throw IoError(error_message(path, std::string("write error (") + std::strerror(errno) + ")"));
  }
  std::FILE* raw = f.release();
  if (std::fclose(raw) != 0) {
    throw IoError(error_message(path, std::string("write error (") + std::strerror(errno) + ")"));
  }
}

void require_writable(const TriMesh& mesh, const std::string& path) {
  require_valid_indices(mesh, path);
  for (int v = 0; v < mesh.num_vertices(); ++v) {
    for (int c = 0; c < 3; ++c) {
      if (!std::isfinite(mesh.V(v, c))) {
        throw InvalidInput(error_message(path, "vertex " + std::to_string(v) + " has a non-finite coordinate (" +
                                                   (std::isnan(mesh.V(v, c)) ? "NaN"
                                                    : mesh.V(v, c) > 0       ? "Inf"
                                                                             : "-Inf") +
                                                   ")"));
      }
    }
  }
  for (int t = 0; t < mesh.UV.rows(); ++t) {
    for (int c = 0; c < 2; ++c) {
      if (!std::isfinite(mesh.UV(t, c))) {
        throw InvalidInput(error_message(path, "UV " + std::to_string(t) + " has a non-finite coordinate (" +
                                                   (std::isnan(mesh.UV(t, c)) ? "NaN"
                                                    : mesh.UV(t, c) > 0       ? "Inf"
                                                                              : "-Inf") +
                                                   ")"));
      }
    }
  }
}

namespace {
MeshFileContent read_mesh_as_stored(const std::string& path, const MeshReadOptions& opts) {
  const std::string ext = mesh_file_extension(path);
  if (ext == ".obj") {
    return {read_obj(path), {}};
  }
  if (ext == ".off") {
    return {read_off(path), {}};
  }
  if (ext == ".gltf" || ext == ".glb") {
    return {read_gltf(path, opts.gltf), {}};
  }
  if (ext == ".stl") {
    return {read_stl(path), {}};
  }
  if (ext == ".ply") {
    return read_ply_file(path);
  }
  unknown_extension(path, ".obj, .off, .gltf, .glb, .stl or .ply");
}
}  // namespace

MeshFileContent read_mesh_file(const std::string& path, const MeshReadOptions& opts) {
  MeshFileContent c = read_mesh_as_stored(path, opts);
  scale_to_millimetres(c.mesh, opts.units.value_or(default_length_unit(path)));
  return c;
}

TriMesh read_mesh(const std::string& path, const MeshReadOptions& opts) { return read_mesh_file(path, opts).mesh; }

LengthUnit default_length_unit(const std::string& path) {
  const std::string ext = mesh_file_extension(path);
  return ext == ".gltf" || ext == ".glb" ? LengthUnit::m : LengthUnit::mm;
}

void write_mesh(const std::string& path, const TriMesh& mesh) { write_file_bytes(path, encode_mesh(mesh, path)); }

bool is_mesh_write_extension(const std::string& ext) {
  return ext == ".obj" || ext == ".off" || ext == ".gltf" || ext == ".glb";
}

std::string encode_mesh(const TriMesh& mesh, const std::string& name, const std::string& format) {
  const std::string ext = format.empty() ? mesh_file_extension(name) : format;
  if (ext == ".obj") {
    return obj_text(mesh, name);
  }
  if (ext == ".off") {
    return off_text(mesh, name);
  }
  if (ext == ".gltf" || ext == ".glb") {
    TriMesh metres = mesh;  // glTF's unit (specification section 3.4)
    metres.V /= millimetres_per_unit(LengthUnit::m);
    return gltf_bytes(metres, ext == ".glb", name);
  }
  unknown_extension(name, ".obj, .off, .gltf or .glb");
}

}  // namespace unfurl
