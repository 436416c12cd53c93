#include "image/tga.h"

#include "base/error_codes.h"

#include <array>
#include <cstring>
#include <vector>

namespace rs {

namespace {

constexpr size_t kHeaderSize = 18;
constexpr size_t kExtensionAreaSize = 495;
constexpr size_t kExtensionSoftwareId = 426;
constexpr size_t kExtensionAttributesType = 494;
constexpr uint8_t kAttributesNone = 0;
constexpr uint8_t kAttributesStraightAlpha = 3;
// The footer's signature, with its terminating NUL: 18 bytes.
constexpr char kFooterSignature[] = "TRUEVISION-XFILE.";

constexpr uint8_t kDescriptorRightToLeft = 0x10;
constexpr uint8_t kDescriptorTopToBottom = 0x20;

// An RLE packet is a count byte and at least one pixel, and stands for at most 128 pixels.
constexpr uint64_t kRlePacketPixels = 128;

enum class Kind { ColourMapped, TrueColour, Grey };

struct TgaHeader {
    uint8_t idLength = 0;
    uint8_t colourMapType = 0;
    uint8_t imageType = 0;
    uint16_t mapFirst = 0;
    uint16_t mapLength = 0;
    uint8_t mapEntryBits = 0;
    uint16_t width = 0;
    uint16_t height = 0;
    uint8_t pixelBits = 0;
    uint8_t descriptor = 0;
};

uint16_t le16(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] | p[1] << 8);
}

void putLe16(std::string& out, uint32_t v) {
    out.push_back(static_cast<char>(v & 0xFF));
    out.push_back(static_cast<char>(v >> 8 & 0xFF));
}

void putLe32(std::string& out, uint32_t v) {
    putLe16(out, v & 0xFFFF);
    putLe16(out, v >> 16);
}

// A 5-bit value as 8 bits, by repeating its high bits (31 becomes 255).
uint8_t expand5(uint32_t v) {
    return static_cast<uint8_t>(v << 3 | v >> 2);
}

bool isTrueColourDepth(uint32_t bits) {
    return bits == 15 || bits == 16 || bits == 24 || bits == 32;
}

// One stored true-colour pixel (little-endian 16 bits, or BGR(A)) as RGB, or RGBA for 32 bits.
void trueColour(const uint8_t* p, uint32_t bits, uint8_t* out) {
    if (bits == 15 || bits == 16) {
        uint32_t v = le16(p);
        out[0] = expand5(v >> 10 & 0x1F);
        out[1] = expand5(v >> 5 & 0x1F);
        out[2] = expand5(v & 0x1F);
        return;
    }
    out[0] = p[2];
    out[1] = p[1];
    out[2] = p[0];
    if (bits == 32) out[3] = p[3];
}

class TgaDecoder {
  public:
    TgaDecoder(std::span<const uint8_t> bytes, std::string_view name)
        : bytes_(bytes), name_(name) {}

    Expected<Image> decode() {
        if (bytes_.size() < kHeaderSize) {
            return notTga("only " + std::to_string(bytes_.size()) +
                          " bytes, shorter than the 18-byte header");
        }
        readHeader();
        if (auto ok = checkHeader(); !ok) return ok.error();
        size_t at = kHeaderSize + header_.idLength;
        size_t mapBytes = header_.colourMapType == 1
                              ? size_t{header_.mapLength} * ((header_.mapEntryBits + 7u) / 8u)
                              : 0;
        if (at + mapBytes > bytes_.size()) {
            return fail("truncated file: the header's ID and colour map need " +
                        std::to_string(at + mapBytes) + " bytes, the file has " +
                        std::to_string(bytes_.size()));
        }
        if (kind_ == Kind::ColourMapped) readColourMap(bytes_.data() + at);
        at += mapBytes;

        uint32_t channels = (kind_ == Kind::TrueColour && header_.pixelBits == 32) ||
                                    (kind_ == Kind::Grey && header_.pixelBits == 16)
                                ? 4
                                : 3;
        std::span<const uint8_t> data = bytes_.subspan(at);
        // Checked before the pixels are allocated: the bytes must be able to hold them.
        uint64_t count = pixelCount();
        if (!rle_ && count * pixelBytes_ > data.size()) return truncated(data.size() / pixelBytes_);
        uint64_t fewestPackets = (count + kRlePacketPixels - 1) / kRlePacketPixels;
        if (rle_ && fewestPackets * (1 + pixelBytes_) > data.size()) return truncated(0);
        image_ = Image::blank(header_.width, header_.height, channels);
        auto done = rle_ ? readRle(data) : readUncompressed(data);
        if (!done) return done.error();
        return std::move(image_);
    }

