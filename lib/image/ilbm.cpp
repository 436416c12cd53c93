#include "image/ilbm.h"

#include "base/error_codes.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>
#include <optional>
#include <vector>

namespace rs {

namespace {

constexpr uint32_t kCamgExtraHalfBrite = 0x80;
constexpr uint32_t kCamgHoldAndModify = 0x800;

constexpr int kMaskNone = 0;
constexpr int kMaskPlane = 1;
constexpr int kMaskTransparentColour = 2;
constexpr int kMaskLasso = 3;

constexpr int kCompressionNone = 0;
constexpr int kCompressionByteRun1 = 1;

// One ByteRun1 control byte plus its data byte can stand for at most 128 bytes.
constexpr uint64_t kByteRun1MaxExpansion = 64;

uint16_t be16(const uint8_t* p) {
    return static_cast<uint16_t>(p[0] << 8 | p[1]);
}
uint32_t be32(const uint8_t* p) {
    return uint32_t{p[0]} << 24 | uint32_t{p[1]} << 16 | uint32_t{p[2]} << 8 | p[3];
}

void putBe16(std::string& out, uint32_t v) {
    out.push_back(static_cast<char>(v >> 8 & 0xFF));
    out.push_back(static_cast<char>(v & 0xFF));
}
void putBe32(std::string& out, uint32_t v) {
    putBe16(out, v >> 16);
    putBe16(out, v & 0xFFFF);
}

bool idIs(const uint8_t* p, const char* id) {
    return std::memcmp(p, id, 4) == 0;
}

// A chunk ID for a message: the four characters if printable, else hex.
std::string chunkName(const uint8_t* p) {
    bool printable = true;
    for (int i = 0; i < 4; ++i) printable = printable && p[i] >= 0x20 && p[i] < 0x7F;
    if (printable) return "'" + std::string(reinterpret_cast<const char*>(p), 4) + "'";
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08X", be32(p));
    return hex;
}

size_t rowBytesFor(uint32_t width) {
    return (size_t{width} + 15) / 16 * 2;
}

// Appends `row` packed with ByteRun1: runs of three or more equal bytes are replicated, the
// rest goes into literal groups of up to 128 bytes.
void packByteRun1(const uint8_t* row, size_t n, std::string& out) {
    size_t literalStart = 0;
    size_t i = 0;
    auto flushLiteral = [&](size_t end) {
        while (literalStart < end) {
            size_t count = std::min<size_t>(end - literalStart, 128);
            out.push_back(static_cast<char>(count - 1));
            out.append(reinterpret_cast<const char*>(row + literalStart), count);
            literalStart += count;
        }
    };
    while (i < n) {
        size_t run = 1;
        while (i + run < n && run < 128 && row[i + run] == row[i]) ++run;
        if (run >= 3) {
            flushLiteral(i);
            out.push_back(static_cast<char>(1 - static_cast<int>(run)));
            out.push_back(static_cast<char>(row[i]));
            i += run;
            literalStart = i;
        } else {
            i += run;
        }
    }
    flushLiteral(n);
}

void appendChunk(std::string& out, const char* id, const std::string& data) {
    out.append(id, 4);
    putBe32(out, static_cast<uint32_t>(data.size()));
    out += data;
    if (data.size() & 1) out.push_back('\0');
}

struct Bitmap {
    uint32_t width = 0;
    uint32_t height = 0;
    int planes = 0;
    int masking = 0;
    int compression = 0;
    uint32_t transparentColour = 0;
};

struct Chunk {
    const uint8_t* data = nullptr;
    size_t size = 0;
};

enum class PixelKind { Palette, ExtraHalfBrite, HoldAndModify, Deep };

using Rgb = std::array<uint8_t, 3>;

class IlbmDecoder {
  public:
    IlbmDecoder(std::span<const uint8_t> bytes, std::string_view name,
                const IlbmReadOptions& options)
        : bytes_(bytes), name_(name), options_(options) {}

    Expected<Image> decode();

