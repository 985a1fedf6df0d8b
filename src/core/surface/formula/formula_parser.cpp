#include "core/surface/formula/formula_parser.h"

#include <cctype>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/closest_name.h"

namespace unfurl {

FormulaError::FormulaError(const std::string& where_, const std::string& text_, int column_,
                           const std::string& reason_)
    : InvalidInput(error_message(where_, text_ + ": column " + std::to_string(column_) + ": " + reason_)),
      where(where_), text(text_), reason(reason_), column(column_) {}

namespace {

struct Function {
  const char* name;
  int arity;
  FormulaOp op;
};
constexpr Function kFunctions[] = {
    {"sin", 1, FormulaOp::Sin},   {"cos", 1, FormulaOp::Cos},   {"tan", 1, FormulaOp::Tan},
    {"asin", 1, FormulaOp::Asin}, {"acos", 1, FormulaOp::Acos}, {"atan", 1, FormulaOp::Atan},
    {"atan2", 2, FormulaOp::Atan2}, {"sinh", 1, FormulaOp::Sinh}, {"cosh", 1, FormulaOp::Cosh},
    {"tanh", 1, FormulaOp::Tanh}, {"exp", 1, FormulaOp::Exp},   {"log", 1, FormulaOp::Log},
    {"sqrt", 1, FormulaOp::Sqrt}, {"abs", 1, FormulaOp::Abs},
};

const Function* find_function(const std::string& name) {
  for (const Function& f : kFunctions)
    if (name == f.name) return &f;
  return nullptr;
}

// Recursive descent over the grammar
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?
//   primary := number | name | function '(' sum (',' sum)* ')' | '(' sum ')'
class Parser {
 public:
  Parser(const std::string& where, const std::string& text, const FormulaNames& names, FormulaProgram& p,
         size_t start, size_t end)
      : where_(where), text_(text), names_(names), p_(p), pos_(start), end_(std::min(end, text.size())) {}

  int parse() {
    const int node = sum();
    skip_space();
    if (pos_ < end_) {
      if (text_[pos_] == ')') fail(pos_, "unmatched ')'");
      fail(pos_, "expected an operator (+ - * / ^) before '" + std::string(1, text_[pos_]) + "'");
    }
    return node;
  }

