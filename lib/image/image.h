// image: 8-bit RGB(A) pictures in memory and their files. IFF-ILBM (ilbm.h) and TGA (tga.h) go
// through our own code, PNG through libpng (png.h); JPEG, and for reading whatever else
// OpenImageIO knows, go through the OpenImageIO codec module (codec_module.h), which is loaded
// only when such a picture is met. Nothing here throws; every failure is an Error naming the file.
#pragma once

#include "base/expected.h"

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rs {

// Readers refuse pictures with more pixels than this (2^28, 1 GiB as RGBA), so a corrupt header
// cannot make us allocate without bound.
inline constexpr uint64_t kMaxImagePixels = uint64_t{1} << 28;

// 8 bits per channel, rows top to bottom, channels 3 (RGB) or 4 (RGBA with straight alpha).
struct Image {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 3;
    std::vector<uint8_t> pixels;

    // A zero-filled image.
    static Image blank(uint32_t width, uint32_t height, uint32_t channels = 3) {
        Image image{width, height, channels, {}};
        image.pixels.assign(size_t{width} * height * channels, 0);
        return image;
    }

    bool hasAlpha() const { return channels == 4; }
    size_t offset(uint32_t x, uint32_t y) const { return (size_t{y} * width + x) * channels; }
    uint8_t* pixel(uint32_t x, uint32_t y) { return pixels.data() + offset(x, y); }
    const uint8_t* pixel(uint32_t x, uint32_t y) const { return pixels.data() + offset(x, y); }
    // Alpha of a pixel; 255 for an RGB image.
    uint8_t alpha(uint32_t x, uint32_t y) const { return hasAlpha() ? pixel(x, y)[3] : 255; }
};

// Whether `image` is well formed (non-zero size, 3 or 4 channels, pixel buffer of the right size).
Expected<void> checkImage(const Image& image);

enum class ImageFormat { Ilbm, Png, Tga, Jpeg };

// "ILBM"/"IFF", "PNG", "TGA"/"TARGA", "JPEG"/"JPG", in any case.
std::optional<ImageFormat> formatFromName(std::string_view name);
// .iff/.ilbm/.lbm, .png, .tga, .jpg/.jpeg, in any case.
std::optional<ImageFormat> formatFromExtension(std::string_view path);
// "ILBM", "PNG", "TGA", "JPEG".
std::string_view formatName(ImageFormat format);

// Writes atomically: the file appears complete or not at all. ILBM: 24 planes (32 for RGBA) as
// RayStorm writes them; PNG: 8-bit RGB(A) with a tEXt "Creator" = "RayStorm"; TGA: uncompressed
// true colour; JPEG: quality 75, alpha dropped. PNG, TGA and ILBM output depends only on the
// pixels.
Expected<void> writeImage(const std::string& path, const Image& image, ImageFormat format);

// The encoded file, as writeImage would write it. `nameForMessages` only labels errors.
Expected<std::string> encodeImage(const Image& image, ImageFormat format,
                                  std::string_view nameForMessages = "image");

// Recognises the format by content (IFF FORM, PNG signature, JPEG SOI), then by the name's
// extension (TGA has no magic), then tries TGA, then lets OpenImageIO probe. Alpha stays straight;
// greyscale and palette pictures come back as RGB(A); deeper samples are converted to 8 bits.
Expected<Image> readImage(const std::string& path);
Expected<Image> decodeImage(std::span<const uint8_t> bytes, std::string_view nameForMessages);

} // namespace rs
