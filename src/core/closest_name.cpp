#include "core/closest_name.h"

#include <algorithm>

namespace unfurl {

int edit_distance(const std::string& a, const std::string& b) {
  std::vector<int> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = static_cast<int>(j);
  for (size_t i = 1; i <= a.size(); ++i) {
    int diag = row[0];
    row[0] = static_cast<int>(i);
    for (size_t j = 1; j <= b.size(); ++j) {
      const int up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closest_name(const std::string& name, const std::vector<std::string>& candidates) {
  if (name.empty()) return std::nullopt;
  const int limit = std::max(2, static_cast<int>(name.size()) / 3);
  std::optional<std::string> best;
  int best_d = limit + 1;
  for (const std::string& c : candidates) {
    const int d = edit_distance(name, c);
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  if (best) return best;
  if (name.size() >= 2)
    for (const std::string& c : candidates)
      if (c.rfind(name, 0) == 0) return c;
  return std::nullopt;
}

}  // namespace unfurl
