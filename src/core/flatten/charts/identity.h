#pragma once
/// Stable 64-bit identities of charts (chart.h): FNV-1a over the bytes of what made them, so the
/// same source, method, options and faces give the same id in every run and on every machine of the
/// same endianness. Not a cryptographic hash: equal ids are trusted as equal content.
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace unfurl {

/// Accumulates bytes into an FNV-1a 64-bit hash.
class IdentityHash {
 public:
  IdentityHash& add(const void* data, std::size_t bytes);
  IdentityHash& add(std::uint64_t v) { return add(&v, sizeof v); }
  IdentityHash& add(int v) { return add(static_cast<std::uint64_t>(static_cast<std::int64_t>(v))); }
  IdentityHash& add(double v) { return add(&v, sizeof v); }
  IdentityHash& add(const std::string& s);
  IdentityHash& add(const std::vector<int>& v) { return add(v.data(), v.size() * sizeof(int)); }
  template <typename Derived>
  IdentityHash& add_matrix(const Eigen::DenseBase<Derived>& m) {
    add(static_cast<int>(m.rows())).add(static_cast<int>(m.cols()));
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      for (Eigen::Index j = 0; j < m.cols(); ++j) {
        const auto x = m(i, j);
        add(&x, sizeof x);
      }
    return *this;
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace unfurl
