#include "image/png.h"

#include "base/error_codes.h"

#include <algorithm>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <png.h>
#include <vector>
#include <zlib.h>

namespace rs {

namespace {

constexpr uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};

// Deflate cannot expand data more than 1032 times (one bit per 258-byte match at best), so a
// file shorter than its rows divided by that is truncated, whatever its header says.
constexpr uint64_t kDeflateMaxRatio = 1032;

// What libpng's callbacks reach. Only plain data: libpng longjmps out of the callbacks, so
// nothing here may need a destructor to run at that point.
struct PngContext {
    const uint8_t* data = nullptr;
    size_t size = 0;
    size_t at = 0;
    char message[256] = "";
};

[[noreturn]] void onError(png_structp png, png_const_charp message) {
    auto* context = static_cast<PngContext*>(png_get_error_ptr(png));
    std::snprintf(context->message, sizeof context->message, "%s", message ? message : "");
    png_longjmp(png, 1);
}

// libpng would print warnings on stderr; a picture it can still read is not worth a message.
void onWarning(png_structp, png_const_charp) {}

void readBytes(png_structp png, png_bytep out, size_t count) {
    auto* context = static_cast<PngContext*>(png_get_io_ptr(png));
    if (count > context->size - context->at) png_error(png, "truncated file");
    std::memcpy(out, context->data + context->at, count);
    context->at += count;
}

// Owns libpng's read structures; destroyed in the caller's frame, never jumped over.
struct PngReader {
    PngContext context;
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngReader() {
        if (png) png_destroy_read_struct(&png, info ? &info : nullptr, nullptr);
    }
};

struct PngLayout {
    uint32_t width = 0;
    uint32_t height = 0;
    int fileBitDepth = 0;
    int fileChannels = 0;
    uint32_t channels = 0; // after the transformations: 3 or 4
    int bitDepth = 0;      // after the transformations: 8 or 16
    size_t rowBytes = 0;
};

// Reads up to the image data. This frame and the next two hold only trivially destructible
// values, so libpng's longjmp skips no destructor.
bool readHeader(PngReader& reader, PngLayout& layout) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    png_read_info(reader.png, reader.info);
    layout.width = png_get_image_width(reader.png, reader.info);
    layout.height = png_get_image_height(reader.png, reader.info);
    layout.fileBitDepth = png_get_bit_depth(reader.png, reader.info);
    layout.fileChannels = png_get_channels(reader.png, reader.info);
    return true;
}

