#pragma once
/// A parsed formula as a compact program: the nodes of an expression graph in evaluation order,
/// common subexpressions shared (one node for sin(u) however often x, y and z use it) and constant
/// subexpressions folded, evaluated over jets (core/surface/jet.h) so that one pass gives the values
/// and their exact first and second derivatives in (u, v).
#include <array>
#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "core/surface/jet_functions.h"

namespace unfurl {

enum class FormulaOp : std::uint8_t {
  Const, U, V,
  Add, Sub, Mul, Div, Pow, Atan2,          // binary
  Neg, PowInt, Scale, Offset,              // unary (PowInt: exponent n; Scale: * c; Offset: + c)
  Sin, Cos, Tan, Asin, Acos, Atan, Sinh, Cosh, Tanh, Exp, Log, Sqrt, Abs
};

struct FormulaNode {
  FormulaOp op = FormulaOp::Const;
  int a = -1, b = -1;  ///< operand nodes (earlier in the program)
  double c = 0;        ///< the constant of Const, Scale, Offset; the exponent of PowInt
};

/// Built node by node (each operand an earlier node); a node whose operands are all constant is
/// folded into a constant, and a node equal to an earlier one is that node.
class FormulaProgram {
 public:
  int constant(double c);
  int variable_u();
  int variable_v();
  /// op(a) for the unary ops (Neg, Sin ... Abs).
  int unary(FormulaOp op, int a);
  /// op(a, b) for Add, Sub, Mul, Div, Atan2; a^b is pow().
  int binary(FormulaOp op, int a, int b);
  /// a^b: an integer constant b gives PowInt (exact for negative a), another constant a real power.
  int pow(int a, int b);
  bool is_constant(int node) const { return nodes_[static_cast<size_t>(node)].op == FormulaOp::Const; }
  double constant_value(int node) const { return nodes_[static_cast<size_t>(node)].c; }

  /// Marks a node as the next output of eval.
  void add_output(int node) { outputs_.push_back(node); }
  /// Drops the nodes no output depends on (the constants folded into others), so eval computes only
  /// what the outputs need. Call after the last add_output (nodes added later share no earlier node).
  void prune();
  int num_outputs() const { return static_cast<int>(outputs_.size()); }
  int num_nodes() const { return static_cast<int>(nodes_.size()); }

  /// The outputs at (u, v) into out[0 .. num_outputs()-1]. No allocation for programs of up to
  /// 256 nodes.
  void eval(const Jet& u, const Jet& v, Jet* out) const;

 private:
  int add(FormulaNode n);
  std::vector<FormulaNode> nodes_;
  std::vector<int> outputs_;
  std::map<std::tuple<int, int, int, double>, int> index_;  // (op, a, b, c) -> node, while building
};

/// op applied to jets (b unused by unary ops); the one definition of every operation.
Jet apply_formula_op(const FormulaNode& n, const Jet& a, const Jet& b);

}  // namespace unfurl
