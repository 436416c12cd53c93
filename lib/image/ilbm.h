// image: our own IFF-ILBM (EA IFF 85 interleaved bitmap) encoder and decoder.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rs {

struct IlbmReadOptions {
    // Old Amiga programs wrote 4-bit colour registers into the high nibble of each CMAP byte
    // (0xF0 for full intensity). When set and every CMAP byte has a zero low nibble, each value
    // v becomes v | v >> 4 (0xF0 -> 0xFF), as netpbm's `ilbmtoppm -adjustcolors` does. Off by
    // default: such a CMAP is taken at face value.
    bool expandNibbleColormap = false;
};

// Whether `bytes` starts like an IFF-ILBM file (FORM....ILBM).
bool looksLikeIlbm(std::span<const uint8_t> bytes);

// FORM ILBM with BMHD then BODY, as RayStorm's SAVEPIC writes it: 24 planes (planes 0-7 red,
// least significant bit first, then green, then blue), masking none, every plane-row packed
// with ByteRun1 on its own, leftmost pixel in bit 7. An RGBA image gets 8 more planes (24-31)
// for alpha, the usual 32-plane deep ILBM. Fails for sizes BMHD cannot hold (over 65535).
Expected<std::string> encodeIlbm(const Image& image);

// Reads deep ILBMs (24 planes RGB, 32 planes RGBA), palette ILBMs of 1-8 planes (CMAP; without
// one the indices are a grey ramp), extra half-brite (CAMG 0x80, 6 planes) and hold-and-modify
// (CAMG 0x800, 3-8 planes: HAM6, HAM8 and the rarer depths), ByteRun1 or uncompressed BODY.
// Masking 1 (a mask plane after each row's planes) and 2 (BMHD's transparent colour, palette
// and EHB pictures only) give an RGBA image; masking 3 (lasso) is treated as none. Chunks other
// than BMHD, CMAP, CAMG and BODY are skipped.
Expected<Image> decodeIlbm(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                           const IlbmReadOptions& options = {});

} // namespace rs