  private:
    Error fail(const std::string& what, int code = err::kPictureRead) const {
        return makeError(std::string(name_) + ": " + what, code);
    }
    Error notTga(const std::string& why) const {
        return fail("not a TGA file (" + why + ")", err::kPictureFormat);
    }

    void readHeader() {
        const uint8_t* p = bytes_.data();
        header_.idLength = p[0];
        header_.colourMapType = p[1];
        header_.imageType = p[2];
        header_.mapFirst = le16(p + 3);
        header_.mapLength = le16(p + 5);
        header_.mapEntryBits = p[7];
        header_.width = le16(p + 12);
        header_.height = le16(p + 14);
        header_.pixelBits = p[16];
        header_.descriptor = p[17];
    }

    Expected<void> checkHeader() {
        const TgaHeader& h = header_;
        if (h.colourMapType > 1) {
            return notTga("colour map type " + std::to_string(h.colourMapType));
        }
        switch (h.imageType) {
        case 1:
        case 9:
            kind_ = Kind::ColourMapped;
            break;
        case 2:
        case 10:
            kind_ = Kind::TrueColour;
            break;
        case 3:
        case 11:
            kind_ = Kind::Grey;
            break;
        case 0:
            return fail("the file holds no image (image type 0)", err::kPictureFormat);
        default:
            return notTga("image type " + std::to_string(h.imageType));
        }
        rle_ = h.imageType >= 9;
        std::string depth = std::to_string(h.pixelBits) + " bits per pixel";
        switch (kind_) {
        case Kind::ColourMapped:
            if (h.colourMapType != 1) return notTga("colour-mapped image without a colour map");
            if (h.pixelBits != 8 && h.pixelBits != 16) {
                return notTga("colour-mapped image of " + depth);
            }
            if (!isTrueColourDepth(h.mapEntryBits)) {
                return notTga("colour map entries of " + std::to_string(h.mapEntryBits) + " bits");
            }
            if (h.mapLength == 0) return notTga("colour-mapped image with an empty colour map");
            break;
        case Kind::TrueColour:
            if (!isTrueColourDepth(h.pixelBits)) return notTga("true-colour image of " + depth);
            break;
        case Kind::Grey:
            if (h.pixelBits != 8 && h.pixelBits != 16) return notTga("grey image of " + depth);
            break;
        }
        if (h.width == 0 || h.height == 0) {
            return fail("image has no pixels (" + std::to_string(h.width) + "x" +
                        std::to_string(h.height) + ")");
        }
        // Sides are 16 bits, so at most 2^32 pixels: the limit still applies.
        if (uint64_t{h.width} * h.height > kMaxImagePixels) {
            return fail("image of " + std::to_string(h.width) + "x" + std::to_string(h.height) +
                        " pixels is larger than the limit of " + std::to_string(kMaxImagePixels) +
                        " pixels");
        }
        pixelBytes_ = (h.pixelBits + 7u) / 8u;
        return {};
    }

    void readColourMap(const uint8_t* p) {
        uint32_t entryBytes = (header_.mapEntryBits + 7u) / 8u;
        colourMap_.resize(header_.mapLength);
        for (auto& entry : colourMap_) {
            uint8_t rgba[4];
            // A 32-bit map's alpha is dropped, as OpenImageIO did.
            trueColour(p, header_.mapEntryBits, rgba);
            std::memcpy(entry.data(), rgba, 3);
            p += entryBytes;
        }
    }

    // Stores the `index`th pixel of the file, in its stored order, at its place in the image.
    Expected<void> put(uint64_t index, const uint8_t* p) {
        uint32_t width = header_.width, height = header_.height;
        uint32_t column = uint32_t(index % width), row = uint32_t(index / width);
        uint32_t x = header_.descriptor & kDescriptorRightToLeft ? width - 1 - column : column;
        uint32_t y = header_.descriptor & kDescriptorTopToBottom ? row : height - 1 - row;
        uint8_t* out = image_.pixel(x, y);
        switch (kind_) {
        case Kind::TrueColour:
            trueColour(p, header_.pixelBits, out);
            break;
        case Kind::Grey:
            out[0] = out[1] = out[2] = p[0];
            if (header_.pixelBits == 16) out[3] = p[1];
            break;
        case Kind::ColourMapped: {
            uint32_t stored = header_.pixelBits == 16 ? le16(p) : p[0];
            if (stored < header_.mapFirst || stored - header_.mapFirst >= colourMap_.size()) {
                return fail("colour index " + std::to_string(stored) +
                            " is outside the colour map (entries " +
                            std::to_string(header_.mapFirst) + " to " +
                            std::to_string(header_.mapFirst + colourMap_.size() - 1) + ")");
            }
            std::memcpy(out, colourMap_[stored - header_.mapFirst].data(), 3);
            break;
        }
        }
        return {};
    }

