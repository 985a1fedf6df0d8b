#pragma once
/// The pattern as ASCII DXF R12 (AC1009, the newest version cutting-room software reads) on the
/// layers of ASTM D6673 / AAMA: 1 piece boundary (the cut line), 14 sew line (the flat outline),
/// 7 grain line, 4 notches, 15 annotation text (names, seam lengths, the check square). One block per
/// piece, inserted at the origin, coordinates in millimetres in the layout frame.
#include <string>

#include "core/pattern/pattern.h"

namespace unfurl {

/// The layer numbers used, as DXF layer names.
namespace dxf_layer {
inline constexpr const char* boundary = "1";
inline constexpr const char* notches = "4";
inline constexpr const char* grain = "7";
inline constexpr const char* sew = "14";
inline constexpr const char* text = "15";
}  // namespace dxf_layer

/// DXF R12 bytes of `p`: closed POLYLINEs for the cut and sewing lines, LINEs for grain line and
/// notches, TEXT for the piece name ("Piece Name: sole", AAMA's piece system text, on layer 1) and
/// the seam lengths (layer 15).
std::string pattern_dxf(const Pattern& p);

}  // namespace unfurl
