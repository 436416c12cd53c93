// image: the OpenImageIO side of image.h (PNG, TGA, JPEG and any other format OIIO reads).
// Internal to lib/image; every OIIO exception stops here.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

namespace rs::oiio {

// `formatHint` is an OIIO format name ("png", "jpeg", "targa", ...) or empty to let OIIO choose
// by the extension of `nameForMessages` and then by probing the content.
Expected<Image> decode(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                       std::string_view formatHint);

// Encodes PNG, TGA or JPEG into memory.
Expected<std::string> encode(const Image& image, ImageFormat format,
                             std::string_view nameForMessages);

// Whether OIIO has a reader for the extension of `name`.
bool knowsExtension(std::string_view name);

} // namespace rs::oiio
