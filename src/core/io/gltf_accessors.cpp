#include "core/io/gltf_accessors.h"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <limits>
#include <utility>

#include "core/error.h"

namespace unfurl::detail {

namespace {

static_assert(std::endian::native == std::endian::little, "glTF buffers are little-endian");

constexpr int kFloat = kGltfFloat;
constexpr int kU8 = kGltfU8;
constexpr int kU16 = kGltfU16;
constexpr int kU32 = kGltfU32;
constexpr int kI8 = kGltfI8;
constexpr int kI16 = kGltfI16;

[[noreturn]] void io_fail(const std::string& path, const std::string& reason) {
  throw IoError(error_message(path, reason));
}
[[noreturn]] void invalid(const std::string& path, const std::string& reason) {
  throw InvalidInput(error_message(path, reason));
}

}  // namespace

int component_size(int type) {
  switch (type) {
    case kI8:
    case kU8:
      return 1;
    case kI16:
    case kU16:
      return 2;
    case kU32:
    case kFloat:
      return 4;
    default:
      return 0;
  }
}

const char* component_name(int type) {
  switch (type) {
    case kI8:
      return "BYTE";
    case kU8:
      return "UNSIGNED_BYTE";
    case kI16:
      return "SHORT";
    case kU16:
      return "UNSIGNED_SHORT";
    case kU32:
      return "UNSIGNED_INT";
    case kFloat:
      return "FLOAT";
    default:
      return "unknown component type";
  }
}

int component_count(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;  // matrices: never read here
  }
}

const char* type_name(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return "SCALAR";
    case TINYGLTF_TYPE_VEC2:
      return "VEC2";
    case TINYGLTF_TYPE_VEC3:
      return "VEC3";
    case TINYGLTF_TYPE_VEC4:
      return "VEC4";
    case TINYGLTF_TYPE_MAT2:
      return "MAT2";
    case TINYGLTF_TYPE_MAT3:
      return "MAT3";
    case TINYGLTF_TYPE_MAT4:
      return "MAT4";
    default:
      return "unknown type";
  }
}

