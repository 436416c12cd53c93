// image: PNG through libpng, without OpenImageIO. Reads every colour type and bit depth
// (palette, tRNS, grey, 16-bit, interlaced) into 8-bit RGB(A) with straight alpha; writes 8-bit
// RGB(A) with one tEXt "Creator" = "RayStorm". libpng reports errors by longjmp; that jump never
// crosses a frame holding a C++ object, and every error comes back as an Error value.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rs {

// Whether `bytes` starts with the PNG signature.
bool looksLikePng(std::span<const uint8_t> bytes);

// 16-bit samples become (v + 128) / 257, v * 255 / 65535 rounded; samples of 1, 2 and 4 bits
// are scaled to 0..255; gamma and colour chunks are ignored, as OpenImageIO did.
Expected<Image> decodePng(std::span<const uint8_t> bytes, std::string_view nameForMessages);

// `image` must pass checkImage. The bytes depend only on the pixels (and the zlib version).
Expected<std::string> encodePng(const Image& image);

} // namespace rs
