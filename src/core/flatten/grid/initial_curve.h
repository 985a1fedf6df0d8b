#pragma once
/// The initial curve of a grid piece (Bennis, Vezien and Igelsias 1991, section 2.1: "an
/// isoparametric curve is chosen as the initial curve") and its one text form, shared by the command
/// line, the viewer and the reports.
#include <string>

namespace unfurl {

/// An isoparametric initial curve: family U is C_index. (u = u_index) over j in [from, to];
/// family V is C_.index (v = v_index) over i in [from, to].
struct InitialCurve {
  enum class Family { U, V };
  Family family = Family::U;
  int index = 0;
  int from = 0, to = -1;  ///< inclusive index range along the curve; to = -1 means "to the end"
};

/// The curve as text: "u=I" or "v=J", with ":FROM-TO" when it has a range (to = -1 printed as "end").
std::string describe_curve(const InitialCurve& c);

/// The inverse of describe_curve: "u=I", "v=J", "u=I:FROM-TO" or "u=I:FROM-end", indices 0..999999.
/// Throws InvalidInput naming the text and the expected form otherwise.
InitialCurve parse_initial_curve(const std::string& text);

}  // namespace unfurl
