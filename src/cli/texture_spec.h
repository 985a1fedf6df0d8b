#pragma once
/// The value of --texture, shared by `unfurl render` and the glTF export of `unfurl flatten`.
#include <string>

namespace unfurl::cli {

/// checker, stripes or grid, or an image file, with its square (tile) size in mm.
struct TextureSpec {
  std::string kind = "checker";  ///< checker, stripes, grid, or the image file's path
  double square_mm = 0;          ///< the square / tile size in mm; 0: not given (the caller's default)
};

/// Parses KIND or KIND:<mm> (the number after the last colon, digits and dots only: "a:b.png" is a
/// path). Throws UsageError for a size that is not a positive number.
TextureSpec parse_texture_spec(const std::string& text);

}  // namespace unfurl::cli
