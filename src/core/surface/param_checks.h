#pragma once
/// Parameter checks shared by the built-in surfaces; each throws InvalidInput naming the surface,
/// the parameter and the accepted range.
#include <string>

namespace unfurl {

void require_positive(const std::string& surface, const std::string& param, double value);
void require_in_range(const std::string& surface, const std::string& param, double value, double lo, double hi);

}  // namespace unfurl
