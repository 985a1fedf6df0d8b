#include "core/surface/param_checks.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace unfurl {

void require_positive(const std::string& surface, const std::string& param, double value) {
  if (!std::isfinite(value) || value <= 0) {
    std::ostringstream os;
    os << "parameter " << param << " = " << value << " must be a positive finite number";
    throw InvalidInput(error_message(surface, os.str()));
  }
}

void require_in_range(const std::string& surface, const std::string& param, double value, double lo, double hi) {
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream os;
    os << "parameter " << param << " = " << value << " must lie in [" << lo << ", " << hi << "]";
    throw InvalidInput(error_message(surface, os.str()));
  }
}

}  // namespace unfurl