  private:
    Error fail(const std::string& what) const {
        return makeError(std::string(name_) + ": " + what, err::kPictureRead);
    }
    Expected<void> readChunks();
    Expected<void> readBitmapHeader();
    Expected<void> readColourTable();
    Expected<std::vector<uint8_t>> unpackBody(size_t planeRows) const;
    Expected<Image> convert(const std::vector<uint8_t>& body) const;
    Expected<Rgb> colour(uint32_t index, uint32_t x, uint32_t y) const;

    std::span<const uint8_t> bytes_;
    std::string_view name_;
    IlbmReadOptions options_;

    std::optional<Chunk> bmhd_, cmap_, camg_, body_;
    bool directColour_ = false;
    Bitmap bitmap_;
    PixelKind kind_ = PixelKind::Palette;
    std::vector<Rgb> colours_;
    int hamDataBits_ = 0;
    bool alpha_ = false;
};

Expected<void> IlbmDecoder::readChunks() {
    if (bytes_.empty()) return fail("empty file");
    if (bytes_.size() < 12) {
        return fail("too short for an IFF file (" + std::to_string(bytes_.size()) + " bytes)");
    }
    const uint8_t* base = bytes_.data();
    if (!idIs(base, "FORM")) return fail("not an IFF file (no FORM header)");
    uint32_t formSize = be32(base + 4);
    if (formSize < 4) return fail("FORM size " + std::to_string(formSize) + " is too small");
    if (formSize > bytes_.size() - 8) {
        return fail("truncated file: FORM says " + std::to_string(formSize) + " bytes but only " +
                    std::to_string(bytes_.size() - 8) + " follow");
    }
    if (!idIs(base + 8, "ILBM")) {
        return fail("FORM type " + chunkName(base + 8) + " is not ILBM");
    }
    size_t end = 8 + size_t{formSize};
    size_t pos = 12;
    while (pos < end) {
        if (end - pos < 8) {
            return fail("truncated chunk header at offset " + std::to_string(pos) + " (" +
                        std::to_string(end - pos) + " bytes left in FORM)");
        }
        const uint8_t* header = base + pos;
        uint32_t size = be32(header + 4);
        if (size > end - pos - 8) {
            return fail("chunk " + chunkName(header) + " at offset " + std::to_string(pos) +
                        " says " + std::to_string(size) + " bytes but the FORM has only " +
                        std::to_string(end - pos - 8) + " left");
        }
        Chunk chunk{header + 8, size};
        auto keepFirst = [&](std::optional<Chunk>& slot) {
            if (!slot) slot = chunk;
        };
        if (idIs(header, "BMHD"))
            keepFirst(bmhd_);
        else if (idIs(header, "CMAP"))
            keepFirst(cmap_);
        else if (idIs(header, "CAMG"))
            keepFirst(camg_);
        else if (idIs(header, "BODY"))
            keepFirst(body_);
        else if (idIs(header, "DCOL"))
            directColour_ = true;
        // Odd-sized chunks are followed by a pad byte, which a FORM may leave out at its end.
        pos += 8 + size_t{size} + (size & 1);
    }
    if (!bmhd_) return fail("no BMHD chunk");
    if (!body_) return fail("no BODY chunk");
    return {};
}

Expected<void> IlbmDecoder::readBitmapHeader() {
    if (bmhd_->size < 20) {
        return fail("BMHD is " + std::to_string(bmhd_->size) + " bytes, needs 20");
    }
    const uint8_t* p = bmhd_->data;
    bitmap_.width = be16(p);
    bitmap_.height = be16(p + 2);
    bitmap_.planes = p[8];
    bitmap_.masking = p[9];
    bitmap_.compression = p[10];
    bitmap_.transparentColour = be16(p + 12);
    const std::string size = std::to_string(bitmap_.width) + "x" + std::to_string(bitmap_.height);
    if (bitmap_.width == 0 || bitmap_.height == 0) {
        return fail("BMHD gives an empty image (" + size + ")");
    }
    if (uint64_t{bitmap_.width} * bitmap_.height > kMaxImagePixels) {
        return fail("image of " + size + " pixels is larger than the limit of " +
                    std::to_string(kMaxImagePixels) + " pixels");
    }
    if (bitmap_.compression != kCompressionNone && bitmap_.compression != kCompressionByteRun1) {
        return fail("unsupported BODY compression " + std::to_string(bitmap_.compression) +
                    " (only 0, none, and 1, ByteRun1)");
    }
    if (bitmap_.masking > kMaskLasso) {
        return fail("unknown masking " + std::to_string(bitmap_.masking));
    }
    if (directColour_) return fail("direct-colour ILBMs (DCOL chunk) are not supported");
    uint32_t camg = camg_ && camg_->size >= 4 ? be32(camg_->data) : 0;
    int planes = bitmap_.planes;
    if (planes == 24 || planes == 32) {
        kind_ = PixelKind::Deep;
    } else if (planes >= 1 && planes <= 8) {
        if (camg & kCamgHoldAndModify) {
            if (planes < 3) {
                return fail("CAMG asks for hold-and-modify with only " + std::to_string(planes) +
                            " planes");
            }
            kind_ = PixelKind::HoldAndModify;
            hamDataBits_ = planes - 2;
        } else if ((camg & kCamgExtraHalfBrite) && planes == 6) {
            kind_ = PixelKind::ExtraHalfBrite;
        } else {
            kind_ = PixelKind::Palette;
        }
    } else {
        return fail("unsupported number of planes: " + std::to_string(planes) +
                    " (1-8 with a CMAP, 24 or 32)");
    }
    alpha_ = planes == 32 || bitmap_.masking == kMaskPlane ||
             (bitmap_.masking == kMaskTransparentColour &&
              (kind_ == PixelKind::Palette || kind_ == PixelKind::ExtraHalfBrite));
    return {};
}

Expected<void> IlbmDecoder::readColourTable() {
    if (kind_ == PixelKind::Deep) return {};
    int indexBits = kind_ == PixelKind::HoldAndModify    ? hamDataBits_
                    : kind_ == PixelKind::ExtraHalfBrite ? 5
                                                         : bitmap_.planes;
    size_t wanted = size_t{1} << indexBits;
    if (kind_ == PixelKind::ExtraHalfBrite) wanted = 64; // the file may give all 64 colours
    if (!cmap_) {
        // No colour table: the indices are grey levels, as netpbm reads such files.
        size_t levels = size_t{1} << indexBits;
        for (size_t i = 0; i < levels; ++i) {
            auto v = static_cast<uint8_t>((i * 255 + (levels - 1) / 2) / (levels - 1));
            colours_.push_back({v, v, v});
        }
        return {};
    }
    // A CMAP may hold fewer colours than the planes can address, or a stray extra byte.
    size_t count = std::min(cmap_->size / 3, wanted);
    bool nibblesOnly = true;
    for (size_t i = 0; i < count * 3; ++i)
        nibblesOnly = nibblesOnly && (cmap_->data[i] & 0x0F) == 0;
    bool expand = options_.expandNibbleColormap && nibblesOnly;
    for (size_t i = 0; i < count; ++i) {
        Rgb c{};
        for (int k = 0; k < 3; ++k) {
            uint8_t v = cmap_->data[i * 3 + k];
            c[k] = expand ? static_cast<uint8_t>(v | v >> 4) : v;
        }
        colours_.push_back(c);
    }
    return {};
}

Expected<std::vector<uint8_t>> IlbmDecoder::unpackBody(size_t planeRows) const {
    size_t rowBytes = rowBytesFor(bitmap_.width);
    uint64_t needed = uint64_t{planeRows} * rowBytes;
    const uint8_t* in = body_->data;
    size_t inSize = body_->size;
    auto truncated = [&](const std::string& detail) {
        return fail("truncated BODY: " + detail + " for " + std::to_string(bitmap_.width) + "x" +
                    std::to_string(bitmap_.height) + " with " + std::to_string(bitmap_.planes) +
                    " planes" + (bitmap_.masking == kMaskPlane ? " and a mask plane" : ""));
    };
    if (bitmap_.compression == kCompressionNone) {
        if (inSize < needed) {
            return truncated(std::to_string(inSize) + " bytes where " + std::to_string(needed) +
                             " are needed");
        }
        return std::vector<uint8_t>(in, in + needed);
    }
    // Checked before allocating, so a tiny file cannot claim a huge picture.
    if (needed > uint64_t{inSize} * kByteRun1MaxExpansion) {
        return truncated(std::to_string(inSize) + " packed bytes cannot hold the " +
                         std::to_string(needed) + " bytes needed");
    }
    std::vector<uint8_t> out(needed);
    size_t done = 0;
    size_t pos = 0;
    // The stream is unpacked across row boundaries: some writers let runs cross them. A run
    // that goes past the last row is cut off.
    while (done < needed) {
        if (pos >= inSize) {
            return truncated("ByteRun1 data ends in plane-row " + std::to_string(done / rowBytes) +
                             " of " + std::to_string(planeRows));
        }
        auto control = static_cast<int8_t>(in[pos++]);
        if (control >= 0) {
            size_t count = size_t(control) + 1;
            if (inSize - pos < count) {
                return truncated("ByteRun1 literal of " + std::to_string(count) +
                                 " bytes ends past the chunk");
            }
            size_t n = std::min(count, needed - done);
            std::memcpy(out.data() + done, in + pos, n);
            pos += count;
            done += n;
        } else if (control != -128) {
            if (pos >= inSize) return truncated("ByteRun1 run without its byte");
            size_t count = size_t(1 - control);
            size_t n = std::min(count, needed - done);
            std::memset(out.data() + done, in[pos++], n);
            done += n;
        }
    }
    return out;
}

Expected<Rgb> IlbmDecoder::colour(uint32_t index, uint32_t x, uint32_t y) const {
    if (index < colours_.size()) return colours_[index];
    return fail("pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") uses colour " +
                std::to_string(index) + " but the CMAP has only " +
                std::to_string(colours_.size()) + " entries");
}

Expected<Image> IlbmDecoder::convert(const std::vector<uint8_t>& body) const {
    const uint32_t width = bitmap_.width;
    const int planes = bitmap_.planes;
    const size_t rowBytes = rowBytesFor(width);
    const int planesPerRow = planes + (bitmap_.masking == kMaskPlane ? 1 : 0);
    Image image = Image::blank(width, bitmap_.height, alpha_ ? 4 : 3);
    std::vector<uint32_t> values(width);
    std::vector<uint8_t> mask(width);
    for (uint32_t y = 0; y < bitmap_.height; ++y) {
        const uint8_t* row = body.data() + size_t{y} * planesPerRow * rowBytes;
        std::fill(values.begin(), values.end(), 0);
        for (int p = 0; p < planes; ++p) {
            const uint8_t* plane = row + size_t(p) * rowBytes;
            uint32_t bit = uint32_t{1} << p;
            for (uint32_t x = 0; x < width; ++x) {
                if (plane[x >> 3] & (0x80 >> (x & 7))) values[x] |= bit;
            }
        }
        if (bitmap_.masking == kMaskPlane) {
            const uint8_t* plane = row + size_t(planes) * rowBytes;
            for (uint32_t x = 0; x < width; ++x) mask[x] = (plane[x >> 3] >> (7 - (x & 7))) & 1;
        }
        // Hold-and-modify starts every row from the background colour, register 0.
        Rgb held = colours_.empty() ? Rgb{} : colours_[0];
        for (uint32_t x = 0; x < width; ++x) {
            uint32_t v = values[x];
            uint8_t* out = image.pixel(x, y);
            uint8_t alpha = 255;
            switch (kind_) {
            case PixelKind::Deep:
                out[0] = v & 0xFF;
                out[1] = v >> 8 & 0xFF;
                out[2] = v >> 16 & 0xFF;
                if (planes == 32) alpha = v >> 24 & 0xFF;
                break;
            case PixelKind::Palette:
            case PixelKind::ExtraHalfBrite: {
                bool transparent =
                    bitmap_.masking == kMaskTransparentColour && v == bitmap_.transparentColour;
                if (transparent) alpha = 0;
                Rgb c{};
                if (kind_ == PixelKind::ExtraHalfBrite && v >= 32 && colours_.size() < 64) {
                    // Colours 32-63 are 0-31 at half brightness, unless the CMAP spells them out.
                    auto base = colour(v - 32, x, y);
                    if (!base && !transparent) return base.error();
                    if (base)
                        c = {uint8_t(base->at(0) >> 1), uint8_t(base->at(1) >> 1),
                             uint8_t(base->at(2) >> 1)};
                } else {
                    auto direct = colour(v, x, y);
                    if (!direct && !transparent) return direct.error();
                    if (direct) c = *direct;
                }
                std::memcpy(out, c.data(), 3);
                break;
            }
            case PixelKind::HoldAndModify: {
                uint32_t control = v >> hamDataBits_;
                uint32_t data = v & ((uint32_t{1} << hamDataBits_) - 1);
                if (control == 0) {
                    auto c = colour(data, x, y);
                    if (!c) return c.error();
                    held = *c;
                } else {
                    // Modify replaces the component's top bits and keeps its low bits.
                    int component = control == 1 ? 2 : control == 2 ? 0 : 1;
                    int keep = 8 - hamDataBits_;
                    held[component] =
                        static_cast<uint8_t>(data << keep | (held[component] & ((1u << keep) - 1)));
                }
                std::memcpy(out, held.data(), 3);
                break;
            }
            }
            if (bitmap_.masking == kMaskPlane && !mask[x]) alpha = 0;
            if (alpha_) out[3] = alpha;
        }
    }
    return image;
}

Expected<Image> IlbmDecoder::decode() {
    if (auto r = readChunks(); !r) return r.error();
    if (auto r = readBitmapHeader(); !r) return r.error();
    if (auto r = readColourTable(); !r) return r.error();
    size_t planeRows =
        size_t{bitmap_.height} * (size_t(bitmap_.planes) + (bitmap_.masking == kMaskPlane ? 1 : 0));
    auto body = unpackBody(planeRows);
    if (!body) return body.error();
    return convert(*body);
}

} // namespace