 private:
  [[noreturn]] void fail(size_t at, const std::string& reason) const {
    throw FormulaError(where_, text_, static_cast<int>(at) + 1, reason);
  }
  [[noreturn]] void not_finite(size_t from) const {
    const std::string part = text_.substr(from, pos_ - from);
    fail(from, "'" + part + "' is not a finite number");
  }
  void skip_space() {
    while (pos_ < end_ && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < end_ && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  // A folded constant must be finite: sqrt(-1) or 1/0 is refused where it stands.
  int checked(int node, size_t from) const {
    if (p_.is_constant(node) && !std::isfinite(p_.constant_value(node)))
      not_finite(from);
    return node;
  }

  int sum() {
    skip_space();
    const size_t from = pos_;
    int a = product();
    for (;;) {
      if (accept('+')) {
        a = checked(p_.binary(FormulaOp::Add, a, product()), from);
      } else if (accept('-')) {
        a = checked(p_.binary(FormulaOp::Sub, a, product()), from);
      } else {
        return a;
      }
    }
  }
  int product() {
    skip_space();
    const size_t from = pos_;
    int a = unary();
    for (;;) {
      if (accept('*')) {
        a = checked(p_.binary(FormulaOp::Mul, a, unary()), from);
      } else if (accept('/')) {
        a = checked(p_.binary(FormulaOp::Div, a, unary()), from);
      } else {
        return a;
      }
    }
  }
  int unary() {
    skip_space();
    const size_t from = pos_;
    if (accept('-')) return checked(p_.unary(FormulaOp::Neg, unary()), from);
    if (accept('+')) return unary();
    return power();
  }
  int power() {
    skip_space();
    const size_t from = pos_;
    const int base = primary();
    if (accept('^')) return checked(p_.pow(base, unary()), from);
    return base;
  }
  int primary() {
    skip_space();
    if (pos_ >= end_) fail(pos_, "expected a number, a name or '('");
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name();
    if (c == '(') {
      const size_t open = pos_++;
      const int inner = sum();
      if (!accept(')')) expected_close(open);
      return inner;
    }
    fail(pos_, "expected a number, a name or '(' at '" + std::string(1, c) + "'");
  }
  [[noreturn]] void expected_close(size_t open) {
    skip_space();
    fail(pos_, "expected ')' (to close the '(' at column " + std::to_string(open + 1) + ")");
  }
  int number() {
    const size_t from = pos_;
    auto digits = [&] {
      size_t n = 0;
      while (pos_ < end_ && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_, ++n;
      return n;
    };
    size_t n = digits();
    if (pos_ < end_ && text_[pos_] == '.') {
      ++pos_;
      n += digits();
    }
    if (n == 0) fail(from, "'.' is not a number");
    if (pos_ < end_ && (text_[pos_] == 'e' || text_[pos_] == 'E')) {  // an exponent, if digits follow
      size_t q = pos_ + 1;
      if (q < end_ && (text_[q] == '+' || text_[q] == '-')) ++q;
      if (q < end_ && std::isdigit(static_cast<unsigned char>(text_[q]))) {
        pos_ = q;
        digits();
      }
    }
    const double value = std::strtod(text_.substr(from, pos_ - from).c_str(), nullptr);
    if (!std::isfinite(value)) not_finite(from);
    return p_.constant(value);
  }
  std::vector<std::string> known_names(bool functions) const {
    std::vector<std::string> k;
    if (functions) {
      for (const Function& f : kFunctions) k.emplace_back(f.name);
      return k;
    }
    if (names_.uv) k = {"u", "v"};
    k.insert(k.end(), {"pi", "e"});
    for (const auto& [n, value] : names_.params) k.push_back(n);
    return k;
  }
  static std::string suggestion(const std::string& name, const std::vector<std::string>& known) {
    const auto c = closest_name(name, known);
    return c ? " (did you mean " + *c + "?)" : std::string();
  }
  int name() {
    const size_t from = pos_;
    while (pos_ < end_ && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    const std::string n = text_.substr(from, pos_ - from);
    skip_space();
    const bool call = pos_ < end_ && text_[pos_] == '(';
    if (call) return function(n, from);
    if (find_function(n)) fail(pos_, "expected '(' after the function " + n);
    if (n == "u" || n == "v") {
      if (!names_.uv) fail(from, n + " cannot appear here: the value must be a constant");
      return n == "u" ? p_.variable_u() : p_.variable_v();
    }
    if (n == "pi") return p_.constant(std::numbers::pi);
    if (n == "e") return p_.constant(std::numbers::e);
    if (auto it = names_.params.find(n); it != names_.params.end()) {
      if (names_.used) names_.used->insert(n);
      return p_.constant(it->second);
    }
    std::vector<std::string> all = known_names(false);
    for (const std::string& f : known_names(true)) all.push_back(f);
    fail(from, "unknown name '" + n + "'" + suggestion(n, all));
  }
  int function(const std::string& n, size_t from) {
    const Function* f = find_function(n);
    if (!f) fail(from, "unknown function '" + n + "'" + suggestion(n, known_names(true)));
    const size_t open = pos_++;
    std::vector<int> args;
    skip_space();
    if (pos_ < end_ && text_[pos_] == ')') {
      ++pos_;
    } else {
      for (;;) {
        args.push_back(sum());
        if (accept(',')) continue;
        if (accept(')')) break;
        expected_close(open);
      }
    }
    if (static_cast<int>(args.size()) != f->arity)
      fail(from, n + " takes " + std::to_string(f->arity) + " argument" + (f->arity == 1 ? "" : "s") + ", not " +
                     std::to_string(args.size()));
    const int node = f->arity == 1 ? p_.unary(f->op, args[0]) : p_.binary(f->op, args[0], args[1]);
    return checked(node, from);
  }

  const std::string& where_;
  const std::string& text_;
  const FormulaNames& names_;
  FormulaProgram& p_;
  size_t pos_, end_;
};

}  // namespace

const std::vector<std::string>& formula_function_names() {
  static const std::vector<std::string> kNames = [] {
    std::vector<std::string> n;
    for (const Function& f : kFunctions) n.emplace_back(f.name);
    return n;
  }();
  return kNames;
}

int parse_formula(const std::string& where, const std::string& text, const FormulaNames& names,
                  FormulaProgram& program, size_t start, size_t end) {
  return Parser(where, text, names, program, start, end).parse();
}

double evaluate_constant_formula(const std::string& where, const std::string& text,
                                 const std::map<std::string, double>& params, size_t start, size_t end,
                                 std::set<std::string>* used) {
  FormulaProgram p;
  const int node = parse_formula(where, text, {.params = params, .uv = false, .used = used}, p, start, end);
  return p.constant_value(node);  // no u or v: folded to one constant
}

}  // namespace unfurl
