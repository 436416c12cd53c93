#include "image/oiio_codec.h"

#include "base/error_codes.h"

#include <OpenImageIO/filesystem.h>
#include <OpenImageIO/imageio.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <unistd.h>
#include <vector>

namespace rs::oiio {

namespace {

// OIIO's message on one line. Both the object's and OIIO's global error are read (create()
// failures only land in the latter), which also clears them.
template <class Io>
std::string oiioError(Io* io, std::string_view openName = {}, std::string_view name = {}) {
    std::string message = io ? io->geterror() : std::string();
    std::string global = OIIO::geterror();
    if (message.empty()) message = global;
    if (!openName.empty()) {
        for (size_t at = message.find(openName); at != std::string::npos;
             at = message.find(openName, at + name.size())) {
            message.replace(at, openName.size(), name);
        }
    }
    std::string oneLine;
    for (char c : message) {
        if (c != '\n')
            oneLine.push_back(c);
        else
            oneLine += "; ";
    }
    while (!oneLine.empty() && (oneLine.back() == ' ' || oneLine.back() == ';')) oneLine.pop_back();
    return oneLine.empty() ? "unknown OpenImageIO error" : oneLine;
}

// A private copy of the bytes on disk, for a reader that cannot read from memory. Removed on
// destruction.
class TemporaryCopy {
  public:
    ~TemporaryCopy() {
        if (!path_.empty()) ::unlink(path_.c_str());
    }
    Expected<void> create(std::span<const uint8_t> bytes, std::string_view extension) {
        std::error_code ec;
        std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
        if (ec) dir = "/tmp";
        std::string pattern = (dir / "rs-image-XXXXXX").string() + std::string(extension);
        std::vector<char> name(pattern.begin(), pattern.end());
        name.push_back('\0');
        int fd = ::mkstemps(name.data(), static_cast<int>(extension.size()));
        if (fd < 0)
            return makeError("cannot create a temporary file: " + std::string(strerror(errno)));
        path_ = name.data();
        size_t done = 0;
        while (done < bytes.size()) {
            ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) {
                ::close(fd);
                return makeError("cannot write a temporary file: " + std::string(strerror(errno)));
            }
            done += size_t(n);
        }
        ::close(fd);
        return {};
    }
    const std::string& path() const { return path_; }

  private:
    std::string path_;
};

std::string extensionOf(std::string_view name) {
    size_t slash = name.find_last_of('/');
    size_t dot = name.find_last_of('.');
    if (dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash))
        return {};
    return std::string(name.substr(dot));
}

Expected<Image> toImage(OIIO::ImageInput& in, std::string_view name, std::string_view openName) {
    auto fail = [&](const std::string& what) {
        return makeError(std::string(name) + ": " + what, err::kPictureRead);
    };
    const OIIO::ImageSpec& spec = in.spec();
    if (spec.deep) return fail("deep images are not supported");
    if (spec.width <= 0 || spec.height <= 0 || spec.depth != 1) {
        return fail("image has no pixels (" + std::to_string(spec.width) + "x" +
                    std::to_string(spec.height) + ")");
    }
    uint64_t count = uint64_t(spec.width) * uint64_t(spec.height);
    if (count > kMaxImagePixels) {
        return fail("image of " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                    " pixels is larger than the limit of " + std::to_string(kMaxImagePixels) +
                    " pixels");
    }
    int nch = spec.nchannels;
    if (nch < 1 || nch > 64) return fail("unsupported channel count " + std::to_string(nch));
    std::vector<uint8_t> raw(count * size_t(nch));
    if (!in.read_image(0, 0, 0, nch, OIIO::TypeDesc::UINT8, raw.data())) {
        return fail(oiioError(&in, openName, name));
    }
    // Grey (and grey+alpha) spread to RGB; extra channels beyond RGBA are dropped.
    int alpha = spec.alpha_channel;
    if (nch == 2 && alpha < 0) alpha = 1;
    if (alpha >= nch || (nch >= 3 && alpha >= 0 && alpha < 3)) alpha = -1;
    bool grey = nch < 3;
    Image image = Image::blank(uint32_t(spec.width), uint32_t(spec.height), alpha >= 0 ? 4 : 3);
    for (uint64_t i = 0; i < count; ++i) {
        const uint8_t* src = raw.data() + i * size_t(nch);
        uint8_t* dst = image.pixels.data() + i * image.channels;
        dst[0] = src[0];
        dst[1] = grey ? src[0] : src[1];
        dst[2] = grey ? src[0] : src[2];
        if (alpha >= 0) dst[3] = src[alpha];
    }
    return image;
}

