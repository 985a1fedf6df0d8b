#include "core/flatten/charts/chart_name.h"

namespace unfurl {

std::string chart_name(const Chart& c, std::size_t index) {
  return c.figures.name.empty() ? "piece " + std::to_string(index + 1) : c.figures.name;
}

}  // namespace unfurl
