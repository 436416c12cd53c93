#include "image/codec_module.h"

#include "base/error_codes.h"
#include "image/codec_module_abi.h"

#include <algorithm>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <optional>
#include <sys/stat.h>

namespace rs::codec {

namespace {

struct LoadedModule {
    const RsCodecModule* module = nullptr;
    std::string failure; // why `module` is null
};

std::string executableDirectory() {
    std::error_code ec;
    std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return ec ? std::string() : self.parent_path().string();
}

bool fileExists(const std::string& path) {
    struct stat info;
    return ::stat(path.c_str(), &info) == 0;
}

std::string dlopenError() {
    const char* message = dlerror();
    return message ? message : "unknown error";
}

LoadedModule load() {
    LoadedModule loaded;
    std::vector<std::string> candidates = moduleCandidates();
    std::vector<std::string> missing;
    for (const std::string& path : candidates) {
        if (!fileExists(path)) {
            missing.push_back(path);
            continue;
        }
        // Loaded for good: OpenImageIO keeps threads and static state that must outlive every
        // call, so a module (even one refused below) is never unloaded.
        void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
        if (!handle) {
            loaded.failure = "cannot load " + path + ": " + dlopenError();
            return loaded;
        }
        auto entry = reinterpret_cast<RsCodecModuleEntry>(dlsym(handle, RS_CODEC_MODULE_ENTRY));
        if (!entry) {
            loaded.failure = path + " has no " RS_CODEC_MODULE_ENTRY
                                    " function (it is not a RayStorm codec module)";
            return loaded;
        }
        const RsCodecModule* module = entry();
        if (!module || module->abi != RS_CODEC_MODULE_ABI) {
            loaded.failure = path + " speaks codec interface " +
                             std::to_string(module ? module->abi : 0) + ", this program " +
                             std::to_string(RS_CODEC_MODULE_ABI) + " (rebuild the module)";
            return loaded;
        }
        loaded.module = module;
        return loaded;
    }
    std::string list;
    for (const std::string& path : missing) list += (list.empty() ? "" : ", ") + path;
    if (std::getenv(kModuleVariable) && *std::getenv(kModuleVariable)) {
        loaded.failure = std::string(kModuleVariable) + " names " + list + ", which does not exist";
    } else {
        loaded.failure = "not found at " + list + " (set " + kModuleVariable + " to its path)";
    }
    return loaded;
}

// Loaded at most once per process, on first use; thread-safe by the rules for local statics.
const LoadedModule& loadedModule() {
    static const LoadedModule loaded = load();
    return loaded;
}

Error unavailable(std::string_view lead, std::string_view needs) {
    return makeError(std::string(lead) + std::string(needs) +
                         " needs the OpenImageIO codec module " + std::string(kModuleFileName) +
                         ": " + loadedModule().failure,
                     err::kPictureFormat);
}

// What the module's calls write into; everything stays owned by this side.
struct Results {
    Image image;
    std::string file;
    std::optional<Error> error;
};

uint8_t* storePicture(void* host, uint32_t width, uint32_t height, uint32_t channels) {
    auto* results = static_cast<Results*>(host);
    if (width == 0 || height == 0 || (channels != 3 && channels != 4) ||
        uint64_t{width} * height > kMaxImagePixels) {
        return nullptr;
    }
    try {
        results->image = Image::blank(width, height, channels);
    } catch (...) {
        return nullptr;
    }
    return results->image.pixels.data();
}

uint8_t* storeFile(void* host, size_t size) {
    auto* results = static_cast<Results*>(host);
    try {
        results->file.assign(size, '\0');
    } catch (...) {
        return nullptr;
    }
    return reinterpret_cast<uint8_t*>(results->file.data());
}

void storeFailure(void* host, const char* message, int code) {
    auto* results = static_cast<Results*>(host);
    try {
        results->error = makeError(message ? message : "", code);
    } catch (...) {
        results->error = Error{};
    }
}

RsCodecSink sinkFor(Results& results) {
    return RsCodecSink{&results, storePicture, storeFile, storeFailure};
}

} // namespace

std::vector<std::string> moduleCandidates() {
    std::string fileName(kModuleFileName);
    if (const char* variable = std::getenv(kModuleVariable); variable && *variable) {
        std::string path = variable;
        // A bare name would send dlopen through the library search path.
        if (path.find('/') == std::string::npos) path = "./" + path;
        return {path};
    }
    std::vector<std::string> candidates;
    auto add = [&](const std::filesystem::path& path) {
        std::string normal = path.lexically_normal().string();
        if (std::find(candidates.begin(), candidates.end(), normal) == candidates.end()) {
            candidates.push_back(normal);
        }
    };
    std::string self = executableDirectory();
    if (!self.empty()) {
        add(std::filesystem::path(self) / fileName);
        add(std::filesystem::path(self) / ".." / "lib" / "raystorm" / fileName);
    }
    add(std::filesystem::path(RS_CODEC_BUILD_DIR) / fileName);
    return candidates;
}

Expected<void> loadModule() {
    if (!loadedModule().module) return makeError(loadedModule().failure, err::kPictureFormat);
    return {};
}

Expected<Image> decode(std::span<const uint8_t> bytes, std::string_view nameForMessages,
                       std::string_view formatHint, std::string_view needs) {
    const RsCodecModule* module = loadedModule().module;
    if (!module) return unavailable(std::string(nameForMessages) + ": reading ", needs);
    Results results;
    RsCodecSink sink = sinkFor(results);
    std::string name(nameForMessages), hint(formatHint);
    int ok = module->decode(bytes.data(), bytes.size(), name.c_str(), hint.c_str(), &sink);
    if (ok && !results.error && checkImage(results.image)) return std::move(results.image);
    if (results.error) return *results.error;
    return makeError(name + ": the OpenImageIO codec module returned no picture",
                     err::kPictureRead);
}

Expected<std::string> encodeJpeg(const Image& image, std::string_view nameForMessages) {
    std::string name(nameForMessages);
    const RsCodecModule* module = loadedModule().module;
    if (!module) return unavailable("cannot encode " + name + ": writing ", "JPEG");
    Results results;
    RsCodecSink sink = sinkFor(results);
    int ok = module->encode(image.pixels.data(), image.width, image.height, image.channels, "jpeg",
                            name.c_str(), &sink);
    if (ok && !results.error) return std::move(results.file);
    if (results.error) return *results.error;
    return makeError("cannot encode " + name + ": the OpenImageIO codec module wrote nothing");
}

bool knowsExtension(std::string_view name) {
    const RsCodecModule* module = loadedModule().module;
    return module && module->knowsExtension(std::string(name).c_str()) != 0;
}

} // namespace rs::codec