bool looksLikeIlbm(std::span<const uint8_t> bytes) {
    return bytes.size() >= 12 && idIs(bytes.data(), "FORM") && idIs(bytes.data() + 8, "ILBM");
}

Expected<std::string> encodeIlbm(const Image& image) {
    if (auto ok = checkImage(image); !ok) return ok.error();
    if (image.width > 0xFFFF || image.height > 0xFFFF) {
        return makeError("cannot encode a " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) +
                         " image as ILBM: BMHD holds at most 65535x65535");
    }
    const int planes = image.hasAlpha() ? 32 : 24;
    std::string bmhd;
    putBe16(bmhd, image.width);
    putBe16(bmhd, image.height);
    putBe32(bmhd, 0); // x, y
    bmhd.push_back(static_cast<char>(planes));
    bmhd.push_back(static_cast<char>(kMaskNone));
    bmhd.push_back(static_cast<char>(kCompressionByteRun1));
    bmhd.push_back('\0'); // pad
    putBe16(bmhd, 0);     // transparent colour
    bmhd.push_back('\1'); // x aspect
    bmhd.push_back('\1'); // y aspect
    putBe16(bmhd, image.width);
    putBe16(bmhd, image.height);

    const size_t rowBytes = rowBytesFor(image.width);
    std::string body;
    std::vector<uint8_t> planeRow(rowBytes);
    for (uint32_t y = 0; y < image.height; ++y) {
        const uint8_t* row = image.pixel(0, y);
        for (int p = 0; p < planes; ++p) {
            std::fill(planeRow.begin(), planeRow.end(), 0);
            const int channel = p / 8;
            const int bit = p % 8;
            for (uint32_t x = 0; x < image.width; ++x) {
                if (row[size_t{x} * image.channels + channel] >> bit & 1) {
                    planeRow[x >> 3] |= static_cast<uint8_t>(0x80 >> (x & 7));
                }
            }
            packByteRun1(planeRow.data(), rowBytes, body);
        }
    }

    std::string form = "ILBM";
    appendChunk(form, "BMHD", bmhd);
    appendChunk(form, "BODY", body);
    std::string out;
    appendChunk(out, "FORM", form);
    return out;
}

Expected<Image> decodeIlbm(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                           const IlbmReadOptions& options) {
    return IlbmDecoder(bytes, nameForMessages, options).decode();
}

} // namespace rs