Expected<Image> decodeUnguarded(std::span<const uint8_t> bytes, std::string_view name,
                                std::string_view formatHint) {
    auto fail = [&](const std::string& what, int code = err::kPictureRead) {
        return makeError(std::string(name) + ": " + what, code);
    };
    OIIO::Filesystem::IOMemReader proxy(bytes.data(), bytes.size());
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    void* proxyPointer = &proxy;
    config.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    // Readers see the bytes through the proxy; the name they get only carries the extension
    // and cannot exist (/dev/null is no directory), because OIIO's probing opens files by name.
    const std::string openName = "/dev/null/rs-image" + extensionOf(name);

    // By format name if we know it, else by the name's extension.
    std::unique_ptr<OIIO::ImageInput> in = OIIO::ImageInput::create(
        formatHint.empty() ? openName : std::string(formatHint), false, &config, &proxy);
    if (!in) {
        // Neither: let OIIO try every reader it has on the bytes.
        in = OIIO::ImageInput::create(openName, true, &config, &proxy);
        if (!in) {
            OIIO::geterror();
            return fail("unknown image format (not IFF-ILBM, PNG, JPEG, TGA or another format "
                        "OpenImageIO reads)",
                        err::kPictureFormat);
        }
        auto image = toImage(*in, name, openName);
        in->close();
        return image;
    }
    OIIO::ImageSpec spec;
    if (in->supports("ioproxy")) {
        if (!in->open(openName, spec, config)) return fail(oiioError(in.get(), openName, name));
        auto image = toImage(*in, name, openName);
        in->close();
        return image;
    }
    // This reader wants a file of its own; give it a temporary copy with the same extension.
    TemporaryCopy copy;
    std::string extension = extensionOf(name);
    if (extension.empty()) extension = "." + std::string(formatHint);
    if (auto made = copy.create(bytes, extension); !made) return fail(made.error().message);
    OIIO::ImageSpec fileConfig;
    fileConfig.attribute("oiio:UnassociatedAlpha", 1);
    if (!in->open(copy.path(), spec, fileConfig)) {
        return fail(oiioError(in.get(), copy.path(), name));
    }
    auto image = toImage(*in, name, copy.path());
    in->close();
    return image;
}

const char* oiioFormatName(ImageFormat format) {
    switch (format) {
    case ImageFormat::Png:
        return "png";
    case ImageFormat::Tga:
        return "targa";
    case ImageFormat::Jpeg:
        return "jpeg";
    case ImageFormat::Ilbm:
        break;
    }
    return nullptr;
}

Expected<std::string> encodeUnguarded(const Image& image, ImageFormat format,
                                      std::string_view name) {
    auto fail = [&](const std::string& what) {
        return makeError("cannot encode " + std::string(name) + " as " +
                         std::string(formatName(format)) + ": " + what);
    };
    const char* oiioName = oiioFormatName(format);
    if (!oiioName) return fail("not an OpenImageIO format");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(oiioName);
    if (!out) return fail(oiioError(out.get()));
    if (!out->supports("ioproxy")) return fail("this OpenImageIO cannot write to memory");

    // JPEG has no alpha channel.
    const Image* source = &image;
    Image rgb;
    if (format == ImageFormat::Jpeg && image.hasAlpha()) {
        rgb = Image::blank(image.width, image.height, 3);
        for (size_t i = 0, n = size_t{image.width} * image.height; i < n; ++i) {
            std::memcpy(&rgb.pixels[i * 3], &image.pixels[i * 4], 3);
        }
        source = &rgb;
    }
    OIIO::ImageSpec spec(int(source->width), int(source->height), int(source->channels),
                         OIIO::TypeDesc::UINT8);
    if (source->hasAlpha()) {
        spec.alpha_channel = 3;
        // Our alpha is straight already; without this OIIO would divide colour by alpha.
        spec.attribute("oiio:UnassociatedAlpha", 1);
    }
    switch (format) {
    case ImageFormat::Png:
        spec.attribute("Creator", "RayStorm");
        break;
    case ImageFormat::Tga:
        spec.attribute("compression", "none");
        break;
    case ImageFormat::Jpeg:
        spec.attribute("Compression", "jpeg:75");
        break;
    case ImageFormat::Ilbm:
        break;
    }
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    void* proxyPointer = &proxy;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    // As for reading: the proxy gets the bytes, the name cannot be created.
    if (!out->open(std::string("/dev/null/rs-image.") + oiioName, spec)) {
        return fail(oiioError(out.get()));
    }
    if (!out->write_image(OIIO::TypeDesc::UINT8, source->pixels.data())) {
        std::string message = oiioError(out.get());
        out->close();
        return fail(message);
    }
    if (!out->close()) return fail(oiioError(out.get()));
    return std::string(buffer.begin(), buffer.end());
}

} // namespace

Expected<Image> decode(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                       std::string_view formatHint) {
    try {
        return decodeUnguarded(bytes, nameForMessages, formatHint);
    } catch (const std::exception& e) {
        return makeError(std::string(nameForMessages) + ": OpenImageIO failed: " + e.what(),
                         err::kPictureRead);
    } catch (...) {
        return makeError(std::string(nameForMessages) + ": OpenImageIO failed", err::kPictureRead);
    }
}

Expected<std::string> encode(const Image& image, ImageFormat format,
                             std::string_view nameForMessages) {
    try {
        return encodeUnguarded(image, format, nameForMessages);
    } catch (const std::exception& e) {
        return makeError("cannot encode " + std::string(nameForMessages) +
                         ": OpenImageIO failed: " + e.what());
    } catch (...) {
        return makeError("cannot encode " + std::string(nameForMessages) + ": OpenImageIO failed");
    }
}

bool knowsExtension(std::string_view name) {
    std::string extension = extensionOf(name);
    if (extension.size() < 2) return false;
    try {
        auto in = OIIO::ImageInput::create(extension.substr(1));
        if (!in) OIIO::geterror();
        return in != nullptr;
    } catch (...) {
        return false;
    }
}

} // namespace rs::oiio
