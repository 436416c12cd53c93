// import (internal): the per-format importers behind importObject, and what they share.
#pragma once

#include "base/error_codes.h"
#include "import/import.h"

#include <cstring>
#include <span>
#include <string>
#include <string_view>

namespace rs::import {

Expected<ImportedObject> importTddd(std::span<const uint8_t> bytes, std::string_view fileName,
                                    const Placement& placement);
Expected<ImportedObject> import3ds(std::span<const uint8_t> bytes, std::string_view fileName,
                                   const Placement& placement);
Expected<ImportedObject> importNff(std::span<const uint8_t> bytes, std::string_view fileName,
                                   const Placement& placement);

// "<file>: <format> chunk '<id>' at offset <n>: <what>"
Error chunkError(std::string_view fileName, std::string_view format, std::string_view id,
                 size_t offset, std::string_view what);

// Adds a warning unless the same text is there already; stops at a bound so a hostile file
// cannot grow the list without limit.
void warnOnce(ImportedObject& object, std::string text);

// A chunk id for messages: printable ASCII kept, anything else as '?'.
std::string printableId(const uint8_t* id, size_t length);

inline uint16_t be16(const uint8_t* p) {
    return uint16_t(p[0] << 8 | p[1]);
}
inline uint32_t be32(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3];
}
inline uint16_t le16(const uint8_t* p) {
    return uint16_t(p[0] | p[1] << 8);
}
inline uint32_t le32(const uint8_t* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
inline float lef32(const uint8_t* p) {
    uint32_t bits = le32(p);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}

} // namespace rs::import
