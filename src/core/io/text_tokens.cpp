#include "core/io/text_tokens.h"

#include <charconv>
#include <cmath>

namespace unfurl::text {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }

std::string_view next_token(const char*& p, const char* end) {
  while (p < end && is_space(*p)) {
    ++p;
  }
  const char* b = p;
  while (p < end && !is_space(*p)) {
    ++p;
  }
  return {b, static_cast<std::size_t>(p - b)};
}

namespace {
// The whole token as one number of type T (a leading '+' allowed, as strtod would).
template <typename T>
bool parse_whole(std::string_view t, T& out) {
  if (t.size() > 1 && t[0] == '+' && t[1] != '-' && t[1] != '+') {
    t.remove_prefix(1);
  }
  if (t.empty()) {
    return false;
  }
  const auto r = std::from_chars(t.data(), t.data() + t.size(), out);
  return r.ec == std::errc() && r.ptr == t.data() + t.size();
}
}  // namespace

bool parse_double(std::string_view t, double& out) { return parse_whole(t, out); }

bool parse_integer(std::string_view t, long long& out) { return parse_whole(t, out); }

bool next_line(const char*& p, const char* end, const char*& b, const char*& e) {
  if (p >= end) return false;
  b = p;
  while (p < end && *p != '\n' && *p != '\r') {
    ++p;
  }
  e = p;
  if (p < end) {
    if (*p == '\r' && p + 1 < end && p[1] == '\n') {
      ++p;
    }
    ++p;
  }
  return true;
}

std::string_view next_word(const char*& p, const char* end, long long& line) {
  while (p < end) {
    if (*p == '\n' || *p == '\r') {
      if (*p == '\r' && p + 1 < end && p[1] == '\n') ++p;
      ++p;
      ++line;
    } else if (is_space(*p)) {
      ++p;
    } else {
      break;
    }
  }
  const char* b = p;
  while (p < end && !is_space(*p) && *p != '\n' && *p != '\r') ++p;
  return {b, static_cast<std::size_t>(p - b)};
}

const char* non_finite_name(double x) { return std::isnan(x) ? "NaN" : x > 0 ? "Inf" : "-Inf"; }

std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}

}  // namespace unfurl::text
