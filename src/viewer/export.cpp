#include "export.h"

#include "core/error.h"
#include "core/io/mesh_file.h"

namespace unfurl::viewer {

void export_flattening(const Flattening& flat, const std::string& path) {
  if (flat.mesh.num_faces() == 0) throw InvalidInput(error_message(path, "nothing to export (no piece flattened)"));
  write_mesh(path, flat.mesh);
}

}  // namespace unfurl::viewer
