// image: our own Truevision TGA encoder and decoder. Every length in a file is checked against
// the bytes before it is used, and the pixels come out as OpenImageIO gave them before we read
// TGA ourselves (brushes depend on that), but for colour maps that start past entry 0: there
// OpenImageIO indexed past the map, and we follow the specification, as netpbm's tgatoppm does.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rs {

// Uncompressed true colour, 24 bits (32 with alpha, 8 attribute bits), rows bottom first, with a
// TGA 2.0 extension area (alpha type 3, straight, for RGBA) and footer. `image` must pass
// checkImage; fails for sizes the header cannot hold (over 65535).
Expected<std::string> encodeTga(const Image& image);

// Reads image types 1, 2, 3 (colour-mapped, true colour, grey) and their RLE forms 9, 10, 11, in
// any of the four origins. True colour of 15/16 bits gives RGB (each 5-bit value v becomes
// v << 3 | v >> 2; the attribute bit is ignored), 24 bits RGB, 32 bits RGBA; grey of 8 bits
// gives RGB, 16 bits (grey, alpha) RGBA; a colour map of 15, 16, 24 or 32 bits gives RGB.
// TGA has no signature: a header that breaks the rules is refused as "not a TGA file".
Expected<Image> decodeTga(std::span<const uint8_t> bytes, std::string_view nameForMessages);

} // namespace rs
