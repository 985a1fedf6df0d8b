#include "core/surface/formula/formula_program.h"

#include <cmath>
#include <cstddef>
#include <new>
#include <utility>

namespace unfurl {

namespace {
constexpr Jet kNoOperand{};  // the operand a unary op does not read
}  // namespace

Jet apply_formula_op(const FormulaNode& n, const Jet& a, const Jet& b) {
  switch (n.op) {
    case FormulaOp::Const: return Jet(n.c);
    case FormulaOp::U:
    case FormulaOp::V: return a;  // evaluated by the caller
    case FormulaOp::Add: return a + b;
    case FormulaOp::Sub: return a - b;
    case FormulaOp::Mul: return a * b;
    case FormulaOp::Div: return a / b;
    case FormulaOp::Pow: return pow(a, b);
    case FormulaOp::Atan2: return atan2(a, b);
    case FormulaOp::Neg: return -a;
    case FormulaOp::PowInt: return pow_int(a, static_cast<int>(n.c));
    case FormulaOp::Scale: return {a.f * n.c, a.fu * n.c, a.fv * n.c, a.fuu * n.c, a.fuv * n.c, a.fvv * n.c};
    case FormulaOp::Offset: return {a.f + n.c, a.fu, a.fv, a.fuu, a.fuv, a.fvv};
    case FormulaOp::Sin: return sin(a);
    case FormulaOp::Cos: return cos(a);
    case FormulaOp::Tan: return tan(a);
    case FormulaOp::Asin: return asin(a);
    case FormulaOp::Acos: return acos(a);
    case FormulaOp::Atan: return atan(a);
    case FormulaOp::Sinh: return sinh(a);
    case FormulaOp::Cosh: return cosh(a);
    case FormulaOp::Tanh: return tanh(a);
    case FormulaOp::Exp: return exp(a);
    case FormulaOp::Log: return log(a);
    case FormulaOp::Sqrt: return sqrt(a);
    case FormulaOp::Abs: return abs(a);
  }
  return Jet(std::nan(""));
}

int FormulaProgram::add(FormulaNode n) {
  const auto key = std::make_tuple(static_cast<int>(n.op), n.a, n.b, n.c);
  if (std::isnan(n.c)) {  // NaN is no map key; a non-finite constant is refused by the parser anyway
    nodes_.push_back(n);
    return static_cast<int>(nodes_.size()) - 1;
  }
  if (auto it = index_.find(key); it != index_.end()) return it->second;
  nodes_.push_back(n);
  const int id = static_cast<int>(nodes_.size()) - 1;
  index_.emplace(key, id);
  return id;
}

int FormulaProgram::constant(double c) { return add({FormulaOp::Const, -1, -1, c}); }
int FormulaProgram::variable_u() { return add({FormulaOp::U, -1, -1, 0}); }
int FormulaProgram::variable_v() { return add({FormulaOp::V, -1, -1, 0}); }

int FormulaProgram::unary(FormulaOp op, int a) {
  const FormulaNode n{op, a, -1, 0};
  if (is_constant(a)) return constant(apply_formula_op(n, Jet(constant_value(a)), Jet()).f);
  return add(n);
}

int FormulaProgram::binary(FormulaOp op, int a, int b) {
  const bool ca = is_constant(a), cb = is_constant(b);
  if (ca && cb) return constant(apply_formula_op({op, a, b, 0}, Jet(constant_value(a)), Jet(constant_value(b))).f);
  // A constant operand of + - * / becomes a scalar op: fewer multiplications than a jet product.
  if (op == FormulaOp::Mul && (ca || cb)) return add({FormulaOp::Scale, ca ? b : a, -1, constant_value(ca ? a : b)});
  if (op == FormulaOp::Div && cb) return add({FormulaOp::Scale, a, -1, 1 / constant_value(b)});
  if (op == FormulaOp::Add && (ca || cb)) return add({FormulaOp::Offset, ca ? b : a, -1, constant_value(ca ? a : b)});
  if (op == FormulaOp::Sub && cb) return add({FormulaOp::Offset, a, -1, -constant_value(b)});
  if (op == FormulaOp::Sub && ca) return add({FormulaOp::Offset, add({FormulaOp::Scale, b, -1, -1}), -1, constant_value(a)});
  return add({op, a, b, 0});
}

int FormulaProgram::pow(int a, int b) {
  if (is_constant(b)) {
    const double p = constant_value(b);
    if (p == std::round(p) && std::abs(p) <= 64) {
      if (is_constant(a)) return constant(pow_int(Jet(constant_value(a)), static_cast<int>(p)).f);
      if (p == 1) return a;
      return add({FormulaOp::PowInt, a, -1, p});
    }
  }
  return binary(FormulaOp::Pow, a, b);
}

void FormulaProgram::prune() {
  std::vector<char> live(nodes_.size(), 0);
  for (int o : outputs_) live[static_cast<size_t>(o)] = 1;
  for (size_t k = nodes_.size(); k-- > 0;)  // operands come before their users
    if (live[k]) {
      if (nodes_[k].a >= 0) live[static_cast<size_t>(nodes_[k].a)] = 1;
      if (nodes_[k].b >= 0) live[static_cast<size_t>(nodes_[k].b)] = 1;
    }
  std::vector<int> renumber(nodes_.size(), -1);
  std::vector<FormulaNode> kept;
  for (size_t k = 0; k < nodes_.size(); ++k) {
    if (!live[k]) continue;
    FormulaNode n = nodes_[k];
    if (n.a >= 0) n.a = renumber[static_cast<size_t>(n.a)];
    if (n.b >= 0) n.b = renumber[static_cast<size_t>(n.b)];
    renumber[k] = static_cast<int>(kept.size());
    kept.push_back(n);
  }
  for (int& o : outputs_) o = renumber[static_cast<size_t>(o)];
  nodes_ = std::move(kept);
  index_.clear();
}

void FormulaProgram::eval(const Jet& u, const Jet& v, Jet* out) const {
  constexpr size_t kStackNodes = 256;
  alignas(Jet) std::byte stack[kStackNodes * sizeof(Jet)];
  std::vector<Jet> heap;
  Jet* s = reinterpret_cast<Jet*>(stack);
  if (nodes_.size() > kStackNodes) {
    heap.resize(nodes_.size());
    s = heap.data();
  }
  for (size_t k = 0; k < nodes_.size(); ++k) {
    const FormulaNode& n = nodes_[k];
    if (n.op == FormulaOp::U) {
      new (&s[k]) Jet(u);
    } else if (n.op == FormulaOp::V) {
      new (&s[k]) Jet(v);
    } else {  // operands by reference, the result built in its slot: no jet copied on the way
      const Jet& a = n.a >= 0 ? s[n.a] : kNoOperand;
      const Jet& b = n.b >= 0 ? s[n.b] : kNoOperand;
      new (&s[k]) Jet(apply_formula_op(n, a, b));
    }
  }
  for (size_t o = 0; o < outputs_.size(); ++o) out[o] = s[outputs_[o]];
}

}  // namespace unfurl
