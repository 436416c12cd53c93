#include "import/import.h"

#include "base/error_codes.h"
#include "base/files.h"
#include "import/importers.h"

#include <algorithm>
#include <cctype>
#include <cstring>

namespace rs::import {

std::string_view formatName(Format format) {
    switch (format) {
    case Format::Tddd:
        return "TDDD";
    case Format::ThreeDS:
        return "3DS";
    case Format::Nff:
        return "NFF";
    }
    return "?";
}

Error chunkError(std::string_view fileName, std::string_view format, std::string_view id,
                 size_t offset, std::string_view what) {
    return makeError(std::string(fileName) + ": " + std::string(format) + " chunk '" +
                         std::string(id) + "' at offset " + std::to_string(offset) + ": " +
                         std::string(what),
                     err::kObjectRead);
}

void warnOnce(ImportedObject& object, std::string text) {
    constexpr size_t kMaxWarnings = 64;
    auto& w = object.warnings;
    if (std::find(w.begin(), w.end(), text) != w.end()) return;
    if (w.size() == kMaxWarnings) text = "further warnings left out";
    if (w.size() > kMaxWarnings) return;
    w.push_back(std::move(text));
}

std::string printableId(const uint8_t* id, size_t length) {
    std::string s;
    for (size_t i = 0; i < length; ++i) s += (id[i] >= 0x20 && id[i] < 0x7F) ? char(id[i]) : '?';
    return s;
}

namespace {

bool isNffKeyword(std::string_view token) {
    static constexpr std::string_view kKeywords[] = {"v", "b", "l",  "f",    "fp", "c",
                                                     "s", "p", "pp", "tess", "nff"};
    return std::find(std::begin(kKeywords), std::end(kKeywords), token) != std::end(kKeywords);
}

bool looksLikeNff(std::span<const uint8_t> bytes) {
    size_t i = 0;
    const size_t n = bytes.size();
    auto text = [](uint8_t c) {
        return c >= 0x20 || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
    };
    while (i < n) {
        uint8_t c = bytes[i];
        if (!text(c)) return false;
        if (std::isspace(c)) {
            ++i;
        } else if (c == '#') {
            while (i < n && bytes[i] != '\n') {
                if (!text(bytes[i])) return false;
                ++i;
            }
        } else {
            size_t start = i;
            while (i < n && !std::isspace(bytes[i])) {
                if (!text(bytes[i])) return false;
                ++i;
            }
            std::string_view token(reinterpret_cast<const char*>(bytes.data()) + start, i - start);
            return isNffKeyword(token);
        }
    }
    return false;
}

} // namespace

std::optional<Format> detectFormat(std::span<const uint8_t> b) {
    if (b.size() >= 12 && std::memcmp(b.data(), "FORM", 4) == 0 &&
        std::memcmp(b.data() + 8, "TDDD", 4) == 0)
        return Format::Tddd;
    if (b.size() >= 2 && b[0] == 0x4D && b[1] == 0x4D && (b.size() < 6 || le32(b.data() + 2) >= 6))
        return Format::ThreeDS;
    if (looksLikeNff(b)) return Format::Nff;
    return std::nullopt;
}

Expected<ImportedObject> importObject(std::span<const uint8_t> bytes, std::string_view fileName,
                                      const Placement& placement) {
    if (bytes.empty())
        return makeError(std::string(fileName) + ": the file is empty", err::kObjectRead);
    std::optional<Format> format = detectFormat(bytes);
    if (!format) {
        std::string what = "unknown object format";
        if (bytes.size() >= 12 && std::memcmp(bytes.data(), "FORM", 4) == 0) {
            std::string type = printableId(bytes.data() + 8, 4);
            if (type == "LWOB" || type == "LWO2")
                what = "LightWave objects (FORM " + type + ") are not supported yet";
            else if (type == "RSOB")
                what = "RayStorm objects (FORM RSOB) are not supported yet";
            else
                what = "IFF FORM of type '" + type + "' is not an object format read here";
        }
        return makeError(std::string(fileName) + ": " + what, err::kObjectFormat);
    }
    switch (*format) {
    case Format::Tddd:
        return importTddd(bytes, fileName, placement);
    case Format::ThreeDS:
        return import3ds(bytes, fileName, placement);
    case Format::Nff:
        return importNff(bytes, fileName, placement);
    }
    return makeError(std::string(fileName) + ": unknown object format", err::kObjectFormat);
}

Expected<ImportedObject> importObjectFile(const std::string& path, const Placement& placement) {
    Expected<std::string> data = readFile(path);
    if (!data) return makeError(data.error().message, err::kObjectOpen);
    std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(data->data()), data->size());
    return importObject(bytes, path, placement);
}

} // namespace rs::import
