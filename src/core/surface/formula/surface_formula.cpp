#include "core/surface/formula/surface_formula.h"

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/surface/formula/formula_parser.h"

namespace unfurl {

namespace {

std::string trim(const std::string& s) {
  size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool is_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
}

const std::vector<std::string>& reserved_names() {
  static const std::vector<std::string> kReserved = {"u", "v", "pi", "e"};
  return kReserved;
}

void add_statement(SurfaceFormula& f, const std::string& where, const std::string& raw) {
  const std::string text = trim(raw);
  if (text.empty()) return;
  const size_t eq = text.find('=');
  if (eq == std::string::npos)
    throw FormulaError(where, text, 1, "expected 'name = value' (x = ..., y = ..., z = ..., domain = ..., a parameter)");
  FormulaStatement s{where, text, trim(text.substr(0, eq)), eq + 1};
  while (s.value_start < text.size() && std::isspace(static_cast<unsigned char>(text[s.value_start]))) ++s.value_start;
  if (!is_name(s.key)) throw FormulaError(where, text, 1, "'" + s.key + "' is not a name");
  if (s.value_start >= text.size()) throw FormulaError(where, text, static_cast<int>(text.size()) + 1, "expected a value after '='");
  auto twice = [&](const std::string& key) {
    throw FormulaError(where, text, 1, key + " is given twice");
  };
  if (s.key == "x" || s.key == "y" || s.key == "z") {
    for (const FormulaStatement& c : f.coordinates)
      if (c.key == s.key) twice(s.key);
    f.coordinates.push_back(s);
  } else if (s.key == "domain") {
    if (f.domain) twice("domain");
    f.domain = s;
  } else if (s.key == "grid") {
    if (f.grid) twice("grid");
    const std::string g = s.value();
    const size_t x = g.find_first_of("xX");
    auto side = [&](const std::string& t) {
      const std::string v = trim(t);
      if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 5 || std::stoi(v) < 2 ||
          std::stoi(v) > 20000)
        throw FormulaError(where, text, static_cast<int>(s.value_start) + 1, "grid must be NUxNV, each side from 2 to 20000");
      return std::stoi(v);
    };
    if (x == std::string::npos)
      throw FormulaError(where, text, static_cast<int>(s.value_start) + 1, "grid must be NUxNV, each side from 2 to 20000");
    f.grid = std::pair{side(g.substr(0, x)), side(g.substr(x + 1))};
  } else if (s.key == "name") {
    if (f.name) twice("name");
    f.name = s.value();
  } else {
    for (const std::string& r : reserved_names())
      if (s.key == r) throw FormulaError(where, text, 1, "'" + r + "' is reserved and cannot be a parameter");
    for (const FormulaStatement& p : f.params)
      if (p.key == s.key) twice("parameter " + s.key);
    f.params.push_back(s);
  }
}

void require_coordinates(SurfaceFormula& f, const std::string& where, const std::string& shown) {
  for (const char* k : {"x", "y", "z"}) {
    bool found = false;
    for (const FormulaStatement& c : f.coordinates) found = found || c.key == k;
    if (!found)
      throw InvalidInput(error_message(where, shown + ": no " + k + " = ... (a surface needs x, y and z in u and v)"));
  }
  std::vector<FormulaStatement> ordered;
  for (const char* k : {"x", "y", "z"})
    for (const FormulaStatement& c : f.coordinates)
      if (c.key == k) ordered.push_back(c);
  f.coordinates = ordered;
}

}  // namespace

SurfaceFormula parse_surface_formula(const std::string& text, const std::string& where, bool file_lines) {
  SurfaceFormula f;
  if (file_lines) {
    std::istringstream in(text);
    std::string line;
    int number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (const size_t hash = line.find('#'); hash != std::string::npos) line.erase(hash);
      std::istringstream parts(line);
      std::string part;
      while (std::getline(parts, part, ';')) add_statement(f, where + ":" + std::to_string(number), part);
    }
    require_coordinates(f, where, "the statements");
  } else {
    std::istringstream parts(text);
    std::string part;
    while (std::getline(parts, part, ';')) add_statement(f, where, part);
    const std::string shown = trim(text);
    require_coordinates(f, where, "'" + shown + "'");
  }
  if (f.name) f.label = *f.name;
  return f;
}

SurfaceFormula read_surface_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(error_message(path, "cannot open the surface file"));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError(error_message(path, "cannot read the surface file"));
  SurfaceFormula f = parse_surface_formula(text.str(), path, true);
  f.label = f.name.value_or(std::filesystem::path(path).stem().string());
  return f;
}

bool is_surface_formula_text(const std::string& text) { return text.find('=') != std::string::npos; }

bool is_surface_file_name(const std::string& path) {
  return path.size() > 8 && path.compare(path.size() - 8, 8, ".surface") == 0;
}

}  // namespace unfurl
