// image: the host side of the OpenImageIO codec module (codec_module_abi.h). Finds the module,
// loads it with dlopen the first time a picture needs it and keeps it for the life of the
// process; until then no part of OpenImageIO is in the process. Internal to lib/image.
#pragma once

#include "base/expected.h"
#include "image/image.h"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace rs::codec {

// The module's file name.
inline constexpr std::string_view kModuleFileName = "rs_codec_oiio.so";
// When set (and not empty), the one path tried for the module; nothing else is looked at.
inline constexpr const char* kModuleVariable = "RS_CODEC_MODULE";

// Where the module is looked for, in order; the first file that exists is loaded, and if it
// cannot be, that is the error (no later candidate stands in for a broken module):
//   $RS_CODEC_MODULE alone, when set; otherwise
//   the executable's directory (from /proc/self/exe)/rs_codec_oiio.so,
//   the executable's directory/../lib/raystorm/rs_codec_oiio.so (the installed layout, and
//   build/rsc and build/rsrun in the build tree),
//   the build tree's lib/raystorm/rs_codec_oiio.so (for binaries still in their build tree).
std::vector<std::string> moduleCandidates();

// Loads the module if that has not been tried yet; the error says what was looked for and
// why it failed.
Expected<void> loadModule();

// Decodes through OpenImageIO; `formatHint` as in RsCodecModule::decode. `needs` says what
// asked for the module ("JPEG", "a picture in another format") when it cannot be loaded.
Expected<Image> decode(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                       std::string_view formatHint, std::string_view needs);

// Encodes a checked image as JPEG, quality 75, alpha dropped.
Expected<std::string> encodeJpeg(const Image& image, std::string_view nameForMessages);

// Whether OpenImageIO has a reader for the extension of `name`; false when the module cannot
// be loaded.
bool knowsExtension(std::string_view name);

} // namespace rs::codec
