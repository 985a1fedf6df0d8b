#pragma once
/// PNG encoding of 8-bit RGB images (W3C PNG specification, 2nd edition: IHDR, one zlib IDAT, IEND),
/// for the texture tiles the glTF export embeds.
#include <string>
#include <vector>

namespace unfurl {

/// The PNG file of a `width` x `height` RGB image, rows top to bottom, 3 bytes a pixel (`rgb` holds
/// width * height * 3 bytes). Throws InvalidInput for a size that does not match or is not positive.
std::string encode_png_rgb(int width, int height, const std::vector<unsigned char>& rgb);

}  // namespace unfurl
