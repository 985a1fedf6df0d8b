#include "cli/texture_spec.h"

#include "cli/parse/usage_error.h"
#include "cli/parse/values.h"

namespace unfurl::cli {

TextureSpec parse_texture_spec(const std::string& t) {
  TextureSpec r;
  r.kind = t;
  const auto colon = t.rfind(':');
  if (colon != std::string::npos && colon + 1 < t.size() &&
      t.find_first_not_of("0123456789.", colon + 1) == std::string::npos) {
    r.kind = t.substr(0, colon);
    r.square_mm = parse_number(t.substr(colon + 1), "--texture");
    if (!(r.square_mm > 0)) throw UsageError("--texture: the square size must be positive");
  }
  return r;
}

}  // namespace unfurl::cli