// Asks libpng for 8- or 16-bit RGB(A); libpng allocates its row buffers here, so only after the
// size was checked.
bool prepareRows(PngReader& reader, PngLayout& layout) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    int colourType = png_get_color_type(reader.png, reader.info);
    if (colourType == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(reader.png);
    if (colourType == PNG_COLOR_TYPE_GRAY && layout.fileBitDepth < 8) {
        png_set_expand_gray_1_2_4_to_8(reader.png);
    }
    if (png_get_valid(reader.png, reader.info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(reader.png);
    if (!(colourType & PNG_COLOR_MASK_COLOR)) png_set_gray_to_rgb(reader.png);
    png_set_interlace_handling(reader.png);
    png_read_update_info(reader.png, reader.info);
    layout.channels = png_get_channels(reader.png, reader.info);
    layout.bitDepth = png_get_bit_depth(reader.png, reader.info);
    layout.rowBytes = png_get_rowbytes(reader.png, reader.info);
    return true;
}

bool readRows(PngReader& reader, png_bytep* rows) {
    if (setjmp(png_jmpbuf(reader.png))) return false;
    // Every pass of an interlaced file is read; what follows the image data is not needed.
    png_read_image(reader.png, rows);
    return true;
}

Error readError(std::string_view name, std::string_view what) {
    return makeError(std::string(name) + ": " + std::string(what), err::kPictureRead);
}

struct PngWriter {
    PngContext context;
    std::string out;
    png_structp png = nullptr;
    png_infop info = nullptr;
    ~PngWriter() {
        if (png) png_destroy_write_struct(&png, info ? &info : nullptr);
    }
    // Catches here, so that no exception meets libpng's C frames.
    bool append(const uint8_t* data, size_t count) noexcept {
        try {
            out.append(reinterpret_cast<const char*>(data), count);
            return true;
        } catch (...) {
            return false;
        }
    }
};

void writeBytes(png_structp png, png_bytep data, size_t count) {
    auto* writer = static_cast<PngWriter*>(png_get_io_ptr(png));
    if (!writer->append(data, count)) png_error(png, "out of memory");
}

void flushNothing(png_structp) {}

bool writeAll(PngWriter& writer, const Image& image, png_bytep* rows) {
    if (setjmp(png_jmpbuf(writer.png))) return false;
    png_set_write_fn(writer.png, &writer, writeBytes, flushNothing);
    png_set_IHDR(writer.png, writer.info, image.width, image.height, 8,
                 image.hasAlpha() ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    // The Sub filter on every row and run-length deflate: on a 640×512 render 6 to 9 times as
    // fast as libpng's defaults (every filter tried per row, level 6) for files 3 to 17 % larger
    // (docs/performance.md); writing the picture is part of every frame a user waits for.
    png_set_filter(writer.png, PNG_FILTER_TYPE_BASE, PNG_FILTER_SUB);
    png_set_compression_strategy(writer.png, Z_RLE);
    char key[] = "Creator";
    char value[] = "RayStorm";
    png_text text{};
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = key;
    text.text = value;
    text.text_length = sizeof value - 1;
    png_set_text(writer.png, writer.info, &text, 1);
    png_write_info(writer.png, writer.info);
    png_write_image(writer.png, rows);
    png_write_end(writer.png, nullptr);
    return true;
}

} // namespace

bool looksLikePng(std::span<const uint8_t> bytes) {
    return bytes.size() >= sizeof kSignature &&
           std::equal(std::begin(kSignature), std::end(kSignature), bytes.begin());
}

Expected<Image> decodePng(std::span<const uint8_t> bytes, std::string_view nameForMessages) {
    std::string_view name = nameForMessages;
    if (!looksLikePng(bytes)) return readError(name, "not a PNG file (no PNG signature)");
    PngReader reader;
    reader.context.data = bytes.data();
    reader.context.size = bytes.size();
    reader.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader.context, onError, onWarning);
    if (!reader.png) return readError(name, "libpng cannot start (version mismatch or no memory)");
    reader.info = png_create_info_struct(reader.png);
    if (!reader.info) return readError(name, "libpng cannot start (no memory)");
    png_set_read_fn(reader.png, &reader.context, readBytes);
    // Our own pixel limit decides, with its own message, not libpng's million-pixel sides.
    png_set_user_limits(reader.png, PNG_UINT_31_MAX, PNG_UINT_31_MAX);

    PngLayout layout;
    if (!readHeader(reader, layout)) return readError(name, reader.context.message);
    std::string size = std::to_string(layout.width) + "x" + std::to_string(layout.height);
    uint64_t count = uint64_t{layout.width} * layout.height;
    if (count > kMaxImagePixels) {
        return readError(name, "image of " + size + " pixels is larger than the limit of " +
                                   std::to_string(kMaxImagePixels) + " pixels");
    }
    uint64_t fileRowBytes =
        (uint64_t{layout.width} * layout.fileChannels * layout.fileBitDepth + 7) / 8 + 1;
    if (fileRowBytes * layout.height > kDeflateMaxRatio * bytes.size()) {
        return readError(name, "truncated file: " + std::to_string(bytes.size()) +
                                   " bytes cannot hold the image data of " + size + " pixels");
    }
    if (!prepareRows(reader, layout)) return readError(name, reader.context.message);
    if ((layout.channels != 3 && layout.channels != 4) ||
        (layout.bitDepth != 8 && layout.bitDepth != 16) ||
        layout.rowBytes != size_t{layout.width} * layout.channels * (layout.bitDepth / 8)) {
        return readError(name, "libpng gave an unexpected pixel layout");
    }

    std::vector<uint8_t> raw(layout.rowBytes * layout.height);
    std::vector<png_bytep> rows(layout.height);
    for (uint32_t y = 0; y < layout.height; ++y) rows[y] = raw.data() + y * layout.rowBytes;
    if (!readRows(reader, rows.data())) return readError(name, reader.context.message);

    Image image{layout.width, layout.height, layout.channels, {}};
    if (layout.bitDepth == 8) {
        image.pixels = std::move(raw);
        return image;
    }
    image.pixels.resize(raw.size() / 2);
    for (size_t i = 0; i < image.pixels.size(); ++i) {
        uint32_t v = uint32_t{raw[2 * i]} << 8 | raw[2 * i + 1];
        image.pixels[i] = uint8_t((v + 128) / 257);
    }
    return image;
}

Expected<std::string> encodePng(const Image& image) {
    PngWriter writer;
    writer.png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, &writer.context, onError, onWarning);
    if (!writer.png) return makeError("libpng cannot start (version mismatch or no memory)");
    writer.info = png_create_info_struct(writer.png);
    if (!writer.info) return makeError("libpng cannot start (no memory)");
    std::vector<png_bytep> rows(image.height);
    size_t rowBytes = size_t{image.width} * image.channels;
    // libpng takes non-const rows but only reads them when writing.
    uint8_t* pixels = const_cast<uint8_t*>(image.pixels.data());
    for (uint32_t y = 0; y < image.height; ++y) rows[y] = pixels + y * rowBytes;
    if (!writeAll(writer, image, rows.data())) {
        return makeError(std::string("libpng: ") + writer.context.message);
    }
    return std::move(writer.out);
}

} // namespace rs
