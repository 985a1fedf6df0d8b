#pragma once
/// The text of a surface given by formulas, in one of two forms with one syntax:
///   inline (--surface):  'x = v*cos(u); y = v*sin(u); z = a*u; a = 20; domain = 0:2*pi, -30:30'
///   a .surface file:     the same statements one per line, '#' starting a comment.
/// Statements: `x = F`, `y = F`, `z = F` (formulas in u, v; formula_parser.h), `domain = U0:U1, V0:V1`
/// (constant formulas), `grid = NUxNV` (the default grid), `name = LABEL`, and any other
/// `NAME = F` names a parameter with its default F (a constant formula of earlier parameters), which
/// --param NAME=VALUE overrides.
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace unfurl {

/// One `key = value` statement and where it stands, for errors: "<where>: <text>: column N: ...".
struct FormulaStatement {
  std::string where;       ///< "--surface", or "FILE:LINE"
  std::string text;        ///< the statement, trimmed
  std::string key;         ///< x, y, z, domain, grid, name or a parameter name
  size_t value_start = 0;  ///< where the value begins in text
  std::string value() const { return text.substr(value_start); }
};

struct SurfaceFormula {
  std::string label = "formula";                   ///< `name`, else the file's stem, else "formula"
  std::optional<std::string> name;                 ///< name = ..., when given
  std::vector<FormulaStatement> coordinates;       ///< x, y, z in this order
  std::vector<FormulaStatement> params;            ///< in the order given
  std::optional<FormulaStatement> domain;
  std::optional<std::pair<int, int>> grid;         ///< default sampling grid
};

/// Parses statements separated by ';' or newlines. `where` names the source ("--surface"; for a file
/// its path, to which the line number is added). Throws FormulaError (formula_parser.h) for a
/// statement without '=', a key given twice, a bad name or grid, a missing x, y or z; the formulas
/// themselves are parsed by make_formula_surface.
SurfaceFormula parse_surface_formula(const std::string& text, const std::string& where, bool file_lines = false);

/// Reads a .surface file (the form above); the label is the file's stem unless `name =` says
/// otherwise. Throws IoError when it cannot be read, FormulaError as parse_surface_formula.
SurfaceFormula read_surface_file(const std::string& path);

/// Whether a command-line surface argument is a formula (it contains '=') rather than a name or file.
bool is_surface_formula_text(const std::string& text);

/// Whether a path names a surface file (ends in .surface).
bool is_surface_file_name(const std::string& path);

}  // namespace unfurl
