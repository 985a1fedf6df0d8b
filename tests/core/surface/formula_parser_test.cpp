#include "core/surface/formula/formula_parser.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace unfurl {
namespace {

Jet eval1(const std::string& text, double u = 0.3, double v = -0.7, const std::map<std::string, double>& params = {}) {
  FormulaProgram p;
  p.add_output(parse_formula("test", text, {.params = params}, p));
  Jet out;
  p.eval(Jet::var_u(u), Jet::var_v(v), &out);
  return out;
}

std::string error_of(const std::string& text) {
  try {
    eval1(text);
  } catch (const FormulaError& e) {
    return e.what();
  }
  return "no error";
}

TEST(FormulaParser, PrecedenceFollowsMathematics) {
  EXPECT_DOUBLE_EQ(eval1("1 + 2*3").f, 7);
  EXPECT_DOUBLE_EQ(eval1("(1 + 2)*3").f, 9);
  EXPECT_DOUBLE_EQ(eval1("8/4/2").f, 1);   // left associative
  EXPECT_DOUBLE_EQ(eval1("1 - 2 - 3").f, -4);
  EXPECT_DOUBLE_EQ(eval1("-2^2").f, -4);   // ^ binds tighter than unary minus
  EXPECT_DOUBLE_EQ(eval1("2*-3").f, -6);
  EXPECT_DOUBLE_EQ(eval1("2^-1").f, 0.5);
  EXPECT_DOUBLE_EQ(eval1("3*2^2").f, 12);
  EXPECT_DOUBLE_EQ(eval1("-u^2", 3).f, -9);
  EXPECT_DOUBLE_EQ(eval1("2e1 + 1.5E-1 + .5").f, 20.65);
  EXPECT_DOUBLE_EQ(eval1("2*e").f, 2 * std::numbers::e);
  EXPECT_DOUBLE_EQ(eval1("pi").f, std::numbers::pi);
}

TEST(FormulaParser, PowerAssociatesToTheRight) {
  EXPECT_DOUBLE_EQ(eval1("2^3^2").f, 512);  // 2^(3^2), not (2^3)^2 = 64
  EXPECT_DOUBLE_EQ(eval1("(2^3)^2").f, 64);
}

TEST(FormulaParser, IntegerPowersAreExactForNegativeBasesAndAtZero) {
  EXPECT_DOUBLE_EQ(eval1("u^3", -2).f, -8);
  EXPECT_DOUBLE_EQ(eval1("u^3", -2).fu, 12);
  EXPECT_DOUBLE_EQ(eval1("u^3", -2).fuu, -12);
  const Jet one = eval1("u^1", 0);  // no 0 * inf at u = 0
  EXPECT_EQ(one.f, 0);
  EXPECT_EQ(one.fu, 1);
  EXPECT_EQ(one.fuu, 0);
  const Jet sq = eval1("u^2", 0);
  EXPECT_EQ(sq.fuu, 2);
  const Jet inv = eval1("u^-2", 2);
  EXPECT_DOUBLE_EQ(inv.f, 0.25);
  EXPECT_DOUBLE_EQ(inv.fu, -0.25);
  EXPECT_DOUBLE_EQ(inv.fuu, 6.0 / 16);
}

// f = sin(u) v^2 + exp(u v): every derivative against its hand-derived formula.
TEST(FormulaParser, DerivativesMatchHandDerivatives) {
  const double u = 0.4, v = 1.3;
  const Jet f = eval1("sin(u)*v^2 + exp(u*v)", u, v);
  const double E = std::exp(u * v);
  EXPECT_NEAR(f.f, std::sin(u) * v * v + E, 1e-14);
  EXPECT_NEAR(f.fu, std::cos(u) * v * v + v * E, 1e-14);
  EXPECT_NEAR(f.fv, 2 * std::sin(u) * v + u * E, 1e-14);
  EXPECT_NEAR(f.fuu, -std::sin(u) * v * v + v * v * E, 1e-13);
  EXPECT_NEAR(f.fuv, 2 * std::cos(u) * v + E + u * v * E, 1e-13);
  EXPECT_NEAR(f.fvv, 2 * std::sin(u) + u * u * E, 1e-13);
}

// Each function g of t = u + 2v at one point: g(t), g'(t) and g''(t) by hand; f_u = g', f_v = 2 g',
// f_uv = 2 g'', f_vv = 4 g''.
TEST(FormulaParser, EachFunctionHasItsHandDerivatives) {
  const double u = 0.1, v = 0.15, t = u + 2 * v;  // t = 0.4: inside every domain
  struct Case {
    const char* name;
    double g, g1, g2;
  };
  const double s = 1 / std::sqrt(1 - t * t), c = std::cosh(t), th = std::tanh(t);
  const Case cases[] = {
      {"sin", std::sin(t), std::cos(t), -std::sin(t)},
      {"cos", std::cos(t), -std::sin(t), -std::cos(t)},
      {"tan", std::tan(t), 1 / (std::cos(t) * std::cos(t)), 2 * std::tan(t) / (std::cos(t) * std::cos(t))},
      {"asin", std::asin(t), s, t * s * s * s},
      {"acos", std::acos(t), -s, -t * s * s * s},
      {"atan", std::atan(t), 1 / (1 + t * t), -2 * t / ((1 + t * t) * (1 + t * t))},
      {"sinh", std::sinh(t), c, std::sinh(t)},
      {"cosh", c, std::sinh(t), c},
      {"tanh", th, 1 - th * th, -2 * th * (1 - th * th)},
      {"exp", std::exp(t), std::exp(t), std::exp(t)},
      {"log", std::log(t), 1 / t, -1 / (t * t)},
      {"sqrt", std::sqrt(t), 0.5 / std::sqrt(t), -0.25 / (t * std::sqrt(t))},
      {"abs", t, 1, 0},
  };
  for (const Case& k : cases) {
    SCOPED_TRACE(k.name);
    const Jet f = eval1(std::string(k.name) + "(u + 2*v)", u, v);
    EXPECT_NEAR(f.f, k.g, 1e-14);
    EXPECT_NEAR(f.fu, k.g1, 1e-13);
    EXPECT_NEAR(f.fv, 2 * k.g1, 1e-13);
    EXPECT_NEAR(f.fuu, k.g2, 1e-12);
    EXPECT_NEAR(f.fuv, 2 * k.g2, 1e-12);
    EXPECT_NEAR(f.fvv, 4 * k.g2, 1e-12);
  }
}

TEST(FormulaParser, Atan2IsTheAngleWithItsExactDerivatives) {
  // theta = atan2(v, u): theta_u = -v/r^2, theta_v = u/r^2, theta_uu = 2uv/r^4, theta_uv = (v^2-u^2)/r^4.
  const double u = -0.6, v = 0.8, r2 = u * u + v * v;
  const Jet a = eval1("atan2(v, u)", u, v);
  EXPECT_NEAR(a.f, std::atan2(v, u), 1e-15);
  EXPECT_NEAR(a.fu, -v / r2, 1e-14);
  EXPECT_NEAR(a.fv, u / r2, 1e-14);
  EXPECT_NEAR(a.fuu, 2 * u * v / (r2 * r2), 1e-14);
  EXPECT_NEAR(a.fuv, (v * v - u * u) / (r2 * r2), 1e-14);
  EXPECT_NEAR(a.fvv, -2 * u * v / (r2 * r2), 1e-14);
}

TEST(FormulaParser, AbsHasTheMeanOfItsOneSidedDerivativesAtZero) {
  EXPECT_EQ(eval1("abs(u)", -2).fu, -1);
  EXPECT_EQ(eval1("abs(u)", 2).fu, 1);
  EXPECT_EQ(eval1("abs(u)", 0).fu, 0);
  EXPECT_EQ(eval1("abs(u)", 0).f, 0);
}

TEST(FormulaParser, RealPowersAndVariableExponents) {
  const double u = 1.7, v = 0.6;
  const Jet p = eval1("u^2.5", u, v);
  EXPECT_NEAR(p.fu, 2.5 * std::pow(u, 1.5), 1e-13);
  EXPECT_NEAR(p.fuu, 2.5 * 1.5 * std::pow(u, 0.5), 1e-13);
  const Jet q = eval1("u^v", u, v);  // exp(v log u)
  EXPECT_NEAR(q.f, std::pow(u, v), 1e-14);
  EXPECT_NEAR(q.fu, v * std::pow(u, v - 1), 1e-14);
  EXPECT_NEAR(q.fv, std::log(u) * std::pow(u, v), 1e-14);
  EXPECT_NEAR(q.fuv, std::pow(u, v - 1) * (1 + v * std::log(u)), 1e-13);
}

TEST(FormulaParser, ParametersAreConstantsAndFold) {
  FormulaProgram p;
  p.add_output(parse_formula("test", "a*sin(b*pi/2) + u", {.params = {{"a", 3}, {"b", 1}}}, p));
  p.prune();
  Jet out;
  p.eval(Jet::var_u(1), Jet::var_v(0), &out);
  EXPECT_DOUBLE_EQ(out.f, 4);
  EXPECT_EQ(p.num_nodes(), 2);  // u and u + 3: the constant part folded to one number
}

TEST(FormulaParser, CommonSubexpressionsAreOneNode) {
  FormulaProgram p;
  p.add_output(parse_formula("x", "v*cos(u)", {}, p));
  const int after_x = p.num_nodes();
  p.add_output(parse_formula("y", "v*cos(u) + cos(u)", {}, p));
  EXPECT_EQ(p.num_nodes(), after_x + 1);  // only the sum is new
}

TEST(FormulaParser, ErrorsNameTheFormulaAndTheColumn) {
  EXPECT_EQ(error_of("cos(u"), "test: cos(u: column 6: expected ')' (to close the '(' at column 4)");
  EXPECT_EQ(error_of("2 3"), "test: 2 3: column 3: expected an operator (+ - * / ^) before '3'");
  EXPECT_EQ(error_of("u +"), "test: u +: column 4: expected a number, a name or '('");
  EXPECT_EQ(error_of("u)"), "test: u): column 2: unmatched ')'");
  EXPECT_EQ(error_of("u * #"), "test: u * #: column 5: expected a number, a name or '(' at '#'");
  EXPECT_EQ(error_of("atan2(u)"), "test: atan2(u): column 1: atan2 takes 2 arguments, not 1");
  EXPECT_EQ(error_of("sqrt(-1) + u"), "test: sqrt(-1) + u: column 1: 'sqrt(-1)' is not a finite number");
  EXPECT_EQ(error_of("u + 1/0"), "test: u + 1/0: column 5: '1/0' is not a finite number");
  EXPECT_EQ(error_of("sin u"), "test: sin u: column 5: expected '(' after the function sin");
  EXPECT_EQ(error_of(""), "test: : column 1: expected a number, a name or '('");
}

TEST(FormulaParser, UnknownNamesGetTheNearestKnownOne) {
  EXPECT_EQ(error_of("sn(u)"), "test: sn(u): column 1: unknown function 'sn' (did you mean sin?)");
  EXPECT_EQ(error_of("2*pie"), "test: 2*pie: column 3: unknown name 'pie' (did you mean pi?)");
  EXPECT_EQ(error_of("w + 1"), "test: w + 1: column 1: unknown name 'w' (did you mean u?)");
  EXPECT_EQ(error_of("sqr(u)"), "test: sqr(u): column 1: unknown function 'sqr' (did you mean sqrt?)");
  EXPECT_EQ(error_of("cosine(u)"), "test: cosine(u): column 1: unknown function 'cosine'");
}

TEST(FormulaParser, ConstantFormulasRefuseUAndV) {
  EXPECT_DOUBLE_EQ(evaluate_constant_formula("d", "2*pi", {}), 2 * std::numbers::pi);
  try {
    evaluate_constant_formula("d", "2*u", {});
    FAIL();
  } catch (const FormulaError& e) {
    EXPECT_EQ(std::string(e.what()), "d: 2*u: column 3: u cannot appear here: the value must be a constant");
    EXPECT_EQ(e.column, 3);
  }
}

}  // namespace
}  // namespace unfurl