    uint64_t pixelCount() const { return uint64_t{header_.width} * header_.height; }

    Error truncated(uint64_t index) const {
        return fail("truncated file: the image data ends after " + std::to_string(index) + " of " +
                    std::to_string(pixelCount()) + " pixels");
    }

    Expected<void> readUncompressed(std::span<const uint8_t> data) {
        uint64_t count = pixelCount();
        for (uint64_t i = 0; i < count; ++i) {
            if (auto ok = put(i, data.data() + i * pixelBytes_); !ok) return ok;
        }
        return {};
    }

    Expected<void> readRle(std::span<const uint8_t> data) {
        uint64_t count = pixelCount();
        size_t at = 0;
        uint64_t index = 0;
        while (index < count) {
            if (at >= data.size()) return truncated(index);
            uint8_t control = data[at++];
            uint64_t run = (control & 0x7Fu) + 1u;
            if (run > count - index) {
                return fail("RLE packet of " + std::to_string(run) + " pixels runs past the " +
                            std::to_string(count) + " pixels of the image");
            }
            bool repeat = control & 0x80;
            uint64_t stored = repeat ? 1 : run;
            if (stored * pixelBytes_ > data.size() - at) return truncated(index);
            for (uint64_t i = 0; i < run; ++i) {
                const uint8_t* p = data.data() + at + (repeat ? 0 : i * pixelBytes_);
                if (auto ok = put(index + i, p); !ok) return ok;
            }
            at += stored * pixelBytes_;
            index += run;
        }
        return {};
    }

    std::span<const uint8_t> bytes_;
    std::string_view name_;
    TgaHeader header_;
    Kind kind_ = Kind::TrueColour;
    bool rle_ = false;
    uint32_t pixelBytes_ = 0;
    std::vector<std::array<uint8_t, 3>> colourMap_;
    Image image_;
};

} // namespace

Expected<std::string> encodeTga(const Image& image) {
    if (image.width > 0xFFFF || image.height > 0xFFFF) {
        return makeError("TGA cannot hold " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + " pixels (at most 65535 on a side)");
    }
    bool alpha = image.hasAlpha();
    std::string out;
    out.reserve(kHeaderSize + image.pixels.size() + kExtensionAreaSize + 26);
    out.push_back(0);    // no image ID
    out.push_back(0);    // no colour map
    out.push_back(2);    // uncompressed true colour
    out.append(5, '\0'); // colour map specification
    putLe16(out, 0);     // x origin
    putLe16(out, 0);     // y origin
    putLe16(out, image.width);
    putLe16(out, image.height);
    out.push_back(alpha ? 32 : 24);
    out.push_back(alpha ? 8 : 0); // attribute bits; rows bottom first, left to right
    for (uint32_t row = 0; row < image.height; ++row) {
        for (uint32_t x = 0; x < image.width; ++x) {
            const uint8_t* p = image.pixel(x, image.height - 1 - row);
            out.push_back(static_cast<char>(p[2]));
            out.push_back(static_cast<char>(p[1]));
            out.push_back(static_cast<char>(p[0]));
            if (alpha) out.push_back(static_cast<char>(p[3]));
        }
    }
    // The TGA 2.0 extension area says how to take the alpha channel: straight, not
    // premultiplied.
    size_t extension = out.size();
    if (extension > 0xFFFFFFFFu) {
        return makeError("TGA cannot hold " + std::to_string(image.pixels.size()) +
                         " bytes of pixels (the footer's offsets are 32 bits)");
    }
    std::string area(kExtensionAreaSize, '\0');
    area[0] = static_cast<char>(kExtensionAreaSize & 0xFF);
    area[1] = static_cast<char>(kExtensionAreaSize >> 8);
    std::memcpy(area.data() + kExtensionSoftwareId, "RayStorm", 8);
    area[kExtensionAttributesType] =
        static_cast<char>(alpha ? kAttributesStraightAlpha : kAttributesNone);
    out += area;
    putLe32(out, static_cast<uint32_t>(extension));
    putLe32(out, 0); // no developer directory
    out.append(kFooterSignature, sizeof kFooterSignature);
    return out;
}

Expected<Image> decodeTga(std::span<const uint8_t> bytes, std::string_view nameForMessages) {
    return TgaDecoder(bytes, nameForMessages).decode();
}

} // namespace rs
