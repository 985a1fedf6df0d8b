#include "core/surface/formula/formula_surface.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/error.h"
#include "core/surface/formula/formula_parser.h"

namespace unfurl {

FormulaSurface::FormulaSurface(std::string name, FormulaProgram program, ParamDomain domain,
                               std::vector<FormulaParam> params, std::optional<std::pair<int, int>> grid)
    : name_(std::move(name)), program_(std::move(program)), domain_(domain), params_(std::move(params)), grid_(grid) {
  if (program_.num_outputs() != 3) throw InvalidInput(error_message(name_, "a formula surface needs x, y and z"));
  program_.prune();
  // How the ends meet, from 9 samples along each end, to 1e-9 of the size of a coarse sampling.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(INFINITY), hi = -lo;
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      const Eigen::Vector3d p = position(domain_.u0 + (domain_.u1 - domain_.u0) * i / 8, domain_.v0 + (domain_.v1 - domain_.v0) * j / 8);
      if (!p.allFinite()) continue;
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double tol = 1e-9 * std::max(1.0, (hi - lo).allFinite() ? (hi - lo).norm() : 1.0);
  auto seam = [&](bool along_u) {
    bool same = true, flipped = true;
    for (int k = 0; k <= 8; ++k) {
      const double t = static_cast<double>(k) / 8, s = 1 - t;
      if (along_u) {
        const double v = domain_.v0 + (domain_.v1 - domain_.v0) * t, w = domain_.v0 + (domain_.v1 - domain_.v0) * s;
        const Eigen::Vector3d a = position(domain_.u0, v);
        same = same && (a - position(domain_.u1, v)).norm() <= tol;
        flipped = flipped && (a - position(domain_.u1, w)).norm() <= tol;
      } else {
        const double u = domain_.u0 + (domain_.u1 - domain_.u0) * t, w = domain_.u0 + (domain_.u1 - domain_.u0) * s;
        const Eigen::Vector3d a = position(u, domain_.v0);
        same = same && (a - position(u, domain_.v1)).norm() <= tol;
        flipped = flipped && (a - position(w, domain_.v1)).norm() <= tol;
      }
    }
    return same ? FormulaSeam::periodic : (flipped ? FormulaSeam::flipped : FormulaSeam::open);
  };
  seam_u_ = seam(true);
  seam_v_ = seam(false);
  domain_.periodic_u = seam_u_ == FormulaSeam::periodic;
  domain_.periodic_v = seam_v_ == FormulaSeam::periodic;
}

JetPoint FormulaSurface::eval(const Jet& u, const Jet& v) const {
  JetPoint p;
  program_.eval(u, v, p.data());
  return p;
}

std::string FormulaSurface::orientation_note() const {
  std::ostringstream os;
  if (seam_u_ == FormulaSeam::flipped)
    os << "non-orientable: its ends u=" << domain_.u0 << " and u=" << domain_.u1
       << " meet with v reversed (a Moebius band); it is sampled and flattened as the strip cut open along u=" << domain_.u0;
  else if (seam_v_ == FormulaSeam::flipped)
    os << "non-orientable: its ends v=" << domain_.v0 << " and v=" << domain_.v1
       << " meet with u reversed (a Moebius band); it is sampled and flattened as the strip cut open along v=" << domain_.v0;
  return os.str();
}

namespace {

// The first `c` in t[from, to) outside parentheses (the ',' of atan2(1,2) is no separator), else npos.
size_t find_top_level(const std::string& t, char c, size_t from, size_t to) {
  int depth = 0;
  for (size_t k = from; k < to && k < t.size(); ++k) {
    if (t[k] == '(') ++depth;
    if (t[k] == ')') --depth;
    if (t[k] == c && depth == 0) return k;
  }
  return std::string::npos;
}

// "U0:U1, V0:V1", each bound a constant formula; the statement's text shows in errors.
ParamDomain parse_domain(const FormulaStatement& s, const std::map<std::string, double>& params,
                         std::set<std::string>& used) {
  const std::string& t = s.text;
  const size_t comma = find_top_level(t, ',', s.value_start, t.size());
  auto fail = [&](size_t at, const std::string& why) {
    throw FormulaError(s.where, t, static_cast<int>(at) + 1, why);
  };
  if (comma == std::string::npos) fail(t.size(), "expected 'U0:U1, V0:V1' (two ranges separated by ',')");
  auto range = [&](size_t from, size_t to, const char* which) {
    const size_t colon = find_top_level(t, ':', from, to);
    if (colon == std::string::npos || colon >= to) fail(to, std::string("expected ':' in the ") + which + " range");
    const double a = evaluate_constant_formula(s.where, t, params, from, colon, &used);
    const double b = evaluate_constant_formula(s.where, t, params, colon + 1, to, &used);
    if (!(b > a)) {
      std::ostringstream os;
      os << "the " << which << " range " << a << ":" << b << " is empty (the end must exceed the start)";
      fail(from, os.str());
    }
    return std::pair{a, b};
  };
  const auto [u0, u1] = range(s.value_start, comma, "u");
  const auto [v0, v1] = range(comma + 1, t.size(), "v");
  ParamDomain d;
  d.u0 = u0;
  d.u1 = u1;
  d.v0 = v0;
  d.v1 = v1;
  return d;
}

}  // namespace

std::shared_ptr<const FormulaSurface> make_formula_surface(const SurfaceFormula& f,
                                                           const std::map<std::string, double>& overrides,
                                                           const std::optional<std::string>& domain_text) {
  std::map<std::string, double> values;
  std::vector<FormulaParam> params;
  std::set<std::string> used;
  for (const FormulaStatement& p : f.params) {
    const double def = evaluate_constant_formula(p.where, p.text, values, p.value_start);
    const auto it = overrides.find(p.key);
    const double value = it == overrides.end() ? def : it->second;
    values[p.key] = value;
    params.push_back({p.key, value, def});
    used.insert(p.key);
  }
  for (const auto& [name, value] : overrides)  // undeclared names given by --param are parameters too
    if (!values.count(name)) {
      values[name] = value;
      params.push_back({name, value, value});
    }
  FormulaProgram program;
  const FormulaNames names{.params = values, .uv = true, .used = &used};
  for (const FormulaStatement& c : f.coordinates)
    program.add_output(parse_formula(c.where, c.text, names, program, c.value_start));
  ParamDomain domain;
  if (domain_text) {
    domain = parse_domain({"--domain", *domain_text, "domain", 0}, values, used);
  } else if (f.domain) {
    domain = parse_domain(*f.domain, values, used);
  } else {
    throw InvalidInput(error_message(f.label, "no domain: give --domain U0:U1,V0:V1 or a 'domain = U0:U1, V0:V1' statement"));
  }
  for (const auto& [name, value] : overrides)  // a --param that no formula reads is a mistake
    if (!used.count(name)) {
      std::string list;
      for (const FormulaStatement& p : f.params) list += (list.empty() ? "" : ", ") + p.key;
      throw InvalidInput(error_message(f.label, "unknown parameter '" + name + "' (parameters: " +
                                                    (list.empty() ? "none" : list) + ")"));
    }
  return std::make_shared<const FormulaSurface>(f.label, std::move(program), domain, std::move(params), f.grid);
}

}  // namespace unfurl
