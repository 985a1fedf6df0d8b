#pragma once
/// Parsing one formula into a FormulaProgram: numbers, u, v, pi, e, named parameters,
/// + - * / ^ (^ binds tighter than unary minus and associates to the right: -u^2 = -(u^2),
/// 2^3^2 = 2^9), parentheses, and the functions sin cos tan asin acos atan atan2(y, x) sinh cosh tanh
/// exp log sqrt abs (abs' derivative at 0 is taken as 0, the mean of its one-sided derivatives).
#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/surface/formula/formula_program.h"

namespace unfurl {

/// A fault in a formula, with where it is: `what()` is the one line
/// "<where>: <text>: column <column>: <reason>", column 1-based in `text`.
struct FormulaError : InvalidInput {
  FormulaError(const std::string& where, const std::string& text, int column, const std::string& reason);
  std::string where, text, reason;
  int column;
};

/// What the names of a formula mean.
struct FormulaNames {
  std::map<std::string, double> params;  ///< named parameters and their values
  bool uv = true;                        ///< u and v allowed (false for a domain bound or a default)
  std::set<std::string>* used = nullptr;  ///< when set, receives the names of the parameters read
};

/// The function names the parser knows, for help and suggestions.
const std::vector<std::string>& formula_function_names();

/// Parses `text` from `start` to `end` (its end by default) into `program` and returns the node of its value; columns
/// count from the first character of `text`, so a statement "x = ..." shows whole. Throws FormulaError naming `where`, the text and the column for a syntax error, an
/// unknown name (with the nearest known one), a function given the wrong number of arguments, or a
/// constant part that is not finite (sqrt(-1), 1/0).
int parse_formula(const std::string& where, const std::string& text, const FormulaNames& names,
                  FormulaProgram& program, size_t start = 0, size_t end = std::string::npos);

/// The value of a constant formula (no u, v): a parameter's default or a domain bound. Throws
/// FormulaError as parse_formula.
double evaluate_constant_formula(const std::string& where, const std::string& text,
                                 const std::map<std::string, double>& params, size_t start = 0,
                                 size_t end = std::string::npos, std::set<std::string>* used = nullptr);

}  // namespace unfurl
