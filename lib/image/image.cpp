#include "image/image.h"

#include "base/error_codes.h"
#include "base/files.h"
#include "image/ilbm.h"
#include "image/oiio_codec.h"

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
    if (format == ImageFormat::Ilbm) {
        auto bytes = encodeIlbm(image);
        if (!bytes) {
            return makeError("cannot encode " + std::string(nameForMessages) + ": " +
                             bytes.error().message);
        }
        return bytes;
    }
    return oiio::encode(image, format, nameForMessages);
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
    if (startsWith(bytes, {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A})) {
        return oiio::decode(bytes, nameForMessages, "png");
    }
    if (startsWith(bytes, {0xFF, 0xD8, 0xFF})) return oiio::decode(bytes, nameForMessages, "jpeg");
    auto byName = formatFromExtension(nameForMessages);
    if (byName == ImageFormat::Tga) return oiio::decode(bytes, nameForMessages, "targa");
    if (!byName) {
        // Another format OIIO reads (BMP, TIFF, ...), by extension or by probing.
        bool known = oiio::knowsExtension(nameForMessages);
        auto other = oiio::decode(bytes, nameForMessages, "");
        if (other || known) return other;
    }
    // No magic and no telling extension: TGA is the one common format without a signature.
    auto tga = oiio::decode(bytes, nameForMessages, "targa");
    if (tga) return tga;
    // The extension promised a format whose signature is missing.
    std::string what = "unknown image format (not IFF-ILBM, PNG, JPEG, or readable as TGA)";
    if (byName == ImageFormat::Ilbm) what = "not an IFF-ILBM file (no FORM header)";
    if (byName == ImageFormat::Png) what = "not a PNG file (no PNG signature)";
    if (byName == ImageFormat::Jpeg) what = "not a JPEG file (no start-of-image marker)";
    return makeError(std::string(nameForMessages) + ": " + what, err::kPictureFormat);
}

Expected<Image> readImage(const std::string& path) {
    auto bytes = readFile(path);
    if (!bytes) return Error{bytes.error().message, err::kPictureOpen};
    return decodeImage(std::span(reinterpret_cast<const uint8_t*>(bytes->data()), bytes->size()),
                       path);
}

} // namespace rs
