#include "core/io/gltf_document.h"

#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace unfurl::detail {

tinygltf::Model new_gltf_model() {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "unfurl";
  model.buffers.resize(1);
  return model;
}

std::string gltf_document_bytes(tinygltf::Model& model, bool binary, const std::string& name, const std::string& what) {
  std::vector<unsigned char>& bin = model.buffers.at(0).data;
  bin.resize((bin.size() + 3) / 4 * 4, 0);
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/true, /*writeBinary=*/binary) || !out)
    throw IoError(error_message(name, "tinygltf could not serialise the glTF document"));
  std::string bytes = std::move(out).str();
  if (binary && bytes.size() > std::numeric_limits<std::uint32_t>::max())
    throw InvalidInput(error_message(name, what + " too large for a glTF binary (4 GiB)"));
  return bytes;
}

}  // namespace unfurl::detail
