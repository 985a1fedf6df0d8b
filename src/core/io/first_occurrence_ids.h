#pragma once
/// Numbering of equal items by first occurrence, shared by the glTF reader (welding) and writer
/// ((vertex, UV) pairs).
#include <algorithm>
#include <numeric>
#include <vector>

namespace unfurl::detail {

/// Ids 0..count-1 for the items 0..n-1, items equal under the strict weak order less sharing an id,
/// ids numbered by the first occurrence of each class (id[0] == 0). Sets count to the number of classes.
/// O(n log n) comparisons.
template <class Less>
std::vector<int> first_occurrence_ids(int n, Less less, int& count) {
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    if (less(a, b)) {
      return true;
    }
    if (less(b, a)) {
      return false;
    }
    return a < b;
  });
  std::vector<int> rep(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    rep[order[i]] = (i == 0 || less(order[i - 1], order[i])) ? order[i] : rep[order[i - 1]];
  }
  std::vector<int> id(static_cast<std::size_t>(n));
  count = 0;
  for (int g = 0; g < n; ++g) {
    id[g] = rep[g] == g ? count++ : id[rep[g]];
  }
  return id;
}

}  // namespace unfurl::detail
