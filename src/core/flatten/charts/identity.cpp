#include "core/flatten/charts/identity.h"

namespace unfurl {

IdentityHash& IdentityHash::add(const void* data, std::size_t bytes) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < bytes; ++i) {
    h_ ^= p[i];
    h_ *= 1099511628211ull;
  }
  return *this;
}

IdentityHash& IdentityHash::add(const std::string& s) {
  add(static_cast<std::uint64_t>(s.size()));
  return add(s.data(), s.size());
}

}  // namespace unfurl
