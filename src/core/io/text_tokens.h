#pragma once
/// Tokenising and message helpers shared by the mesh readers (obj, off, ply, stl, glTF).
#include <string>
#include <string_view>

namespace unfurl::text {

/// Blank but not newline: space, tab, form feed, vertical tab.
bool is_space(char c);
/// Next whitespace-separated token of [p, end), advancing p; empty at the end of the line.
std::string_view next_token(const char*& p, const char* end);
/// The whole token as a double (a leading '+' allowed); false if it is not exactly one number.
bool parse_double(std::string_view t, double& out);
/// The whole token as an integer (a leading '+' allowed); false if it is not exactly one integer.
bool parse_integer(std::string_view t, long long& out);

/// The next line of [p, end) as [b, e) without its terminator (LF, CR or CRLF), advancing p past it;
/// false when p is at the end.
bool next_line(const char*& p, const char* end, const char*& b, const char*& e);

/// Next whitespace-separated token of [p, end) across line ends (LF, CR or CRLF), advancing p past
/// it and counting the line ends it passes in `line`; empty at the end of the text.
std::string_view next_word(const char*& p, const char* end, long long& line);

/// "NaN", "Inf" or "-Inf" for a non-finite x, as the readers' messages name it.
const char* non_finite_name(double x);
/// Up to the first 40 characters of `t` for a message, each byte outside printable ASCII as '?'.
std::string shown(std::string_view t);

}  // namespace unfurl::text
