// The OpenImageIO codec module: JPEG, and reading whatever else OpenImageIO knows (BMP, TIFF,
// ...). Built as rs_codec_oiio.so and loaded by codec_module.cpp on first use; everything that
// touches OpenImageIO is here, and every OpenImageIO exception stops here.
#include "base/error_codes.h"
#include "base/expected.h"
#include "image/codec_module_abi.h"
#include "image/image.h"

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

namespace rs {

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

// Converts OIIO's pixels into the host's storage; grey (and grey+alpha) spread to RGB, channels
// beyond RGBA are dropped.
Expected<void> toImage(OIIO::ImageInput& in, std::string_view name, std::string_view openName,
                       const RsCodecSink& sink) {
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
    int alpha = spec.alpha_channel;
    if (nch == 2 && alpha < 0) alpha = 1;
    if (alpha >= nch || (nch >= 3 && alpha >= 0 && alpha < 3)) alpha = -1;
    bool grey = nch < 3;
    uint32_t channels = alpha >= 0 ? 4 : 3;
    uint8_t* pixels =
        sink.picture(sink.host, uint32_t(spec.width), uint32_t(spec.height), channels);
    if (!pixels) return fail("no memory for the pixels");
    for (uint64_t i = 0; i < count; ++i) {
        const uint8_t* src = raw.data() + i * size_t(nch);
        uint8_t* dst = pixels + i * channels;
        dst[0] = src[0];
        dst[1] = grey ? src[0] : src[1];
        dst[2] = grey ? src[0] : src[2];
        if (alpha >= 0) dst[3] = src[alpha];
    }
    return {};
}

Expected<void> decodeUnguarded(std::span<const uint8_t> bytes, std::string_view name,
                               std::string_view formatHint, const RsCodecSink& sink) {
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
        auto image = toImage(*in, name, openName, sink);
        in->close();
        return image;
    }
    OIIO::ImageSpec spec;
    if (in->supports("ioproxy")) {
        if (!in->open(openName, spec, config)) return fail(oiioError(in.get(), openName, name));
        auto image = toImage(*in, name, openName, sink);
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
    auto image = toImage(*in, name, copy.path(), sink);
    in->close();
    return image;
}

Expected<void> encodeUnguarded(const uint8_t* pixels, uint32_t width, uint32_t height,
                               uint32_t channels, std::string_view format, std::string_view name,
                               const RsCodecSink& sink) {
    auto fail = [&](const std::string& what) {
        return makeError("cannot encode " + std::string(name) + " as JPEG: " + what);
    };
    if (format != "jpeg") {
        return makeError("cannot encode " + std::string(name) + " as '" + std::string(format) +
                         "': the OpenImageIO module writes only JPEG");
    }
    if (channels != 3 && channels != 4) return fail(std::to_string(channels) + " channels");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("jpeg");
    if (!out) return fail(oiioError(out.get()));
    if (!out->supports("ioproxy")) return fail("this OpenImageIO cannot write to memory");

    // JPEG has no alpha channel.
    std::vector<uint8_t> rgb;
    if (channels == 4) {
        size_t count = size_t{width} * height;
        rgb.resize(count * 3);
        for (size_t i = 0; i < count; ++i) std::memcpy(&rgb[i * 3], pixels + i * 4, 3);
        pixels = rgb.data();
    }
    OIIO::ImageSpec spec(int(width), int(height), 3, OIIO::TypeDesc::UINT8);
    spec.attribute("Compression", "jpeg:75");
    std::vector<unsigned char> buffer;
    OIIO::Filesystem::IOVecOutput proxy(buffer);
    void* proxyPointer = &proxy;
    spec.attribute("oiio:ioproxy", OIIO::TypeDesc::PTR, &proxyPointer);
    // As for reading: the proxy gets the bytes, the name cannot be created.
    if (!out->open("/dev/null/rs-image.jpg", spec)) return fail(oiioError(out.get()));
    if (!out->write_image(OIIO::TypeDesc::UINT8, pixels)) {
        std::string message = oiioError(out.get());
        out->close();
        return fail(message);
    }
    if (!out->close()) return fail(oiioError(out.get()));
    uint8_t* file = sink.file(sink.host, buffer.size());
    if (!file) return fail("no memory for the encoded file");
    std::memcpy(file, buffer.data(), buffer.size());
    return {};
}

int report(const Expected<void>& result, const RsCodecSink& sink) {
    if (result) return 1;
    sink.fail(sink.host, result.error().message.c_str(), result.error().code);
    return 0;
}

// After an exception: `lead` `name`: what it says, or a fixed text if even that cannot be built.
int reportException(const RsCodecSink& sink, const char* lead, const char* name, const char* what,
                    int code) {
    try {
        std::string message = std::string(lead) + name + ": OpenImageIO failed";
        if (what) message += std::string(": ") + what;
        sink.fail(sink.host, message.c_str(), code);
    } catch (...) {
        sink.fail(sink.host, "OpenImageIO failed", code);
    }
    return 0;
}

// The entry points catch everything: no exception may leave the module.
int decodeEntry(const uint8_t* bytes, size_t size, const char* name, const char* formatHint,
                const RsCodecSink* sink) {
    try {
        return report(decodeUnguarded(std::span(bytes, size), name, formatHint, *sink), *sink);
    } catch (const std::exception& e) {
        return reportException(*sink, "", name, e.what(), err::kPictureRead);
    } catch (...) {
        return reportException(*sink, "", name, nullptr, err::kPictureRead);
    }
}

int encodeEntry(const uint8_t* pixels, uint32_t width, uint32_t height, uint32_t channels,
                const char* format, const char* name, const RsCodecSink* sink) {
    try {
        return report(encodeUnguarded(pixels, width, height, channels, format, name, *sink), *sink);
    } catch (const std::exception& e) {
        return reportException(*sink, "cannot encode ", name, e.what(), 0);
    } catch (...) {
        return reportException(*sink, "cannot encode ", name, nullptr, 0);
    }
}

int knowsExtensionEntry(const char* name) {
    try {
        std::string extension = extensionOf(name);
        if (extension.size() < 2) return 0;
        auto in = OIIO::ImageInput::create(extension.substr(1));
        if (!in) OIIO::geterror();
        return in != nullptr;
    } catch (...) {
        return 0;
    }
}

constexpr RsCodecModule kModule = {RS_CODEC_MODULE_ABI, decodeEntry, encodeEntry,
                                   knowsExtensionEntry};

} // namespace

} // namespace rs

extern "C" __attribute__((visibility("default"))) const RsCodecModule* rs_codec_module() {
    return &rs::kModule;
}
