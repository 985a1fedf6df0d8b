#pragma once
/// The angle preserver operator P of Bennis et al. 1991, section 3.3, steps 1-3.
/// Given three neighbouring surface points (M1, M2, M3), the unit normal n2 at M2, and the flat
/// images (P1, P2) of M1 and M2, it returns the point P3 of the plane that keeps the chord length
/// d(M2, M3) and the angle at M2 between M1 and M3 projected onto the tangent plane at M2:
///   1. project M1 and M3 onto the tangent plane T_M2 (M~1, M~3);
///   2. dilate M~3 about M2 so that d(M2, M3') = d(M2, M3);
///   3. take the coordinates (x1', x2') of M3' in the frame (M2; e1' = (M2 - M~1)/|.|, e2' = n2 x e1')
///      and rebuild P3 = P2 + x1' e1 + x2' e2 with e1 = (P2 - P1)/|.|, e2 = e1 turned by +90 degrees.
/// Written P3 = P_2(M3) in the paper. A frame oriented by n2 maps to a counter-clockwise plane.
#include <Eigen/Core>

namespace unfurl {

/// P3 as above. Degenerate cases get defined results, never NaN: if M3 == M2 (a collapsed row)
/// P3 = P2; if M~1 == M2 or P1 == P2 (no reference direction) the reference falls back to the
/// other, and if both are missing, P3 continues straight along e1 = +y.
Eigen::Vector2d angle_preserver(const Eigen::Vector3d& M1, const Eigen::Vector3d& M2, const Eigen::Vector3d& M3,
                                const Eigen::Vector3d& n2, const Eigen::Vector2d& P1, const Eigen::Vector2d& P2);

}  // namespace unfurl