double decode_component(const unsigned char* p, int type, bool normalized) {
  switch (type) {
    case kFloat: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
    case kU8:
      return normalized ? p[0] / 255.0 : p[0];
    case kI8: {
      const auto v = static_cast<std::int8_t>(p[0]);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case kU16: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case kI16: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case kU32: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    default:
      return 0;
  }
}

AccessorValues read_accessor(const tinygltf::Model& model, int index, const std::string& what, const std::string& path,
                             std::size_t data_bytes) {
  std::size_t count = 0;
  int components = 0;
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    io_fail(path, what + " refers to accessor " + std::to_string(index) + ", which does not exist");
  }
  const tinygltf::Accessor& acc = model.accessors[static_cast<std::size_t>(index)];
  const std::string where = what + " (accessor " + std::to_string(index) + ")";
  const int csize = component_size(acc.componentType);
  components = component_count(acc.type);
  if (csize == 0) {
    invalid(path, where + " has unknown component type " + std::to_string(acc.componentType));
  }
  if (components == 0) {
    invalid(path, where + " has unsupported type " + type_name(acc.type));
  }
  count = acc.count;
  const std::size_t elem = static_cast<std::size_t>(csize) * static_cast<std::size_t>(components);
  if (count > std::numeric_limits<int>::max() / 4) {
    invalid(path, where + " has too many elements (" + std::to_string(count) + ")");
  }
  // A zero-filled accessor (no bufferView) costs memory without bytes in the file: allow no more
  // elements than the file and its buffers have bytes, so a few bytes cannot ask for gigabytes.
  if (acc.bufferView < 0 && count > data_bytes) {
    invalid(path, where + " has " + std::to_string(count) + " elements but no bufferView (more than the " +
                      std::to_string(data_bytes) + " bytes of the file and its buffers)");
  }

  auto view_bytes = [&](int view_index, std::size_t offset, std::size_t stride, std::size_t n, std::size_t esize,
                        const std::string& role) -> const unsigned char* {
    if (view_index < 0 || static_cast<std::size_t>(view_index) >= model.bufferViews.size()) {
      io_fail(path, where + ": " + role + "bufferView " + std::to_string(view_index) + " does not exist");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(view_index)];
    const std::string vname = "bufferView " + std::to_string(view_index);
    if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
      io_fail(path, vname + " refers to buffer " + std::to_string(view.buffer) + ", which does not exist");
    }
    const std::size_t bsize = model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
    if (view.byteOffset > bsize || view.byteLength > bsize - view.byteOffset) {
      io_fail(path, "truncated buffer: " + vname + " (bytes " + std::to_string(view.byteOffset) + "+" +
                        std::to_string(view.byteLength) + ") exceeds buffer " + std::to_string(view.buffer) + " (" +
                        std::to_string(bsize) + " bytes)");
    }
    if (n == 0) {
      return nullptr;
    }
    if (stride < esize) {
      invalid(path, where + ": " + vname + " byteStride " + std::to_string(stride) + " is smaller than an element (" +
                        std::to_string(esize) + " bytes)");
    }
    const std::size_t len = view.byteLength;
    if (offset > len || len - offset < esize || (n - 1) > (len - offset - esize) / stride) {
      io_fail(path, "truncated buffer: " + where + " (" + role + std::to_string(n) + " elements of " +
                        std::to_string(esize) + " bytes, stride " + std::to_string(stride) + ", from byte " +
                        std::to_string(offset) + ") exceeds " + vname + " (" + std::to_string(len) + " bytes)");
    }
    return model.buffers[static_cast<std::size_t>(view.buffer)].data.data() + view.byteOffset + offset;
  };

  // Bounds first, then allocation: a huge count over a short buffer is rejected before any memory use.
  const unsigned char* base = nullptr;
  std::size_t stride = elem;
  if (acc.bufferView >= 0) {
    if (static_cast<std::size_t>(acc.bufferView) < model.bufferViews.size()) {
      const std::size_t s = model.bufferViews[static_cast<std::size_t>(acc.bufferView)].byteStride;
      if (s != 0) {
        stride = s;
      }
    }
    base = view_bytes(acc.bufferView, acc.byteOffset, stride, count, elem, "");
  }
  std::vector<double> out(count * static_cast<std::size_t>(components), 0.0);
  if (base != nullptr) {
    for (std::size_t i = 0; i < count; ++i) {
      const unsigned char* p = base + i * stride;
      for (int c = 0; c < components; ++c) {
        out[i * components + c] =
            decode_component(p + static_cast<std::size_t>(c) * csize, acc.componentType, acc.normalized);
      }
    }
  }
  if (acc.sparse.isSparse) {
    const auto& sp = acc.sparse;
    if (sp.count < 0 || static_cast<std::size_t>(sp.count) > count) {
      invalid(path, where + ": sparse count " + std::to_string(sp.count) + " exceeds the accessor count");
    }
    const int isize = component_size(sp.indices.componentType);
    if (sp.indices.componentType != kU8 && sp.indices.componentType != kU16 && sp.indices.componentType != kU32) {
      invalid(path, where + ": sparse indices must be unsigned integers");
    }
    if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0) {
      invalid(path, where + ": negative sparse byteOffset");
    }
    const std::size_t n = static_cast<std::size_t>(sp.count);
    const unsigned char* ip =
        view_bytes(sp.indices.bufferView, static_cast<std::size_t>(sp.indices.byteOffset),
                   static_cast<std::size_t>(isize), n, static_cast<std::size_t>(isize), "sparse indices ");
    const unsigned char* vp = view_bytes(sp.values.bufferView, static_cast<std::size_t>(sp.values.byteOffset), elem, n,
                                         elem, "sparse values ");
    for (std::size_t j = 0; j < n; ++j) {
      const double di = decode_component(ip + j * static_cast<std::size_t>(isize), sp.indices.componentType, false);
      if (di >= static_cast<double>(count)) {
        invalid(path, where + ": sparse index " + std::to_string(static_cast<long long>(di)) + " out of range (" +
                          std::to_string(count) + " elements)");
      }
      const std::size_t i = static_cast<std::size_t>(di);
      for (int c = 0; c < components; ++c) {
        out[i * components + c] =
            decode_component(vp + j * elem + static_cast<std::size_t>(c) * csize, acc.componentType, acc.normalized);
      }
    }
  }
  return {std::move(out), count, components};
}

}  // namespace unfurl::detail
