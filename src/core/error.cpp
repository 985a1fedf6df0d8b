#include "core/error.h"

namespace unfurl {

std::string error_message(const std::string& where, const std::string& reason) {
  std::string msg = where.empty() ? reason : where + ": " + reason;
  for (char& c : msg) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return msg;
}

}  // namespace unfurl
