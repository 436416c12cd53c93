#include "image/image.h"

#include "base/error_codes.h"
#include "base/files.h"
#include "image/codec_module.h"
#include "image/ilbm.h"
#include "image/png.h"
#include "image/tga.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace rs {

namespace {

std::string lowered(std::string_view text) {
    std::string out(text);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool startsWith(std::span<const uint8_t> bytes, std::initializer_list<uint8_t> magic) {
    return bytes.size() >= magic.size() && std::equal(magic.begin(), magic.end(), bytes.begin());
}

} // namespace

Expected<void> checkImage(const Image& image) {
    std::string size = std::to_string(image.width) + "x" + std::to_string(image.height);
    if (image.width == 0 || image.height == 0) return makeError("image is empty (" + size + ")");
    if (image.channels != 3 && image.channels != 4) {
        return makeError("image has " + std::to_string(image.channels) +
                         " channels; only 3 (RGB) and 4 (RGBA) are supported");
    }
    uint64_t expected = uint64_t{image.width} * image.height * image.channels;
    if (image.pixels.size() != expected) {
        return makeError("image of " + size + "x" + std::to_string(image.channels) + " has " +
                         std::to_string(image.pixels.size()) + " bytes of pixels, needs " +
                         std::to_string(expected));
    }
    return {};
}

std::optional<ImageFormat> formatFromName(std::string_view name) {
    std::string n = lowered(name);
    if (n == "ilbm" || n == "iff") return ImageFormat::Ilbm;
    if (n == "png") return ImageFormat::Png;
    if (n == "tga" || n == "targa") return ImageFormat::Tga;
    if (n == "jpeg" || n == "jpg") return ImageFormat::Jpeg;
    return std::nullopt;
}

std::optional<ImageFormat> formatFromExtension(std::string_view path) {
    size_t slash = path.find_last_of('/');
    size_t dot = path.find_last_of('.');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)) {
        return std::nullopt;
    }
    std::string ext = lowered(path.substr(dot + 1));
    if (ext == "iff" || ext == "ilbm" || ext == "lbm") return ImageFormat::Ilbm;
    if (ext == "png") return ImageFormat::Png;
    if (ext == "tga") return ImageFormat::Tga;
    if (ext == "jpg" || ext == "jpeg") return ImageFormat::Jpeg;
    return std::nullopt;
}

std::string_view formatName(ImageFormat format) {
    switch (format) {
    case ImageFormat::Ilbm:
        return "ILBM";
    case ImageFormat::Png:
        return "PNG";
    case ImageFormat::Tga:
        return "TGA";
    case ImageFormat::Jpeg:
        return "JPEG";
    }
    return "unknown";
}

Expected<std::string> encodeImage(const Image& image, ImageFormat format,
                                  std::string_view nameForMessages) {
    if (auto ok = checkImage(image); !ok) {
        return makeError("cannot encode " + std::string(nameForMessages) + ": " +
                         ok.error().message);
    }
    Expected<std::string> bytes = makeError("unknown format");
    switch (format) {
    case ImageFormat::Ilbm:
        bytes = encodeIlbm(image);
        break;
    case ImageFormat::Png:
        bytes = encodePng(image);
        break;
    case ImageFormat::Tga:
        bytes = encodeTga(image);
        break;
    case ImageFormat::Jpeg:
        // The module's messages are complete already.
        return codec::encodeJpeg(image, nameForMessages);
    }
    if (!bytes) {
        return makeError("cannot encode " + std::string(nameForMessages) + " as " +
                         std::string(formatName(format)) + ": " + bytes.error().message);
    }
    return bytes;
}

Expected<void> writeImage(const std::string& path, const Image& image, ImageFormat format) {
    // Encoded in memory first, so nothing reaches the disk unless the whole file is ready.
    auto bytes = encodeImage(image, format, "'" + path + "'");
    if (!bytes) return bytes.error();
    auto written = writeFileAtomically(path, *bytes);
    // The file layer may name only its temporary file; the caller wants the target.
    if (!written && written.error().message.find(path) == std::string::npos) {
        return makeError("cannot write '" + path + "': " + written.error().message);
    }
    return written;
}

Expected<Image> decodeImage(std::span<const uint8_t> bytes, std::string_view nameForMessages) {
    if (bytes.empty()) {
        return makeError(std::string(nameForMessages) + ": empty file", err::kPictureRead);
    }
    if (startsWith(bytes, {'F', 'O', 'R', 'M'})) return decodeIlbm(bytes, nameForMessages);
    if (looksLikePng(bytes)) return decodePng(bytes, nameForMessages);
    if (startsWith(bytes, {0xFF, 0xD8, 0xFF})) {
        return codec::decode(bytes, nameForMessages, "jpeg", "JPEG");
    }
    auto byName = formatFromExtension(nameForMessages);
    if (byName == ImageFormat::Tga) return decodeTga(bytes, nameForMessages);
    // TGA is the one common format without a signature, and every format OpenImageIO reads by
    // signature breaks TGA's header rules, so TGA is tried first: a TGA never loads the module.
    // A valid TGA header with broken data is a broken TGA, and its error says why.
    auto tga = decodeTga(bytes, nameForMessages);
    if (tga || tga.error().code != err::kPictureFormat) return tga;
    std::string name(nameForMessages);
    if (!byName) {
        // Another format OIIO reads (BMP, TIFF, ...), by extension or by probing.
        auto other =
            codec::decode(bytes, nameForMessages, "", "a format other than IFF-ILBM, PNG and TGA");
        if (other || codec::knowsExtension(nameForMessages)) return other;
        if (auto loaded = codec::loadModule(); !loaded) {
            return makeError(name + ": unknown image format (not IFF-ILBM, PNG, JPEG or TGA; " +
                                 "other formats need the OpenImageIO codec module, which " +
                                 "cannot be loaded: " + loaded.error().message + ")",
                             err::kPictureFormat);
        }
        return makeError(name + ": unknown image format (not IFF-ILBM, PNG, JPEG, TGA or " +
                             "another format OpenImageIO reads)",
                         err::kPictureFormat);
    }
    // The extension promised a format whose signature is missing.
    std::string what = "not a JPEG file (no start-of-image marker)";
    if (byName == ImageFormat::Ilbm) what = "not an IFF-ILBM file (no FORM header)";
    if (byName == ImageFormat::Png) what = "not a PNG file (no PNG signature)";
    return makeError(name + ": " + what, err::kPictureFormat);
}

Expected<Image> readImage(const std::string& path) {
    auto bytes = readFile(path);
    if (!bytes) return Error{bytes.error().message, err::kPictureOpen};
    return decodeImage(std::span(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size()),
                       path);
}

} // namespace rs
